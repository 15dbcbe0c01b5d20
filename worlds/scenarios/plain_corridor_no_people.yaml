# Degenerate corridor mapping: the robot drives slowly down the plain corridor's centre line, 64 m with
# no people. Along the corridor only odometry and the last metres near the east end constrain the
# pose. Format: worlds/README.md.
world: ../plain_corridor.yaml
duration_s: 170
seed: 1
robot:
  type: dingo-d
  start: [1.0, 0.0, 0.0]
  route:
    cruise_speed_mps: 0.4
    waypoints:
      - [65.0, 0.0]
