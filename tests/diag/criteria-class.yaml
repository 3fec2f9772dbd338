rideq: 1
kind: criteria
unit: m/s^2
classes:
  pasenger:
    bands:
      - {from: 0, to: 80, z: 0.5}
