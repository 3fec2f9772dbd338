rideq: 1
kind: network
name: psd-sdof
doc: >
  A mass M on a spring K and a damper C to the ground: f_n = sqrt(K/M)/(2 pi)
  = 10.066 Hz, zeta = C / (2 sqrt(K M)) = 0.01.
axis: z
params: {M: 500.0, K: 2.0e6, C: 632.455532033676}
nodes:
  m: {mass: M}
elements:
  - {spring: [m, ground], k: K}
  - {damper: [m, ground], c: C}
