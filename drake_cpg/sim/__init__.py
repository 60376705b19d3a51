"""The layer-agnostic runtime every scenario shares: running a built diagram (`runtime`), what
its logs say about a floating-base robot (`metrics`), Meshcat replays and figures (`viz`), and
a per-step cost of Python systems that the package removes on import (`python_systems`).
Nothing here knows the NAO, a layer or a scenario."""
