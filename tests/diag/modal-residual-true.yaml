rideq: 1
kind: plant
name: two-modes
source:
  modal:
    frequencies: [5, 12]
    shapes: data/modal-shapes.csv
    residual: true
inputs: [a.z, b.z]
