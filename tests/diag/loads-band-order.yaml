rideq: 1
kind: loads
params: {rpm: 297}
rotor_speed: {param: rpm, speeds: [300, 290]}
harmonics:
  - frequency: "5*rpm/60"
    forces: {hub.z: 1}
