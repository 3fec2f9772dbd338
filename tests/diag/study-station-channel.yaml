rideq: 1
kind: study
plant: ../../examples/helicopter/plant.yaml
loads: ../../examples/helicopter/loads.yaml
seatmap: ../../examples/helicopter/seats.yaml
configurations:
  baseline: {}
stations:
  - {name: panel, channels: {z: n1.zz}}
  - {name: floor, node: CKPT3}
  - {name: CKPT1, node: CKPT1}
  - {name: both, node: n1, channels: {x: n1.x}}
  - {name: panel, node: n2}
