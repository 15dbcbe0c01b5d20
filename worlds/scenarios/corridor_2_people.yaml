# The leader as in corridor_1_person, plus a bystander who, once the robot leaves the lobby, walks
# down the corridor towards the robot and passes it on its right (south) side.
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
  - name: bystander
    role: bystander
    start: [34.5, -0.65, 3.14159]
    speed_mps: 1.1
    trigger: {robot_near: [19.1, 0.5], robot_within_m: 0.6}
    route:
      - [1.5, -0.65]
