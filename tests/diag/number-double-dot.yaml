# Two decimal points in a number: an error at its column, not 1.5 (issue 18).
rideq: 1
kind: network
ports: [p]
nodes: {m: {mass: 1}}
elements:
  - {spring: [p, m], k: "1.5.5"}
  - {spring: [p, m], k: "2.5.7*3"}
