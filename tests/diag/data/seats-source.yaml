rideq: 1
kind: seatmap
seat: {use: ../../../examples/seats/paper-seat-pan.yaml, floor: floor, surface: pan}
occupant: {use: ../../../examples/occupants/wan-schimmels-on-cushion.yaml, port: seat}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
contacts:
  feet: {from: floor, node: n1}
seats:
  - {name: CKPT1, role: crew, floor: CKPT1}
