# Long office corridor (36 m x 2.2 m) with a 6 x 5 m lobby/platform on its north side, door recesses
# on both walls and pillars along the north wall, so scan matching along the corridor has features.
# Modelled on the paper's corridor environment. Format: worlds/README.md. Units: metres, radians.
name: corridor
walls:
  - name: outer
    closed: true
    points:
      # South wall, west to east, with three door recesses (1.0 m wide, 0.3 m deep).
      - [0.0, -1.1]
      - [4.5, -1.1]
      - [4.5, -1.4]
      - [5.5, -1.4]
      - [5.5, -1.1]
      - [23.5, -1.1]
      - [23.5, -1.4]
      - [24.5, -1.4]
      - [24.5, -1.1]
      - [30.5, -1.1]
      - [30.5, -1.4]
      - [31.5, -1.4]
      - [31.5, -1.1]
      - [36.0, -1.1]
      # East end.
      - [36.0, 1.1]
      # North wall, east to west: a door recess, the lobby, another door recess.
      - [28.5, 1.1]
      - [28.5, 1.4]
      - [27.5, 1.4]
      - [27.5, 1.1]
      - [20.0, 1.1]
      - [20.0, 3.9]
      - [14.0, 3.9]
      - [14.0, 1.1]
      - [9.5, 1.1]
      - [9.5, 1.4]
      - [8.5, 1.4]
      - [8.5, 1.1]
      - [0.0, 1.1]
      - [0.0, -1.1]  # ring closed: the first point repeated
solids:
  # Pillars standing out 0.3 m from the north wall.
  - name: pillar_1
    box: {center: [4.0, 0.95], size_m: [0.4, 0.3]}
  - name: pillar_2
    box: {center: [11.5, 0.95], size_m: [0.4, 0.3]}
  - name: pillar_3
    box: {center: [25.0, 0.95], size_m: [0.4, 0.3]}
  - name: pillar_4
    box: {center: [33.0, 0.95], size_m: [0.4, 0.3]}
  # A bench along the lobby's north wall.
  - name: lobby_bench
    box: {center: [17.0, 3.7], size_m: [3.0, 0.4]}
  # A notice board column at the lobby's west side, drawn as a polygon.
  - name: lobby_column
    polygon: [[14.0, 3.2], [14.3, 3.2], [14.3, 3.6], [14.0, 3.6], [14.0, 3.2]]
posts:
  - name: waste_bin
    center: [19.6, 3.5]
    radius_m: 0.15
tables:
  - name: lobby_table
    center: [17.0, 2.0]
    size_m: [0.7, 0.7]
    leg_radius_m: 0.025
chairs:
  - name: lobby_chair_west
    center: [16.35, 2.0]
    heading_rad: 0.0
  - name: lobby_chair_east
    center: [17.65, 2.0]
    heading_rad: 3.14159
