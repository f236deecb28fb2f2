# A long corridor (18 m x 4 m): covers staggered along it, alternately below and above the
# direct line (y = 2) to the beacon on the east end wall. Format: docs/arenas.md.
name: corridor
size: [18.0, 4.0]
endpoint:
  at: [17.95, 2.0]
  facing_deg: 180
  width: 0.6
  squares: 4
cover:
  - [[3.0, 1.0], [4.2, 1.0]]
  - [[5.5, 3.0], [6.7, 3.0]]
  - [[8.0, 1.0], [9.2, 1.0]]
  - [[10.5, 3.0], [11.7, 3.0]]
  - [[13.0, 1.0], [14.2, 1.0]]
robots:
  r4: [1.3, 1.2, 0]
  r5: [1.3, 2.8, 0]
