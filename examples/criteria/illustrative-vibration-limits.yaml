rideq: 1
kind: criteria
name: illustrative-vibration-limits
doc: >
  ILLUSTRATIVE ONLY - NOT A STANDARD.  Invented numbers in the style of
  helicopter vibration specifications (peak g per axis at the N/rev
  harmonics, a flat limit per frequency band elsewhere), to show the format
  of kind: criteria (docs/criteria.md).  The limits of ADS-27A, MIL-H-8501,
  DEF STAN 00-970 or any airframe specification are not reproduced here;
  do not use these numbers to accept or reject a design.
unit: g
classes:
  crew:
    harmonics:
      - {order: 1, of: rev, x: 0.05, y: 0.05, z: 0.05}
      - {order: 1, of: blade_passage, x: 0.10, y: 0.10, z: 0.15}
      - {order: 2, of: blade_passage, x: 0.10, y: 0.10, z: 0.10}
    bands:
      - {from: 0, to: 10, x: 0.05, y: 0.05, z: 0.05}
      - {from: 10, to: 60, x: 0.10, y: 0.10, z: 0.10}
  passenger:
    harmonics:
      - {order: 1, of: blade_passage, x: 0.15, y: 0.15, z: 0.20}
      - {order: 2, of: blade_passage, x: 0.15, y: 0.15, z: 0.15}
    bands:
      - {from: 0, to: 60, x: 0.10, y: 0.10, z: 0.10}
  station:
    harmonics:
      - {order: 1, of: blade_passage, x: 0.30, y: 0.30, z: 0.30}
      - {order: 2, of: blade_passage, x: 0.30, y: 0.30, z: 0.30}
