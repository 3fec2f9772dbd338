rideq: 1
kind: loads
params: {rpm: 297}
rotor_speed:
  param: rpm
  band: {from: 97, to: 103, points: 2.5}
harmonics:
  - frequency: "5*rpm/60"
    forces: {hub.z: 1}
