rideq: 1
kind: loads
name: floor-sine
doc: A force of 1e9 N at f_hz on the 1e9 kg mass, a floor acceleration of about 1 m/s^2 peak.
params: {f_hz: 5.0}
harmonics:
  - frequency: f_hz
    forces: {m.z: 1.0e9}
