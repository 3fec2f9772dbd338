rideq: 1
kind: plant
name: two-modes
source:
  modal:
    frequencies: [5, 12]
    shapes: data/modal-shapes.csv
    residual: [[1e-6, 0, 0], [0, 1e-6, 0]]
inputs: [a.z, b.z]
