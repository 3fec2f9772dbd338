rideq: 1
kind: seatmap
name: example-cabin
doc: >
  Two pilots (crew, always seated) and eight cabin seats in four rows, right
  (R, +y) and left (L, -y), as in the paper's Fig. 3(b).  Every seat is the
  paper's seat (Table 4) as its Fig. 4 draws it: the seat pan on the seat
  frame, and on the pan, through the cushion, the modified Wan-Schimmels
  occupant (the cushion replaces the body's k1/c1), 10 states per occupied
  seat (paper section 3.3).  Ratings at the seat pan, where the paper rates:
  x and y from the floor (the seat model is vertical), z at the pan.  The
  series wiring (cushion in series with k1/c1 through a massless seat
  surface, 11 states) is seats-series.yaml.
seat: {use: ../seats/paper-seat-pan.yaml, floor: floor, surface: pan}
occupant: {use: ../occupants/wan-schimmels-on-cushion.yaml, port: seat}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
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
