# Variant: a 3 s liveliness lease on the robots' message lines instead of the behavior's 1 s
# (the lease after which a silent companion is declared lost); everything else as default.yaml.
profiles:
  messages:
    liveliness_lease: 3s
