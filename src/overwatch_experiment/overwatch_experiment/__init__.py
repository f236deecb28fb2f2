"""overwatch experiment: grids of missions over the in-process channel and over real DDS in
network namespaces, with a table and plots (docs/experiments.md)."""
