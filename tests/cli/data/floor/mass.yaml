rideq: 1
kind: network
name: floor-mass
doc: A 1e9 kg mass on a 1 N/m spring, a floor that the seat does not load (a seat of 100 kg moves it by 1e-7).
axis: z
params: {M: 1.0e9}
nodes:
  m: {mass: M}
elements:
  - {spring: [m, ground], k: 1.0}     # 5e-6 Hz: a free mass at the rated frequencies
