# An L-shaped office corridor (2.2 m wide): 12 m east, then a blind 90° left turn and 10 m north. A
# person turning the corner vanishes behind its inner edge until the robot reaches it — the
# occlusion case of person following. Format: worlds/README.md. Units: metres, radians.
name: l_corridor
walls:
  - name: outer
    closed: true
    points:
      - [0.0, -1.1]
      - [12.0, -1.1]
      - [12.0, 11.0]
      - [9.8, 11.0]
      - [9.8, 1.1]
      - [0.0, 1.1]
      - [0.0, -1.1]
solids:
  - name: pillar_south
    polygon: [[5.0, -1.1], [5.4, -1.1], [5.4, -0.8], [5.0, -0.8], [5.0, -1.1]]
  - name: pillar_north
    polygon: [[11.7, 5.0], [12.0, 5.0], [12.0, 5.4], [11.7, 5.4], [11.7, 5.0]]
