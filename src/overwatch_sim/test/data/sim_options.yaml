# A partial options file: everything not named keeps its default.
base:
  max_speed_mps: 0.6
camera:
  width_px: 640
  height_px: 480
  hfov_rad: 0.9
ladar:
  enabled: false
