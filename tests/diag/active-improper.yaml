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
        sensors: [{channel: CBN1R.z, quantity: velocity}]
        actuators: [frame_fl.z, frame_fr.z]
        transfer:
          num: [[[1, 0]], [[2, 0, 3]]]
          den: [[[1, 5]], [[1, 4]]]
