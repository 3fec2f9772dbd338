rideq: 1
kind: network
name: mva-mast-absorber-undamped
doc: >
  The paper's Eq. 18 mast vibration absorber exactly as written: the mass
  m_a on isotropic springs k_a = m_a (2 pi f_a)^2 in the frame rotating with
  the mast, no damping (mva-mast-absorber.yaml is the same device with the
  2 % structural damping of a steel flexure).  Without a damper nothing
  depends on the sense of rotation.
space: 3d
params:
  m_a: 25.0                 # absorber mass, kg
  Omega: "2*pi*297/60"      # rotor speed, rad/s (297 rpm)
  N_b: 5                    # blades
  f_a: "N_b*Omega/(2*pi)"   # tuning: N_b/rev, Hz
  k_a: "m_a*(2*pi*f_a)^2"   # N/m, each in-plane direction
ports:
  - {node: hub, dofs: [x, y]}
nodes:
  absorber: {mass: m_a}
elements:
  - {spring: [hub, absorber], k: k_a, frame: {rotating: Omega, about: z}}
outputs:
  absorber_x: {node: absorber, dof: x, quantity: acceleration}
  absorber_y: {node: absorber, dof: y, quantity: acceleration}
