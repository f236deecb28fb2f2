# The reliability target (issue 10 section 6): over real DDS on lab and corridor, every robot
# link at 200 ms delay and 20 % loss, at least 95 % of runs succeed, never with both robots
# moving, on both vendors (and mixed). 10 seeds per cell, the built-in QoS and the 3 s lease:
# 120 runs, about an hour with --jobs 2.
#   overwatch experiment --plan config/experiments/target.yaml --out out/exp_target --jobs 2
# Even 10 of 10 only shows >= 72 % (the Wilson 95 % interval's low end); 59 of 60 shows
# >= 91 %: the target needs many seeds to be shown, not just met.
name: target
transports: [dds]
vendors: [fastdds, cyclonedds, mixed]
arenas: [lab, corridor]
seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]
impairment:
  delay_ms: [200]
  loss: [0.2]
qos:
  default: default
  lease3s: lease_3s
rtf: 2
max_sim_time_s: 600
