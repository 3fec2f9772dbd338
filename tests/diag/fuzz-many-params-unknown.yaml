# An unknown name in a scope of more than 8 params (looked up by hash).
rideq: 1
kind: network
params: {k0: 1, k1: 2, k2: 3, k3: 4, k4: 5, k5: 6, k6: 7, k7: 8, k8: 9, k9: 10, k10: 11, k11: 12}
ports: [p]
nodes: {m: {mass: k0}}
elements:
  - {spring: [p, m], k: "k1+k2+k3+k4+k5+k6+k7+k8+k9+k10+k11+k13"}
