# The leader walks east and turns the blind corner at a brisk pace close to its inner edge, so that
# for about 2 s the robot (following 1 m behind) cannot see it; it then waits out of sight, standing,
# until the robot comes near. A bystander waits in the north corridor and walks south past the
# corner, towards the robot, once the robot nears it. The robot must re-acquire the leader (a new,
# possibly standing, track on the leader's path), never the bystander: tests/scenario checks it.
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
    speed_mps: 0.5
    wait_distance_m: 3.5
    resume_distance_m: 3.0
    route:
      - [9.6, 0.2]
      - {at: [10.1, 1.4], speed_mps: 1.5}
      - {at: [10.1, 6.5], speed_mps: 1.5}
      - [10.9, 10.2]
  - name: bystander
    role: bystander
    start: [11.5, 8.5, -1.5708]
    speed_mps: 0.8
    trigger: {robot_near: [8.0, 0.0], robot_within_m: 0.4}
    route:
      - [11.5, 1.6]
      - [11.5, 0.0]
