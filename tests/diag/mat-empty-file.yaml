# An empty file as a MAT-file: not 'no variable A' (issue 18).
rideq: 1
kind: plant
name: p
source:
  statespace:
    mat: data/empty.mat
inputs: [f]
outputs: [d]
