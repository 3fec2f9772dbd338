rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
stations:
  - {name: panel, channels: {w: n1.z}}
