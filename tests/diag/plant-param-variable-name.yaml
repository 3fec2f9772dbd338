# A scheduling variable may not be called 'statespace' (the key of each
# point's model).
rideq: 1
kind: plant
source:
  parametric:
    grid: {statespace: [0, 1]}
    at: {statespace: 0.5}
    points:
      - {statespace: {A: [[1]], B: [[1]], C: [[1]]}}
inputs: [f]
outputs: [d]
