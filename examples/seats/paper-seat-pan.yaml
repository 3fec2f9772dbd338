rideq: 1
kind: network
name: paper-seat-pan
doc: >
  The helicopter seat of the paper (Table 4, after its ref. [39]) as its
  Fig. 4 draws it: the seat pan (13.5 kg) on a spring (22 600 N/m) and damper
  (750 N s/m) to the floor.  The pan is a port: the occupant sits on it
  through the cushion, which belongs to the occupant model
  (../occupants/wan-schimmels-on-cushion.yaml: the modified Wan-Schimmels
  model whose seat element is the cushion).  An empty seat is the pan alone
  (2 states), an occupied one the pan and the four body masses (10 states,
  the count of the paper's section 3.3).  The ISO rating point is the pan
  (what a seat-pad accelerometer on a stiff cushion reads).  The series
  wiring (cushion and the body's own k1/c1 in series through a massless
  surface) is paper-seat.yaml.
axis: z
params:
  m_s: 13.5       # seat pan, kg
  k_s: 22600.0    # seat frame, N/m
  c_s: 750.0      # N s/m
ports: [floor, pan]
nodes:
  pan: {mass: m_s}
elements:
  - {kelvin: [floor, pan], k: k_s, c: c_s, name: frame}
outputs:
  pan: {node: pan, quantity: acceleration}
