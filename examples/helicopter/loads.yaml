rideq: 1
kind: loads
name: hub-loads-nb-rev
doc: >
  Main-rotor hub forces at N_b/rev (paper Table 3: maximum estimated
  components relative to take-off weight; phases not available, taken as 0),
  for a 6.4 t helicopter with a 5-blade rotor at 297 rpm (N_b/rev = 24.75 Hz).
params:
  TOW: 6400.0    # take-off weight, kg
  rpm: 297.0
  N_b: 5
take_off_mass: TOW
rotor_speed:
  param: rpm
  band: {from: 97, to: 103, points: 13}
harmonics:
  - name: Nb_rev
    frequency: "N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.036*TOW*g", phase: 0}
      hub.y: {amplitude: "0.014*TOW*g", phase: 0}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
