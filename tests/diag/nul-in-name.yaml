# An escaped NUL in a node name is an error, not a cut at the NUL (issue 18).
rideq: 1
kind: network
ports: [p]
nodes: {"b\0x": {mass: 1}}
elements:
  - {spring: [p, b], k: 1}
