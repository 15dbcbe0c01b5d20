# The paper's 2-people setting ("two people walking in front of the robot, one of whom is the leader
# to be tracked"): the leader as in corridor_1_person and a colleague who sets off with it, walking
# 0.55 m to its left and 0.8 m ahead, at its pace but without waiting for the robot, and stops at
# x = 31.5 m while the leader walks on to the end. The two are confirmed a few scans apart, the
# farther one first.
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
  - name: colleague
    role: walker
    start: [3.6, 0.55, 0.0]
    speed_mps: 0.45
    route:
      - [14.4, 0.55]
      - [14.4, 2.9]
      - [19.6, 2.9]
      - [19.6, 0.55]
      - [31.5, 0.55]
