# Variant: the robots' messages reliable (keep-last 10) instead of best effort; everything
# else as default.yaml.
profiles:
  messages:
    reliability: reliable
