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
        sensors: [{channel: CBN1R.zz, quantity: acceleration}]
        actuators: [frame_fl.z, fram_fr.z]
        hoc: {effort: 1e-9}
