rideq: 1
kind: criteria
unit: g
classes:
  station:
    bands:
      - {from: 0, to: 100, z: 1}
