# A long corridor (18 m x 5 m): covers staggered along it, alternately below and above the
# centre line (y = 2.5) to the beacon on the east end wall. Format: docs/arenas.md.
name: corridor
size: [18.0, 5.0]
endpoint:
  at: [17.95, 2.5]
  facing_deg: 180
  width: 0.6
  squares: 4
cover:
  - [[3.0, 1.3], [4.2, 1.3]]
  - [[5.5, 3.7], [6.7, 3.7]]
  - [[8.0, 1.3], [9.2, 1.3]]
  - [[10.5, 3.7], [11.7, 3.7]]
  - [[13.0, 1.3], [14.2, 1.3]]
robots:
  r4: [1.3, 1.7, 0]
  r5: [1.3, 3.3, 0]
