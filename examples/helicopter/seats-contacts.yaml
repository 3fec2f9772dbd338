rideq: 1
kind: seatmap
name: example-cabin-contacts
doc: >
  The example cabin of seats.yaml (the same seats, seat and occupant
  models, rated at the seat pan) with every contact point of the seated
  body (docs/iso.md): the backrest, rigid on the seat surface (the seat
  model is vertical: the backrest moves with the pan in z and with the
  floor in x and y), and the feet on the floor for the passengers; the
  pilots' feet on the pedals and their right hand on the cyclic grip.  The
  stick model has no control-run nodes: the pedals and the grip are points
  rigidly offset from the pilot's cockpit-floor node (its translations and
  rotations), the pedals 0.8 m forward (-x) and 0.1 m up, the grip 0.35 m
  forward and 0.65 m up.  Backrest and feet use ISO 2631-1's weightings and
  k-factors (Table 1), the hands ISO 5349-1's Wh and a_hv.
seat: {use: ../seats/paper-seat-pan.yaml, floor: floor, surface: pan}
occupant: {use: ../occupants/wan-schimmels-on-cushion.yaml, port: seat}
rating: {node: pan, posture: seated, location: seat, axes: [x, y, z]}
contacts:
  backrest: {from: surface}
  feet: {from: floor}
seats:
  - name: CKPT1
    role: crew
    floor: CKPT1
    at: [1.5, 0.55]
    contacts:
      feet: {node: CKPT1, offset: [-0.8, 0, 0.1]}
      hands: {node: CKPT1, offset: [-0.35, 0, 0.65]}
  - name: CKPT2
    role: crew
    floor: CKPT2
    at: [1.5, -0.55]
    contacts:
      feet: {node: CKPT2, offset: [-0.8, 0, 0.1]}
      hands: {node: CKPT2, offset: [-0.35, 0, 0.65]}
  - {name: CBN1R, role: passenger, floor: CBN1R, at: [3.0, 0.6]}
  - {name: CBN1L, role: passenger, floor: CBN1L, at: [3.0, -0.6]}
  - {name: CBN2R, role: passenger, floor: CBN2R, at: [4.0, 0.6]}
  - {name: CBN2L, role: passenger, floor: CBN2L, at: [4.0, -0.6]}
  - {name: CBN3R, role: passenger, floor: CBN3R, at: [5.0, 0.6]}
  - {name: CBN3L, role: passenger, floor: CBN3L, at: [5.0, -0.6]}
  - {name: CBN4R, role: passenger, floor: CBN4R, at: [6.0, 0.6]}
  - {name: CBN4L, role: passenger, floor: CBN4L, at: [6.0, -0.6]}
