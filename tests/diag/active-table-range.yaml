rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
  avc:
    devices:
      - name: measured
        sensors: [strut_fl_top, strut_fl_bot]
        actuators: [strut_fl_top, strut_fl_bot]
        frf:
          table:
            - [10, 1e6, 0, -1e6, 0, -1e6, 0, 1e6, 0]
            - [20, 1e6, 2e3, -1e6, -2e3, -1e6, -2e3, 1e6, 2e3]
