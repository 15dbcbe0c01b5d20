# Ground-truth run of the meeting room: a slow loop around the central table and chairs, closing
# on itself. Format: worlds/README.md.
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
