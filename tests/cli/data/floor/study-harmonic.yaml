rideq: 1
kind: study
name: floor-harmonic
plant: plant.yaml
loads: loads.yaml
seatmap: seats.yaml
stations:
  - {name: floor, channels: {z: m.z}}
configurations:
  baseline: {}
rating: {purpose: comfort, exposure: 60}
