rideq: 1
kind: loads
name: hub-loads-nb-rev
doc: >
  Main-rotor hub forces at N_b/rev (paper Table 3: maximum estimated
  components relative to take-off weight; phases not available, taken as 0),
  for the example helicopter with a 5-blade rotor at 297 rpm (N_b/rev =
  24.75 Hz).  TOW is the take-off mass of the model itself: airframe
  6588.6 kg + ten seats 135 kg + ten occupants 606.7 kg = 7330.3 kg;
  take_off_mass names it so that rideq run states it beside the mass it
  computes from the model (and warns beyond 5 %).  rotor_speed: the governor
  band, 97-103 % of the nominal rpm in 13 speeds: the harmonic frequency
  follows rpm, the amplitudes (written without rpm) stay at their nominal
  values (docs/studies.md, "Rotor-speed bands").
params:
  TOW: 7330.0    # take-off mass, kg: the example model with a full cabin (rideq run prints both)
  rpm: 297.0
  N_b: 5
take_off_mass: TOW
rotor_speed:
  param: rpm                             # the param that is the rotor speed
  band: {from: 97, to: 103, points: 13}  # percent of its nominal value
harmonics:
  - name: Nb_rev
    frequency: "N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.036*TOW*g", phase: 0}
      hub.y: {amplitude: "0.014*TOW*g", phase: 0}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
