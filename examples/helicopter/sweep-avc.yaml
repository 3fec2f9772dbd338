rideq: 1
kind: study
use: study-avc.yaml
name: sweep-avc
doc: >
  The active vibration control of study-avc.yaml over its effort penalty
  (the weight of the force generators' squared forces against the seats'
  squared floor accelerations) and the crew's weight: how much ride quality
  each newton buys.  `rideq sweep sweep-avc.yaml` writes one row per point
  (docs/batch.md); the forces of each point are in its results.json
  (configurations.avc.active.forces).
sweep:
  grid:
    study.effort: {from: 1.0e-11, to: 1.0e-7, steps: 5, scale: log}
    study.w_crew: [1, 4]
  results: ["avc:pi", "avc:a_v.max", "avc:a_v.crew_mean"]
