# Ground-truth run of the corridor (the paper's no-people run): the robot drives slowly and smoothly
# along the whole corridor, with a loop around the lobby. Format: worlds/README.md.
world: ../corridor.yaml
duration_s: 110
seed: 1
robot:
  type: dingo-d
  start: [1.0, 0.0, 0.0]
  route:
    cruise_speed_mps: 0.4
    waypoints:
      - [14.9, 0.0]
      - [14.9, 2.9]
      - [19.1, 2.9]
      - [19.1, 0.0]
      - [33.5, 0.0]
