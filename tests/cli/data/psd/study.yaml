rideq: 1
kind: study
name: psd-sdof
plant: plant.yaml
loads: loads.yaml
seatmap: seats.yaml
configurations:
  bare: {}
rating: {purpose: comfort, exposure: 3600}
