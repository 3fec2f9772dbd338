rideq: 1
kind: plant
name: psd-sdof-plant
source:
  network: sdof.yaml
