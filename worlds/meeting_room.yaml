# Meeting room, 8 x 6 m, with a door (1 m wide, to a 1.5 m deep entrance) in the south wall, a big
# central table (legs as posts), ten chairs around it (legs as thin posts: the clutter that fools a
# leg detector) and cabinets along the walls. Modelled on the paper's meeting room. Format and
# units: worlds/README.md.
name: meeting_room
walls:
  - name: outer
    closed: true
    points:
      - [0.0, 0.0]
      - [1.0, 0.0]
      - [1.0, -1.5]  # the door's entrance
      - [2.0, -1.5]
      - [2.0, 0.0]
      - [8.0, 0.0]
      - [8.0, 6.0]
      - [0.0, 6.0]
      - [0.0, 0.0]
solids:
  - name: cabinet_north_west
    box: {center: [2.0, 5.775], size_m: [2.0, 0.45]}
  - name: cabinet_north_east
    box: {center: [6.5, 5.775], size_m: [2.0, 0.45]}
  - name: cabinet_east
    box: {center: [7.775, 1.75], size_m: [0.45, 1.5]}
posts:
  - name: coat_stand
    center: [0.4, 0.4]
    radius_m: 0.12
tables:
  - name: meeting_table
    center: [4.0, 3.0]
    size_m: [3.0, 1.2]
    leg_radius_m: 0.03
    legs_per_side: 3
chairs:
  # South side, facing north (towards the table).
  - {name: chair_s1, center: [3.0, 2.05], heading_rad: 1.5708}
  - {name: chair_s2, center: [3.7, 2.05], heading_rad: 1.5708}
  - {name: chair_s3, center: [4.3, 2.05], heading_rad: 1.5708}
  - {name: chair_s4, center: [5.0, 2.05], heading_rad: 1.5708}
  # North side, facing south.
  - {name: chair_n1, center: [3.0, 3.95], heading_rad: -1.5708}
  - {name: chair_n2, center: [3.7, 3.95], heading_rad: -1.5708}
  - {name: chair_n3, center: [4.3, 3.95], heading_rad: -1.5708}
  - {name: chair_n4, center: [5.0, 3.95], heading_rad: -1.5708}
  # Ends.
  - {name: chair_w, center: [2.1, 3.0], heading_rad: 0.0}
  - {name: chair_e, center: [5.9, 3.0], heading_rad: 3.14159}
