rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: data/seats-overall.yaml
configurations:
  baseline: {}
rating: {pi: total}
evaluate: {overall: true}
