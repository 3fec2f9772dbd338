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
        sensors: [CBN1R.z, CBN2R.z]
        actuators: [frame_fl.z]
        statespace:
          A: [[-10, 0], [0, -20]]
          B: [[1, 0], [0, 1], [1, 1]]
          C: [[1, 1]]
