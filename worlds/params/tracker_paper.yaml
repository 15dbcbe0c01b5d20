# The people tracker with the paper's rules as written (Section II-A, Table II), instead of mwf's
# defaults (core/tracking/README.md says why they differ):
#   mwf track BAG --scan-topic /scan --config worlds/params/tracker_paper.yaml
#   mwf eval-tracking BAG ... --config worlds/params/tracker_paper.yaml
#   mwf run SCENARIO --set tracker.motion=displacement --set tracker.weak_detections_continue=false \
#       --set tracker.single_leg_min_confidence=0 --set tracker.gate_m=0.4 --set tracker.gate_speed_mps=0
tracker:
  motion: displacement            # both legs displaced δ from where they paired (not path length)
  weak_detections_continue: false # clusters below γ never continue a leg track
  single_leg_min_confidence: 0    # a person starts only from a pair of leg tracks
  gate_m: 0.4                     # a fixed association gate (m), whatever the scan rate
  gate_speed_mps: 0
