rideq: 1
kind: study
name: example-helicopter-avc
doc: >
  Active vibration control on the example helicopter beside the paper's
  passive devices (issue 23; docs/studies.md, "Active and measured
  devices"): four inertial force generators on the airframe at the gearbox
  struts' lower ends (frame_fl, frame_fr, frame_al, frame_ar, vertical),
  driven by harmonic optimal control from accelerometers on the floor under
  every seat (the steady state an adaptive AVC system converges to; the
  crew's seats weighted twice), compared with the strut absorbers (msa),
  the mast absorber (mva) and both (msa+mva) in one study.  msa_measured is
  the msa absorber given only by its dynamic stiffness as a bench would
  measure it (msa-table.csv, generated from the network by msa-table.sh):
  it reproduces msa.  avc+msa flies the force generators over the absorbers.
plant: plant.yaml
loads: loads.yaml
seatmap: seats.yaml
params:
  f_target: 24.75   # N_b/rev, Hz
  m_msa: 15.0       # tuning mass per strut, kg
  m_mva: 25.0       # mast absorber mass, kg
  effort: 1.0e-10   # AVC effort penalty, (m/s^2)^2 per N^2
  w_crew: 2.0       # AVC weight of the cockpit accelerometers (the cabin's: 1)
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
  msa_measured:
    devices:
      - {name: msa_fl, sensors: [strut_fl_top, strut_fl_bot], actuators: [strut_fl_top, strut_fl_bot], frf: {file: msa-table.csv}}
      - {name: msa_fr, sensors: [strut_fr_top, strut_fr_bot], actuators: [strut_fr_top, strut_fr_bot], frf: {file: msa-table.csv}}
      - {name: msa_al, sensors: [strut_al_top, strut_al_bot], actuators: [strut_al_top, strut_al_bot], frf: {file: msa-table.csv}}
      - {name: msa_ar, sensors: [strut_ar_top, strut_ar_bot], actuators: [strut_ar_top, strut_ar_bot], frf: {file: msa-table.csv}}
  avc:
    devices:
      - name: avc
        sensors:
          - {channel: CKPT1.z, quantity: acceleration}
          - {channel: CKPT2.z, quantity: acceleration}
          - {channel: CBN1R.z, quantity: acceleration}
          - {channel: CBN1L.z, quantity: acceleration}
          - {channel: CBN2R.z, quantity: acceleration}
          - {channel: CBN2L.z, quantity: acceleration}
          - {channel: CBN3R.z, quantity: acceleration}
          - {channel: CBN3L.z, quantity: acceleration}
          - {channel: CBN4R.z, quantity: acceleration}
          - {channel: CBN4L.z, quantity: acceleration}
        actuators: [frame_fl.z, frame_fr.z, frame_al.z, frame_ar.z]
        hoc: {weights: [w_crew, w_crew, 1, 1, 1, 1, 1, 1, 1, 1], effort: effort}
  avc+msa:
    compose: [msa, avc]
baseline: baseline
rating: {purpose: comfort, exposure: 3600, rotor_speed: nominal}
