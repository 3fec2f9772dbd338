rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
  avc:
    devices:
      - name: avc
        sensors: [{channel: CBN1R.z, quantity: acceleration}]
        actuators: [frame_fl.z, frame_fr.z]
        hoc: {weights: [1]}
