rideq: 1
kind: plant
name: floor-mass-plant
source:
  network: mass.yaml
