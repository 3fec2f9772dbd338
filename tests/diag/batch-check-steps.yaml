# check runs the validation of rideq sweep: a step count past its bound (issue 18).
rideq: 1
kind: study
use: ../../examples/helicopter/study.yaml
name: x
sweep:
  grid:
    study.m_msa: {from: 1, to: 2, steps: 1000000000}
  results: ["msa:pi"]
