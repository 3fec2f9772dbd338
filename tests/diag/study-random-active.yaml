# A random-load study (psd:) with an active device and stations: random
# loads rate only passive configurations' seats, so both are refused where
# they are written.
rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads-random.yaml
seatmap: ../../examples/helicopter/seats.yaml
stations:
  - {name: panel, channels: {x: n1.x, z: n1.z}}
configurations:
  baseline: {}
  table:
    devices:
      - {name: msa_fl, sensors: [strut_fl_top, strut_fl_bot], actuators: [strut_fl_top, strut_fl_bot], frf: {file: ../../examples/helicopter/msa-table.csv}}
baseline: baseline
