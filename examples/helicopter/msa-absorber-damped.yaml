rideq: 1
kind: network
name: msa-absorber-damped
doc: >
  The mass-spring absorber of the paper's Eq. 17 as a device to attach in
  parallel with a gearbox strut that is already part of the plant: the
  tuning mass m_b joined to both strut terminals (A on the gearbox, B on the
  airframe) by springs k_b, acting along the strut.  With the plant's strut
  stiffness k_s the transfer stiffness is zero at the target f when
  k_b^2/k_s + 2 k_b - m_b (2 pi f)^2 = 0; k_b is its positive root.  (The
  stand-alone examples/absorbers/msa-gearbox-strut.yaml includes the strut.)
params:
  k_s: 5.0e7      # the plant's strut stiffness, N/m (airframe.yaml k_strut)
  m_b: 15.0       # tuning mass, kg
  f: 24.75        # isolation frequency, Hz
  k_b: "k_s*(-1 + sqrt(1 + m_b*(2*pi*f)^2/k_s))"
  eta: 0.1        # loss factor of the k_b springs
  c_b: "eta*k_b/(2*pi*f)"   # viscous equivalent of eta at the tuning frequency
ports: [A, B]
nodes:
  tuning_mass: {mass: m_b}
elements:
  - {kelvin: [A, tuning_mass], k: k_b, c: c_b}
  - {kelvin: [tuning_mass, B], k: k_b, c: c_b}
outputs:
  tuning_mass: {node: tuning_mass, quantity: acceleration}
