# A directory as a MAT-file: refused as not a regular file (issue 18).
rideq: 1
kind: plant
name: p
source:
  statespace:
    mat: data
inputs: [f]
outputs: [d]
