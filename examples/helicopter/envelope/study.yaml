rideq: 1
kind: study
name: example-helicopter-envelope
doc: >
  The example study on the parametric plant of this folder, at the airspeed
  of plant.yaml and loads.yaml (80 kt): the baseline, the strut absorbers
  (msa), the mast absorber (mva) and both.  sweep.yaml rates it across the
  envelope.
plant: plant.yaml
loads: loads.yaml
seatmap: ../seats.yaml
params:
  f_target: 24.75   # N_b/rev, Hz
  m_msa: 15.0       # tuning mass per strut, kg
  m_mva: 25.0       # mast absorber mass, kg
configurations:
  baseline: {}
  msa:
    devices:
      - {name: msa_fl, use: ../msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fl_top, B: strut_fl_bot}}
      - {name: msa_fr, use: ../msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fr_top, B: strut_fr_bot}}
      - {name: msa_al, use: ../msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_al_top, B: strut_al_bot}}
      - {name: msa_ar, use: ../msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_ar_top, B: strut_ar_bot}}
  mva:
    devices:
      - {name: mva, use: ../../absorbers/mva-mast-absorber.yaml, params: {m_a: m_mva}, attach: {hub: hub}}
  msa+mva:
    compose: [msa, mva]
baseline: baseline
rating: {purpose: comfort, exposure: 3600}
