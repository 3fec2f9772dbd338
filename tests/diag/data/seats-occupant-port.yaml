rideq: 1
kind: seatmap
name: example-cabin
doc: >
  Two pilots (crew, always seated) and eight cabin seats in four rows, right
  (R, +y) and left (L, -y), as in the paper's Fig. 3(b).  Every seat is the
  paper's seat and cushion (Table 4); an occupied seat carries the
  Wan-Schimmels occupant on its surface.  Ratings at the seat surface:
  x and y from the floor (the seat model is vertical), z at the surface.
seat: {use: ../../../examples/seats/paper-seat.yaml, floor: floor, surface: surface}
occupant: {use: ../../../examples/occupants/wan-schimmels-1995.yaml, port: sit}
rating: {node: surface, posture: seated, location: seat, axes: [x, y, z]}
seats:
  - {name: CKPT1, role: crew, floor: CKPT1, at: [1.5, 0.55]}
  - {name: CKPT2, role: crew, floor: CKPT2, at: [1.5, -0.55]}
  - {name: CBN1R, role: passenger, floor: CBN1R, at: [3.0, 0.6]}
  - {name: CBN1L, role: passenger, floor: CBN1L, at: [3.0, -0.6]}
  - {name: CBN2R, role: passenger, floor: CBN2R, at: [4.0, 0.6]}
  - {name: CBN2L, role: passenger, floor: CBN2L, at: [4.0, -0.6]}
  - {name: CBN3R, role: passenger, floor: CBN3R, at: [5.0, 0.6]}
  - {name: CBN3L, role: passenger, floor: CBN3L, at: [5.0, -0.6]}
  - {name: CBN4R, role: passenger, floor: CBN4R, at: [6.0, 0.6]}
  - {name: CBN4L, role: passenger, floor: CBN4L, at: [6.0, -0.6]}
