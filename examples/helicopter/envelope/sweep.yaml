rideq: 1
kind: study
use: study.yaml
name: envelope
doc: >
  The cabin across the flight envelope: the plant and the hub loads at every
  10 kt from hover to 150 kt (16 points; the plant is interpolated between
  its five operating points).  `rideq sweep sweep.yaml` writes
  results/envelope/sweep.csv, one row per airspeed (docs/studies.md).
sweep:
  list:
    plant.airspeed: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150]
    loads.airspeed: [0, 10, 20, 30, 40, 50, 60, 70, 80, 90, 100, 110, 120, 130, 140, 150]
  results: ["baseline:a_v.max", "baseline:a_v.passenger_mean", "msa:a_v.max", "msa+mva:a_v.max", "msa:vdv_rel.max", "msa+mva:vdv_rel.max"]
