# The states limit (--limit states=1 in the .args file) applies to the model
# of every point, before the other points are read.
rideq: 1
kind: plant
name: envelope-small
source:
  parametric:
    grid: {airspeed: [0, 40]}
    at: {airspeed: 10}
    points:
      - {airspeed: 0, statespace: {A: [[0, 1], [-100, -0.2]], B: [[0], [1]], C: [[1, 0]]}}
      - {airspeed: 40, statespace: {A: [[0, 1], [-120, -0.4]], B: [[0], [1]], C: [[1, 0]]}}
inputs: [f]
outputs: [d]
