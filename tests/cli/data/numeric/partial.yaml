rideq: 1
kind: study
name: one-configuration-fails
doc: >
  Two configurations, one of which cannot be evaluated: the device of
  'undamped-absorber' has an undamped mode with its port held at exactly
  the 5 Hz harmonic.  `rideq run` must exit 1 naming it, keep the baseline
  in results.partial.json and leave a previous results.json untouched
  (tests/cli/numeric_failure.sh).
plant: plant-damped.yaml
loads: loads.yaml
seatmap: seats.yaml
configurations:
  baseline: {}
  undamped-absorber:
    devices:
      - {name: tuned, use: undamped.yaml, attach: {base: S1.z}}
baseline: baseline
