# A 2 x 2 grid with a model missing at one combination.
rideq: 1
kind: plant
name: envelope-small
params: {airspeed: 20, weight: 5500}
source:
  parametric:
    grid:
      airspeed: [0, 40]
      weight: [5000, 6400]
    points:
      - {airspeed: 0, weight: 5000, statespace: {A: [[0, 1], [-100, -0.2]], B: [[0], [1]], C: [[1, 0]]}}
      - {airspeed: 40, weight: 5000, statespace: {A: [[0, 1], [-120, -0.4]], B: [[0], [1]], C: [[1, 0]]}}
      - {airspeed: 0, weight: 6400, statespace: {A: [[0, 1], [-90, -0.2]], B: [[0], [1]], C: [[1, 0]]}}
inputs: [f]
outputs: [d]
