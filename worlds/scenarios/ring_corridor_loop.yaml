# Loop closure under large odometry drift: the robot drives 1.25 laps of the ring corridor (about
# 72 m) with wheel odometry whose heading drifts by about 0.015 rad per metre and whose distance is 2 %
# long, so dead reckoning ends metres off. SLAM must close the loop (compare "trajectory" with
# "odometry_trajectory" in metrics.json). No people. Format: worlds/README.md.
world: ../ring_corridor.yaml
duration_s: 190
seed: 1
robot:
  type: dingo-d
  start: [1.5, 1.5, 0.0]
  route:
    cruise_speed_mps: 0.5
    turn_radius_m: 1.0
    waypoints:
      - [18.5, 1.5]
      - [18.5, 12.5]
      - [1.5, 12.5]
      - [1.5, 1.5]
      - [12.0, 1.5]
parameters:
  odometry:
    trans_scale_mean: 0.02
    drift_mean_rad_per_m: 0.015
