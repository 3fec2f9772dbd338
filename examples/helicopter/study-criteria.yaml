rideq: 1
kind: study
name: example-helicopter-criteria
doc: >
  The example study (study.yaml: the same plant, loads, seats and
  configurations) with three stations rated without an occupant - the
  pilots' cockpit floors (nodes CKPT1, CKPT2) and the instrument panel (the
  nose node n1, x and z) - every contact point of the seated body
  (seats-contacts.yaml: backrest, feet on the floor, the pilots' feet on the
  pedals and right hand on the cyclic grip), and the per-harmonic levels of
  every seat and station against the ILLUSTRATIVE criteria of
  examples/criteria/illustrative-vibration-limits.yaml (not a standard;
  docs/criteria.md).  rotor: 1/rev = N_b/rev / 5 (297 rpm), 5 blades.
plant: plant.yaml
loads: loads.yaml
seatmap: seats-contacts.yaml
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
stations:
  - {name: cockpit_floor, node: CKPT1}
  - {name: panel, channels: {x: n1.x, z: n1.z}}
criteria: ../criteria/illustrative-vibration-limits.yaml
rotor: {frequency: "f_target/5", blades: 5}
