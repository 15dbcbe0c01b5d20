# A plain office corridor, 70 m x 2.2 m, with smooth walls and nothing on them. Along most of it a
# 30 m, 270° scanner sees neither end, so the walls constrain the heading and the lateral position but
# not the position along the corridor: the degenerate case of corridor mapping, where a scan matcher
# that drifts along the corridor shortens or stretches the map. Format: worlds/README.md.
name: plain_corridor
walls:
  - name: outer
    closed: true
    points:
      - [0.0, -1.1]
      - [70.0, -1.1]
      - [70.0, 1.1]
      - [0.0, 1.1]
      - [0.0, -1.1]  # ring closed: the first point repeated
