rideq: 1
kind: loads
name: example-broadband-hub-loads
doc: >
  Illustrative broadband hub forces (not flight-test data): the random part
  of the rotor's vibratory loads, one-sided spectra in N^2/Hz from 1 to
  80 Hz, flat to 30 Hz and falling to a tenth at 80 Hz; the vertical force
  about 1 % of the weight r.m.s., the in-plane ones a third of it, the
  longitudinal and vertical forces partly correlated.
params: {TOW: 7330.0, Sz: "(0.01*TOW*g)^2/60", Sx: "Sz/9", Sy: "Sz/9"}
psd:
  frequencies: [1, 30, 80]
  forces:
    hub.z: ["Sz", "Sz", "Sz/10"]
    hub.x: ["Sx", "Sx", "Sx/10"]
    hub.y: ["Sy", "Sy", "Sy/10"]
  cross:
    - {between: [hub.x, hub.z], re: ["0.3*sqrt(Sx*Sz)", "0.3*sqrt(Sx*Sz)", "0.03*sqrt(Sx*Sz)"]}
