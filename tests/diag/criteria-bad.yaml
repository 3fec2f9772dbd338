rideq: 1
kind: criteria
unit: g
classes:
  crew:
    harmonics:
      - {order: 1, of: rev, x: 0.05, z: -0.1}
      - {order: 0, of: blade_passage, z: 0.1}
      - {order: 1, of: rev, y: 0.05}
    bands:
      - {from: 0, to: 10, z: 0.05}
      - {from: 8, to: 20, z: 0.05}
      - {from: 30, to: 20, z: 0.05}
      - {from: 40, to: 50}
