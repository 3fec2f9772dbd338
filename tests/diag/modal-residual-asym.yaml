rideq: 1
kind: plant
name: two-modes
source:
  modal:
    frequencies: [5, 12]
    shapes: data/modal-shapes.csv
    residual: [[1e-6, 2e-7], [3e-7, 1e-6]]
inputs: [a.z, b.z]
