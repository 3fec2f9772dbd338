# check runs the validation of rideq sweep: 10^15 population samples (issue 18).
rideq: 1
kind: study
use: ../../examples/helicopter/study.yaml
name: x
population:
  samples: 1000000000000000
  params:
    occupant.m1: {dist: normal, cv: 0.075}
