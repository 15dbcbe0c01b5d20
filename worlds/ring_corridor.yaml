# A ring corridor (3 m wide) around a block of rooms (20 x 14 m outside, the block 14 x 8 m), with door
# recesses in the block, niches in the outer wall and pillars: a world with a loop, for loop closure
# under large odometry drift (issue: the Cartographer-class back end). Format: worlds/README.md.
name: ring_corridor
walls:
  - name: outer
    closed: true
    points: [[0.0, 0.0], [20.0, 0.0], [20.0, 14.0], [0.0, 14.0], [0.0, 0.0]]
solids:
  - name: rooms
    # The block of rooms, counter-clockwise from its south-west corner, with a 1 m door recess
    # (0.3 m deep) on each face at different places so the corridor's sides differ.
    polygon:
      - [3.0, 3.0]
      - [6.0, 3.0]
      - [6.0, 3.3]
      - [7.0, 3.3]
      - [7.0, 3.0]
      - [12.5, 3.0]
      - [12.5, 3.3]
      - [13.5, 3.3]
      - [13.5, 3.0]
      - [17.0, 3.0]
      - [17.0, 6.0]
      - [16.7, 6.0]
      - [16.7, 7.0]
      - [17.0, 7.0]
      - [17.0, 11.0]
      - [11.0, 11.0]
      - [11.0, 10.7]
      - [10.0, 10.7]
      - [10.0, 11.0]
      - [3.0, 11.0]
      - [3.0, 8.0]
      - [3.3, 8.0]
      - [3.3, 7.0]
      - [3.0, 7.0]
      - [3.0, 3.0]
  - {name: niche_s1, polygon: [[6.0, 0.0], [6.4, 0.0], [6.4, 0.6], [6.0, 0.6], [6.0, 0.0]]}
  - {name: niche_s2, polygon: [[11.0, 0.0], [11.4, 0.0], [11.4, 0.6], [11.0, 0.6], [11.0, 0.0]]}
  - {name: niche_s3, polygon: [[14.5, 0.0], [14.9, 0.0], [14.9, 0.6], [14.5, 0.6], [14.5, 0.0]]}
  - {name: niche_n1, polygon: [[5.0, 13.3], [5.7, 13.3], [5.7, 14.0], [5.0, 14.0], [5.0, 13.3]]}
  - {name: niche_n2, polygon: [[9.5, 13.3], [10.2, 13.3], [10.2, 14.0], [9.5, 14.0], [9.5, 13.3]]}
  - {name: niche_n3, polygon: [[13.0, 13.3], [13.7, 13.3], [13.7, 14.0], [13.0, 14.0], [13.0, 13.3]]}
  - {name: niche_w1, polygon: [[0.0, 5.0], [0.5, 5.0], [0.5, 5.5], [0.0, 5.5], [0.0, 5.0]]}
  - {name: niche_w2, polygon: [[0.0, 8.5], [0.5, 8.5], [0.5, 9.0], [0.0, 9.0], [0.0, 8.5]]}
  - {name: niche_e1, polygon: [[19.4, 4.0], [20.0, 4.0], [20.0, 4.3], [19.4, 4.3], [19.4, 4.0]]}
  - {name: niche_e2, polygon: [[19.4, 7.0], [20.0, 7.0], [20.0, 7.3], [19.4, 7.3], [19.4, 7.0]]}
  - {name: niche_e3, polygon: [[19.4, 9.5], [20.0, 9.5], [20.0, 9.8], [19.4, 9.8], [19.4, 9.5]]}
posts:
  - {name: bin, center: [8.15, 0.35], radius_m: 0.15}
