rideq: 1
kind: loads
psd:
  frequencies: [1, 20, 10, 80]
  forces:
    hub.z: 1.0e4
