# check runs the validation of rideq sweep: a grid of 10^12 points (issue 18).
rideq: 1
kind: study
use: ../../examples/helicopter/study.yaml
name: x
sweep:
  grid:
    study.m_msa: {from: 1, to: 2, steps: 1000000}
    study.f_target: {from: 24, to: 25, steps: 1000000}
  results: ["msa:pi"]
