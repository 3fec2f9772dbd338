rideq: 1
kind: loads
name: hub-loads-nb-rev-nominal
doc: >
  The main-rotor hub forces at N_b/rev of examples/helicopter/loads.yaml at
  the nominal rotor speed only (no rotor-speed band): one harmonic, one
  sparse factorisation of the finite-element airframe per study.
params:
  TOW: 7330.0    # take-off mass, kg (examples/helicopter/loads.yaml)
  rpm: 297.0
  N_b: 5
take_off_mass: TOW
harmonics:
  - name: Nb_rev
    frequency: "N_b*rpm/60"
    forces:
      hub.x: {amplitude: "0.036*TOW*g", phase: 0}
      hub.y: {amplitude: "0.014*TOW*g", phase: 0}
      hub.z: {amplitude: "0.164*TOW*g", phase: 0}
