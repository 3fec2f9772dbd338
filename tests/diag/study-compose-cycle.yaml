rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
  a: {compose: [b]}
  b: {compose: [c, baseline]}
  c: {compose: [a]}
  d: {compose: [d]}
