# One grid value: nothing to interpolate between.
rideq: 1
kind: plant
name: envelope-small
source:
  parametric:
    grid: {airspeed: [0]}
    at: {airspeed: 0}
    points:
      - airspeed: 0
        statespace: {A: [[0, 1], [-100, -0.2]], B: [[0], [1]], C: [[1, 0]]}
inputs: [f]
outputs: [d]
