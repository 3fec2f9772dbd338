# A misspelt scheduling variable in a point.
rideq: 1
kind: plant
name: envelope-small
source:
  parametric:
    grid: {airspeed: [0, 40, 80]}
    at: {airspeed: 60}
    points:
      - airspeed: 0
        statespace: {A: [[0, 1], [-100, -0.2]], B: [[0], [1]], C: [[1, 0]]}
      - airsped: 40
        statespace: {A: [[0, 1], [-120, -0.4]], B: [[0], [1]], C: [[1, 0]]}
      - airspeed: 80
        statespace: {A: [[0, 1], [-140, -0.6]], B: [[0], [1]], C: [[1, 0]]}
inputs: [f]
outputs: [d]
