# A partial options file: everything not named keeps its default.
physics:
  max_substep_s: 0.005
camera:
  noise_sigma: 0
  gain_spread: 0.2
ladar:
  noise_sigma_m: 0
