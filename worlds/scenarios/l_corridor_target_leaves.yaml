# The leader walks the L corridor, turns the corner and leaves the map through a door at the far end
# of the north corridor (it is gone from the world once its route ends). The robot must search for it,
# then stop and wait, say so in the events, and finish with an honest metrics file (route not
# completed, the time lost counted): tests/scenario checks it.
world: ../l_corridor.yaml
duration_s: 70
seed: 1
robot:
  type: dingo-d
  start: [0.8, 0.0, 0.0]
  route:
    cruise_speed_mps: 0.4
    waypoints:
      - [10.9, 0.0]
      - [10.9, 10.0]
people:
  - name: leader
    role: leader
    start: [2.6, 0.0, 0.0]
    speed_mps: 0.6
    wait_distance_m: 3.5
    resume_distance_m: 3.0
    leaves_at_end: true
    route:
      - [10.9, 0.0]
      - [10.9, 10.7]
