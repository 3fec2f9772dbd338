rideq: 1
kind: loads
psd:
  frequencies: [1, 10, 80]
  forces:
    hub.z: [1.0e4, -2.0, 1.0e3]
