rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: data/seats-pi.yaml
configurations:
  baseline: {}
rating: {pi: hands}
