rideq: 1
kind: loads
name: white-force
doc: White-noise force on the mass, 1e4 N^2/Hz from 0.5 to 80 Hz.
params: {S0: 1.0e4}
psd:
  frequencies: [0.5, 80]
  forces:
    m.z: S0
