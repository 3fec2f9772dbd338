# A file that uses a parametric plant and moves its operating point beyond
# the grid: the error is at the param, with a note that it is overridden.
rideq: 1
kind: plant
use: plant-param-outside-grid-param.yaml
params: {airspeed: 200}
