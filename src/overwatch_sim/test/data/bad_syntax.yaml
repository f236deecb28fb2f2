name: syntax
size: [6.0, 4.0
endpoint: {at: [5.95, 2.0], facing_deg: 180, width: 0.6, squares: 4}
