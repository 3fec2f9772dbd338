rideq: 1
kind: loads
psd:
  frequencies: [1, 80]
  forces:
    hub.x: 1.0e2
    hub.z: 1.0e4
  cross:
    - {between: [hub.x, hub.y], re: 5}
