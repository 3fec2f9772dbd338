rideq: 1
kind: loads
psd:
  frequencies: [1, .nan]
  forces:
    hub.z: 1.0e4
