rideq: 1
kind: network
name: wan-schimmels-on-cushion
doc: >
  The paper's occupant (its Fig. 4, "modified Wan-Schimmels"): the four-mass
  Wan & Schimmels (1995) seated human (wan-schimmels-1995.yaml) whose seat
  element k1/c1 is replaced by the seat cushion of Table 4 (37 700 N/m,
  159 N s/m): the abdomen rests on the seat pan through the cushion alone.
  The port 'seat' is the seat pan (../seats/paper-seat-pan.yaml).  Body
  values as in wan-schimmels-1995.yaml (Liang & Chiang 2006's tabulation).
axis: z
params:
  k_c: 37700.0  # cushion (replaces k1), N/m
  c_c: 159.0    # cushion (replaces c1), N s/m
  m1: 36.0      # abdomen (pelvis), kg
  m2: 5.5       # bowels (viscera), kg
  m3: 15.0      # chest (upper torso), kg
  m4: 4.17      # head, kg
  k2: 20000.0   # abdomen - bowels
  c2: 330.0
  k3: 10000.0   # bowels - chest
  c3: 200.0
  k4: 134400.0  # chest - head
  c4: 250.0
  k31: 192000.0 # abdomen - chest (spine)
  c31: 909.09
ports: [seat]
nodes:
  abdomen: {mass: m1}
  bowels: {mass: m2}
  chest: {mass: m3}
  head: {mass: m4}
elements:
  - {kelvin: [seat, abdomen], k: k_c, c: c_c, name: cushion}
  - {kelvin: [abdomen, bowels], k: k2, c: c2}
  - {kelvin: [bowels, chest], k: k3, c: c3}
  - {kelvin: [chest, head], k: k4, c: c4}
  - {kelvin: [abdomen, chest], k: k31, c: c31, name: spine}
outputs:
  head: {node: head, quantity: acceleration}
  chest: {node: chest, quantity: acceleration}
