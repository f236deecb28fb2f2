# The iRobot ATRV-Jr of ARL-MR-589: one robot model's calibration, read by the simulator (what
# it simulates) and by the behavior (what it assumes). Format: docs/simulator.md, "Robot
# configs". Every key is required. Metres, seconds, radians; sonar yaws in degrees.
# Body frame (REP-103): x forward, y left, angles CCW from forward.
model: ATRV-Jr

base:                          # skid-steer, about 0.55 m wide and 0.8 m long
  radius_m: 0.40               # collision circle
  width_m: 0.55                # track width of the wheel and odometry model
  length_m: 0.80
  height_m: 0.55               # how tall other robots see it
  max_speed_mps: 0.5
  max_yaw_rate_radps: 1.2
  max_linear_accel_mps2: 1.0
  max_angular_accel_radps2: 3.0

camera:                        # both pan-tilt cameras alike: left at +y, right at -y; tilt level
  width_px: 320
  height_px: 240
  hfov_rad: 1.0472             # 60 degrees
  mount_forward_m: 0.25
  lateral_offset_m: 0.10
  mount_height_m: 0.50
  pan_min_rad: -2.8            # + = left
  pan_max_rad: 2.8
  pan_rate_radps: 2.0

# The ring of 17 sonars CheckSonar reads (ARL-MR-589 3.2.1), Polaroid-class cones. Each side's
# transducers sit on that side's face of the 0.80 m x 0.55 m body (x in [-0.40, 0.40], y in
# [-0.275, 0.275]); the end ones of a side are angled towards the neighbouring face so that the
# cones overlap at the corners. Numbered clockwise seen from above, starting at the rear.
# docs/sonar.md tabulates it.
sonar:
  beam_width_rad: 0.4363       # 25 degrees full cone
  min_range_m: 0.15
  max_range_m: 5.0
  mounts:
    - {x_m: -0.40, y_m: 0.10, yaw_deg: 170, side: rear}      # 0
    - {x_m: -0.30, y_m: 0.275, yaw_deg: 120, side: left}     # 1
    - {x_m: -0.15, y_m: 0.275, yaw_deg: 90, side: left}      # 2
    - {x_m: 0.00, y_m: 0.275, yaw_deg: 90, side: left}       # 3
    - {x_m: 0.15, y_m: 0.275, yaw_deg: 90, side: left}       # 4
    - {x_m: 0.30, y_m: 0.275, yaw_deg: 60, side: left}       # 5
    - {x_m: 0.40, y_m: 0.20, yaw_deg: 30, side: front}       # 6
    - {x_m: 0.40, y_m: 0.10, yaw_deg: 15, side: front}       # 7
    - {x_m: 0.40, y_m: 0.00, yaw_deg: 0, side: front}        # 8
    - {x_m: 0.40, y_m: -0.10, yaw_deg: -15, side: front}     # 9
    - {x_m: 0.40, y_m: -0.20, yaw_deg: -30, side: front}     # 10
    - {x_m: 0.30, y_m: -0.275, yaw_deg: -60, side: right}    # 11
    - {x_m: 0.15, y_m: -0.275, yaw_deg: -90, side: right}    # 12
    - {x_m: 0.00, y_m: -0.275, yaw_deg: -90, side: right}    # 13
    - {x_m: -0.15, y_m: -0.275, yaw_deg: -90, side: right}   # 14
    - {x_m: -0.30, y_m: -0.275, yaw_deg: -120, side: right}  # 15
    - {x_m: -0.40, y_m: -0.10, yaw_deg: -170, side: rear}    # 16

ladar:                         # single line, level, sensor_msgs/LaserScan semantics
  fitted: true
  beams: 181
  fov_rad: 3.14159265358979    # beams span [-fov/2, +fov/2]
  range_min_m: 0.05
  range_max_m: 8.0
  mount_forward_m: 0.20        # body (0.20, 0)
