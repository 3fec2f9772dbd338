rideq: 1
kind: loads
harmonics:
  - frequency: 24.75
    forces: {hub.z: 1}
psd:
  frequencies: [1, 80]
  forces:
    hub.z: 1.0e4
