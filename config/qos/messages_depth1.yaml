# Variant: keep-last 1 on the robots' message lines instead of 10; everything else as default.
profiles:
  messages:
    depth: 1
