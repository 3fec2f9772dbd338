rideq: 1
kind: criteria
unit: g
classes:
  crew:
    harmonics:
      - {order: 1, of: rev, x: 0.05, w: 0.1}
