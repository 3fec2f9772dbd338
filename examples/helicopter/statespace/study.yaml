rideq: 1
kind: study
name: example-helicopter-statespace
doc: >
  The example study with the plant read back through the statespace route:
  plant.mat and plant.mat.yaml in this folder are written by
  `rideq export ../plant.yaml -o plant.mat` (make demo does it; they are not
  kept in the repository).  Its ratings equal those of ../study.yaml to about
  1e-12 (tests/cli/study_routes.sh).
plant: plant.mat.yaml
loads: ../loads.yaml
seatmap: ../seats.yaml
params:
  f_target: 24.75
  m_msa: 15.0
  m_mva: 25.0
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
