rideq: 1
kind: network
name: two-port-occupant
doc: An occupant with a second port (its feet on the floor), which a seat map cannot join.
axis: z
ports: [seat, feet]
nodes:
  body: {mass: 70}
elements:
  - {kelvin: [seat, body], k: 50000, c: 2000}
  - {kelvin: [feet, body], k: 20000, c: 500}
