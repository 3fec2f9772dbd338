rideq: 1
kind: study
name: example-helicopter-random
doc: >
  The paper's main job on the example helicopter (docs/paper.md): the
  baseline, one mass-spring absorber per gearbox strut (msa, the paper's
  undamped Eq. 17 device tuned to N_b/rev), the mast vibration absorber
  (mva, Eq. 18, 2 % damping), and both (msa+mva), each rated per seat for a
  fully occupied cabin at the nominal rotor speed and over the 97-103 %
  band of loads.yaml.  study-band.yaml adds the strut absorber a designer
  would build for that band and rates at the band's worst.
plant: plant.yaml
loads: loads-random.yaml
seatmap: seats.yaml
params:
  f_target: 24.75   # N_b/rev, Hz: the paper's tuning of the MSA and the MVA
  m_msa: 15.0       # tuning mass per strut, kg
  m_mva: 25.0       # mast absorber mass, kg
configurations:
  baseline: {}
  msa:
    devices:
      - {name: msa_fl, use: msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fl_top, B: strut_fl_bot}}
      - {name: msa_fr, use: msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fr_top, B: strut_fr_bot}}
      - {name: msa_al, use: msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_al_top, B: strut_al_bot}}
      - {name: msa_ar, use: msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_ar_top, B: strut_ar_bot}}
  mva:
    devices:
      - {name: mva, use: ../absorbers/mva-mast-absorber.yaml, params: {m_a: m_mva}, attach: {hub: hub}}
  msa+mva:
    compose: [msa, mva]
baseline: baseline
rating: {purpose: comfort, exposure: 3600, rotor_speed: nominal}
