rideq: 1
kind: study
name: fe-airframe
doc: >
  The example study (examples/helicopter/study.yaml: baseline, strut
  absorbers, mast absorber, both) on the finite-element-like airframe
  (plant-fe.yaml, about 10^5 DOFs) instead of the stick model, at the
  nominal rotor speed (one harmonic).  Generate the matrices first:
  /usr/bin/python3 examples/airframe/gen_airframe.py (writes examples/airframe/sparse/fe/).  The seat map, the
  devices and the loads are the stick model study's.
plant: plant-fe.yaml
loads: loads-nb.yaml
seatmap: ../../helicopter/seats.yaml
params:
  f_target: 24.75   # N_b/rev, Hz
  m_msa: 15.0       # tuning mass per strut, kg
  m_mva: 25.0       # mast absorber mass, kg
configurations:
  baseline: {}
  msa:
    devices:
      - {name: msa_fl, use: ../../helicopter/msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fl_top, B: strut_fl_bot}}
      - {name: msa_fr, use: ../../helicopter/msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_fr_top, B: strut_fr_bot}}
      - {name: msa_al, use: ../../helicopter/msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_al_top, B: strut_al_bot}}
      - {name: msa_ar, use: ../../helicopter/msa-absorber.yaml, params: {f: f_target, m_b: m_msa}, attach: {A: strut_ar_top, B: strut_ar_bot}}
  mva:
    devices:
      - {name: mva, use: ../../absorbers/mva-mast-absorber.yaml, params: {m_a: m_mva}, attach: {hub: hub}}
  msa+mva:
    compose: [msa, mva]
baseline: baseline
rating: {purpose: comfort, exposure: 3600, rotor_speed: nominal}
