# The lab: a 12 m x 8 m room, the beacon on the east wall, three yellow covers staggered
# either side of the direct line (y = 4), two grey obstacles, and one intruder that crosses
# the room in front of the beacon. Format: docs/arenas.md.
name: lab
size: [12.0, 8.0]
wall_height: 1.0
endpoint:
  at: [11.95, 4.0]
  facing_deg: 180
  width: 0.6
  squares: 4
cover:
  - [[3.0, 2.7], [4.2, 2.7]]
  - [[5.2, 5.3], [6.4, 5.3]]
  - [[7.4, 2.7], [8.6, 2.7]]
obstacles:
  - [[5.8, 0.0], [5.8, 1.2]]
  - [[2.0, 6.8], [3.2, 6.8]]
robots:
  r4: [1.3, 3.2, 0]
  r5: [1.3, 4.8, 0]
intruders:
  - {path: [[10.3, 1.0], [10.3, 7.2]], speed: 0.3, radius: 0.2, start_s: 20, mode: stop}
