# The built-in QoS of every named profile (src/overwatch_dds/src/qos.cpp), as a QoS file:
# loading it changes nothing (tested: overwatch_dds_unit_test QosFile.DefaultFileIsTheBuiltIns).
# Use it as the starting point of a variant: copy it, change a key, and give the copy to every
# node with OVERWATCH_QOS_FILE=FILE (or to an experiment plan's qos variants). Format, units
# and precedence: src/overwatch_dds/include/overwatch/dds/qos_file.hpp, docs/dds.md.
#
# Two values are left to the nodes' options, so they are not set here (set them here and the
# file wins over the option):
#   messages.liveliness_lease  overwatch_behavior --lease-ms (default 1000: 1s)
#   commands.deadline          the behavior's command writers offer 500ms (the bridge's
#                              readers request none: QosProfile::CommandReader)
profiles:
  messages:            # rt/<robot>/message: the seed's broadcast between robots
    reliability: best_effort
    durability: volatile
    history: keep_last
    depth: 10
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
  commands:            # rt/<robot>/cmd_vel, rt/<robot>/camera/<side>/pan_tilt/cmd
    reliability: reliable
    durability: volatile
    history: keep_last
    depth: 1
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: 1s
  sensor_data:         # sonar, compass, odom, scan, pan-tilt state, rt/map/position
    reliability: best_effort
    durability: volatile
    history: keep_last
    depth: 5
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: infinite
  images:              # rt/<robot>/camera/<side>/image_raw
    reliability: best_effort
    durability: volatile
    history: keep_last
    depth: 5
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: infinite
  map:                 # rt/map
    reliability: reliable
    durability: transient_local
    history: keep_last
    depth: 1
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: infinite
  clock:               # rt/clock
    reliability: best_effort
    durability: volatile
    history: keep_last
    depth: 1
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: infinite
  cover:               # rt/map/cover (issue 12 §2: a scan sends up to 12 sightings at once)
    reliability: best_effort
    durability: volatile
    history: keep_last
    depth: 100
    deadline: infinite
    lifespan: infinite
    liveliness: automatic
    liveliness_lease: infinite
