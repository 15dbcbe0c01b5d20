# The leader stops in the middle of the east leg of the L corridor and stands there, right in front of
# the robot, for 30 s (a chat in the corridor) before walking on round the corner. The robot must stop
# at the following distance and stay stopped (no creeping, never closer than its minimum clearance),
# keep the standing leader as its target, and resume when it walks on: tests/scenario checks it.
world: ../l_corridor.yaml
duration_s: 100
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
    speed_mps: 0.5
    wait_distance_m: 3.5
    resume_distance_m: 3.0
    route:
      - {at: [6.0, 0.0], pause_s: 30.0}
      - [10.9, 0.0]
      - [10.9, 10.2]
