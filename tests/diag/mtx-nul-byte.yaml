# A NUL byte in a Matrix Market line: an error, not -10 (issue 18).
rideq: 1
kind: plant
name: p
source:
  statespace:
    A: data/nul.mtx
    B: [[0], [1]]
    C: [[1, 0]]
inputs: [f]
outputs: [d]
