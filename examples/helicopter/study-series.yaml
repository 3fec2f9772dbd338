rideq: 1
kind: study
name: example-helicopter-series
doc: >
  The example study (study.yaml) with the alternative seat wiring of
  seats-series.yaml: the cushion in series with the Wan-Schimmels k1/c1
  through a massless seat surface (11 states per occupied seat), rated at
  that surface; kept to compare with the paper's wiring (docs/paper.md,
  Fig. 4).
plant: plant.yaml
loads: loads.yaml
seatmap: seats-series.yaml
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
