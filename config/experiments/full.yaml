# The full grid, the one network studies of ROS 2 middleware use; about 2 hours here with
# --jobs 2 (run it when nothing else needs the machine):
#   overwatch experiment --plan config/experiments/full.yaml --out out/exp_full --jobs 2
# Impairment per robot link (launch_sim.sh --netns --link-*); the in-process runs get the
# robot-to-robot path (two links: 2 x delay, 1 - (1 - loss)^2). Format: docs/experiments.md.
#   in-process: loss 0/10/20/30/40 % x delay 0/100/200/500/1000 ms, lab and corridor,
#               5 seeds: 250 runs, ~3 s each
#   DDS:        loss 0/10/20/40 % x delay 0/200/1000 ms, each vendor and mixed, lab, 3 seeds:
#               108 runs, ~60 s each at rtf 2 (about 1 h with --jobs 2)
# Then the QoS variants on the target cell (200 ms, 20 % per link), every vendor, 5 seeds:
# messages reliable, keep-last 1, and the 3 s liveliness lease (45 runs).
name: full
rtf: 2
max_sim_time_s: 600
grids:
  - transports: [inproc]
    arenas: [lab, corridor]
    seeds: [1, 2, 3, 4, 5]
    impairment: {delay_ms: [0, 100, 200, 500, 1000], loss: [0, 0.1, 0.2, 0.3, 0.4]}
  - transports: [dds]
    vendors: [fastdds, cyclonedds, mixed]
    arenas: [lab]
    seeds: [1, 2, 3]
    impairment: {delay_ms: [0, 200, 1000], loss: [0, 0.1, 0.2, 0.4]}
    qos: {default: default}
  - transports: [dds]
    vendors: [fastdds, cyclonedds, mixed]
    arenas: [lab]
    seeds: [1, 2, 3, 4, 5]
    impairment: {delay_ms: [200], loss: [0.2]}
    qos: {reliable: messages_reliable, depth1: messages_depth1, lease3s: lease_3s}
