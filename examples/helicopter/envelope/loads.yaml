rideq: 1
kind: loads
name: hub-loads-envelope
doc: >
  The N_b/rev hub forces of ../loads.yaml (paper Table 3, taken here as the
  levels at 150 kt) scaled with airspeed by an illustrative envelope shape:
  high in transition (about 30 kt, where the rotor meets its own wake),
  lowest at moderate speed, rising again towards maximum speed.  A sweep
  varies `airspeed` as loads.airspeed together with plant.airspeed.
params:
  airspeed: 80   # kt
  TOW: 7330.0    # take-off mass, kg: the example with a full cabin (../loads.yaml)
  rpm: 297.0
  N_b: 5
  level: "0.35 + 0.45*exp(-((airspeed - 30)/18)^2) + 0.65*(airspeed/150)^4"
take_off_mass: TOW
harmonics:
  - name: Nb_rev
    frequency: "N_b*rpm/60"
    forces:
      hub.x: {amplitude: "level*0.036*TOW*g", phase: 0}
      hub.y: {amplitude: "level*0.014*TOW*g", phase: 0}
      hub.z: {amplitude: "level*0.164*TOW*g", phase: 0}
