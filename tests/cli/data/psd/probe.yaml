rideq: 1
kind: network
name: rigid-probe
doc: A probe that follows the mass (1 g on 1e6 N/m springs, 5 kHz), solved exactly by the reference.
axis: z
params: {k: 1.0e6, m: 1.0e-3}
ports: [floor, surface]
nodes:
  probe: {mass: m}
elements:
  - {spring: [floor, probe], k: k}
  - {spring: [probe, surface], k: k}
