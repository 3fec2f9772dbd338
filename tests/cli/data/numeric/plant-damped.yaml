rideq: 1
kind: plant
name: damped-floor
doc: >
  One floor mode at 3 Hz with 2 % damping, seen at S1.z: its receptance is
  finite at 5 Hz (tests/cli/numeric_failure.sh, partial results).
source:
  modal:
    frequencies: [3]
    damping: 0.02
    masses: [100]
    shapes: shapes.csv
inputs: [S1.z]
