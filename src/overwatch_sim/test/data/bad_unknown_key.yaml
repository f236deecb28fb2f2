# 'covr' is a typo for 'cover': must be rejected, not ignored.
name: typo
size: [6.0, 4.0]
endpoint: {at: [5.95, 2.0], facing_deg: 180, width: 0.6, squares: 4}
cover: []
covr:
  - [[2.0, 1.0], [3.0, 1.0]]
robots:
  r4: [1.0, 1.5, 0]
