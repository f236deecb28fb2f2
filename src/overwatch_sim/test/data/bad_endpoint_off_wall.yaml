name: endpoint_off_wall
size: [6.0, 4.0]
endpoint: {at: [4.0, 2.0], facing_deg: 180, width: 0.6, squares: 4}
cover: []
robots:
  r4: [1.0, 1.5, 0]
