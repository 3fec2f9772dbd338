rideq: 1
kind: seatmap
name: floor-seat
seat: {use: ../../../../examples/seats/paper-seat-pan.yaml, floor: floor, surface: pan}
occupant: {use: ../../../../examples/occupants/wan-schimmels-on-cushion.yaml, port: seat}
rating: {node: pan, posture: seated, location: seat, axes: [z]}
seats:
  - {name: S, role: crew, floor: m}
