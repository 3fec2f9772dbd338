# A sweep with both grid: and list: (issue 18: the list was dropped).
rideq: 1
kind: study
use: ../../examples/helicopter/study.yaml
name: x
sweep:
  grid:
    study.m_msa: [5, 10]
  list:
    study.f_target: [24, 25]
  results: ["msa:pi"]
