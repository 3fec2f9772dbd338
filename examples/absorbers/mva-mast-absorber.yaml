rideq: 1
kind: network
name: mva-mast-absorber
doc: >
  Mast vibration absorber (MVA), the paper's second device (Eq. 18): a mass
  m_a on the rotor head, held by the flexural stiffness of a short beam,
  modelled as springs k_x = k_y = k_a (with a little structural damping c_a)
  in the frame rotating with the mast at Omega.  With isotropic springs the
  device is time-invariant in the fixed frame: a tuned mass at sqrt(k_a/m_a)
  acting on the hub's in-plane motion (x, y), tuned here to N_b/rev; seen
  from the rotating frame its whirl frequencies are that -+ Omega (4/rev and
  6/rev for a 5-blade rotor).  The rotating damper adds the circulatory
  stiffness c_a Omega [[0, 1], [-1, 0]] in the fixed frame (docs/networks.md).
  Rotor speed and blade number of the paper's AW139-class example;
  m_a is an engineering estimate.  The paper does not give the sense of
  rotation: sense = +1 turns the frame counterclockwise seen from above
  (about +z, z up), as the main rotor of the AW139 and of most Italian,
  American and British helicopters; -1 is the clockwise rotor of French and
  Russian designs.  zeta = 0.02 is the structural damping of a bolted steel
  flexure (1-2 %, e.g. Harris' Shock and Vibration Handbook, ch. 35).
space: 3d
params:
  m_a: 25.0                 # absorber mass, kg
  Omega: "2*pi*297/60"      # rotor speed, rad/s (297 rpm)
  sense: 1                  # +1 counterclockwise seen from above (about +z), -1 clockwise
  N_b: 5                    # blades
  f_a: "N_b*Omega/(2*pi)"   # tuning: N_b/rev, Hz
  k_a: "m_a*(2*pi*f_a)^2"   # N/m, each in-plane direction
  zeta: 0.02
  c_a: "2*zeta*m_a*2*pi*f_a"
ports:
  - {node: hub, dofs: [x, y]}
nodes:
  absorber: {mass: m_a}
elements:
  - {kelvin: [hub, absorber], k: k_a, c: c_a, frame: {rotating: "sense*Omega", about: z}}
outputs:
  absorber_x: {node: absorber, dof: x, quantity: acceleration}
  absorber_y: {node: absorber, dof: y, quantity: acceleration}
