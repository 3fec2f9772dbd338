rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: data/seats-purpose.yaml
configurations:
  baseline: {}
rating: {purpose: health}
