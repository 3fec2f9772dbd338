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
        actuators: [frame_fl.z, frame_fr.z]
        zpk: [[{poles: [[-1, 10], [-1, 11]], gain: 3}], [{poles: [-3]}]]
