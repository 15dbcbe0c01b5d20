# The leader as in meeting_room_1_person, plus a bystander who, as the robot nears the east side,
# crosses its path in front of it (just ahead of the leader), stands by the table's east end while
# robot and leader pass, then walks south past the robot.
world: ../meeting_room.yaml
duration_s: 85
seed: 1
robot:
  type: dingo-d
  start: [2.0, 1.0, 0.0]
  route:
    cruise_speed_mps: 0.3
    waypoints:
      - [7.0, 1.0]
      - [7.0, 5.0]
      - [1.0, 5.0]
      - [1.0, 1.0]
      - [3.5, 1.0]
people:
  - name: leader
    role: leader
    start: [3.7, 1.0, 0.0]
    speed_mps: 0.35
    route:
      - [7.0, 1.0]
      - [7.0, 5.0]
      - [1.0, 5.0]
      - [1.0, 1.0]
      - [5.5, 1.0]
  - name: bystander
    role: bystander
    start: [7.7, 3.9, 3.14159]
    speed_mps: 0.9
    turn_radius_m: 0.2
    trigger: {robot_near: [6.0, 1.0], robot_within_m: 0.3}
    route:
      - {at: [6.35, 3.9], pause_s: 14.0}
      - [6.35, 1.6]
