# An open room (10 m x 8 m) with no cover at all: a bounding robot finds no yellow wall and
# goes straight for the beacon on the east wall. Format: docs/arenas.md.
name: open
size: [10.0, 8.0]
endpoint:
  at: [9.95, 4.0]
  facing_deg: 180
  width: 0.6
  squares: 4
cover: []
robots:
  r4: [1.3, 3.2, 0]
  r5: [1.3, 4.8, 0]
