rideq: 1
kind: study
name: example-helicopter-band
doc: >
  The example study (study.yaml: baseline, msa, mva, msa+mva) with the strut
  absorber a designer would build for the governor band (msa-damped: loss
  factor 0.05, tuned 3 % above N_b/rev), alone and with the mva, every
  configuration rated at the worst speed of the 97-103 % band of
  loads.yaml (rating: {rotor_speed: worst}): the undamped msa is the best
  device exactly at N_b/rev and the worst within +-0.5 % of it; the damped
  one is modest but below the baseline over the whole band (docs/paper.md,
  "Rotor-speed band").
plant: plant.yaml
loads: loads.yaml
seatmap: seats.yaml
params:
  f_target: 24.75   # N_b/rev, Hz: the paper's tuning of the MSA and the MVA
  m_msa: 15.0       # tuning mass per strut, kg
  m_mva: 25.0       # mast absorber mass, kg
  # The damped strut absorber (msa-absorber-damped.yaml).  eta is the loss
  # factor of its springs: 0.05 is that of an elastomeric spring element
  # (natural-rubber compounds 0.05-0.15; steel springs and flexures only
  # 0.001-0.01, Harris' Shock and Vibration Handbook, 6th ed., ch. 33/35).
  # With the damping the notch is shallow, so it is tuned above N_b/rev
  # (25.5 Hz, 103 %) where it keeps the whole band below the baseline
  # (docs/paper.md, "Rotor-speed band").
  f_damped: 25.5
  eta_msa: 0.05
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
  msa-damped:
    devices:
      - {name: msad_fl, use: msa-absorber-damped.yaml, params: {f: f_damped, m_b: m_msa, eta: eta_msa}, attach: {A: strut_fl_top, B: strut_fl_bot}}
      - {name: msad_fr, use: msa-absorber-damped.yaml, params: {f: f_damped, m_b: m_msa, eta: eta_msa}, attach: {A: strut_fr_top, B: strut_fr_bot}}
      - {name: msad_al, use: msa-absorber-damped.yaml, params: {f: f_damped, m_b: m_msa, eta: eta_msa}, attach: {A: strut_al_top, B: strut_al_bot}}
      - {name: msad_ar, use: msa-absorber-damped.yaml, params: {f: f_damped, m_b: m_msa, eta: eta_msa}, attach: {A: strut_ar_top, B: strut_ar_bot}}
  msa-damped+mva:
    compose: [msa-damped, mva]
baseline: baseline
rating: {purpose: comfort, exposure: 3600, rotor_speed: worst}
