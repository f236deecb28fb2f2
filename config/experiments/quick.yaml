# A quick look (about 10 minutes here with --jobs 2): lab, two delays, two loss rates, both
# transports, two seeds; over DDS both robots on Cyclone DDS and both on Fast DDS.
#   overwatch experiment --plan config/experiments/quick.yaml --out out/exp_quick --jobs 2
# Impairment per robot link (launch_sim.sh --netns --link-*); the in-process runs get the
# robot-to-robot path (two links: 2 x delay, 1 - (1 - loss)^2). Format: docs/experiments.md.
name: quick
transports: [inproc, dds]
vendors: [cyclonedds, fastdds]
arenas: [lab]
seeds: [1, 2]
impairment:
  delay_ms: [0, 200]
  loss: [0, 0.2]
qos:
  default: default          # config/qos/default.yaml: the built-in QoS
rtf: 2
max_sim_time_s: 400
