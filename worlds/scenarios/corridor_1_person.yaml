# The corridor with a leader walking the robot's route about 1.8 m ahead of it; the leader waits
# whenever the robot falls more than 2.5 m behind. The robot drives the same scripted route.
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
people:
  - name: leader
    role: leader
    start: [2.8, 0.0, 0.0]
    speed_mps: 0.45
    wait_distance_m: 2.5
    resume_distance_m: 1.8
    route:
      - [14.9, 0.0]
      - [14.9, 2.9]
      - [19.1, 2.9]
      - [19.1, 0.0]
      - [35.4, 0.0]
