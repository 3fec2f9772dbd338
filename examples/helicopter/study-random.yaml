rideq: 1
kind: study
name: example-helicopter-random
doc: >
  The example helicopter's four configurations (baseline, msa, mva,
  msa+mva, as in study.yaml) under the broadband hub forces of
  loads-random.yaml instead of the N_b/rev harmonics: each seat's response
  spectrum from the coupled frequency response, rated by the Gaussian
  estimators of a_w, VDV and MTVV over the exposure (docs/theory.md,
  "Random loads").  Absorbers tuned to N_b/rev do little against a flat
  spectrum: msa+mva takes PI from 0.0410 to 0.0402 m/s^2 (2 %), where it
  removes 92 % of the harmonic study's.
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
