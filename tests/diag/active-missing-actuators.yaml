rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
  avc:
    devices:
      - name: ctl
        sensors: [CBN1R.z]
        transfer: {num: [[[1]]], den: [[[1, 2]]]}
