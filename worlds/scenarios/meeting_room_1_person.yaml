# The meeting-room loop with a leader walking it about 1.7 m ahead of the robot (waits when the
# robot is more than 2.5 m behind). The robot drives the same scripted loop.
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
