rideq: 1
kind: plant
name: fe-airframe
doc: >
  The example helicopter as a finite-element-like airframe of about 10^5
  DOFs (gen_airframe.py: a space frame of 18 928 aluminium beam elements, a
  cabin tube with floor and transmission deck, a tail boom, the gearbox on
  four struts, mast and hub), used as the plant itself: sparse M, C, K and a
  sparse LU per harmonic, no modal truncation.  The matrices are not in the
  repository: run `/usr/bin/python3 examples/airframe/gen_airframe.py` first
  (writes examples/airframe/fe/, about 60 MB).  The named grids carry the
  stick model's names (examples/helicopter/airframe.yaml), so its loads,
  seat map and devices apply unchanged; the strut channels are along the
  struts, as in examples/helicopter/plant.yaml.
source:
  sparse:
    M: fe/M.mtx
    K: fe/K.mtx
    C: fe/C.mtx          # C = beta K: 2 % of critical at N_b/rev
    dofs: fe/dofs.csv
grids:
  CKPT1: 12580
  CKPT2: 12582
  CBN1R: 12631
  CBN1L: 12633
  CBN2R: 12665
  CBN2L: 12667
  CBN3R: 12699
  CBN3L: 12701
  CBN4R: 12733
  CBN4L: 12735
  frame_fl: 13298
  frame_fr: 13296
  frame_al: 13332
  frame_ar: 13330
  gearbox: 17865
  hub: 17866
channels:
  strut_fl_top: {node: gearbox, direction: [0.4, 0.35, 0.9]}
  strut_fl_bot: {node: frame_fl, direction: [0.4, 0.35, 0.9]}
  strut_fr_top: {node: gearbox, direction: [0.4, -0.35, 0.9]}
  strut_fr_bot: {node: frame_fr, direction: [0.4, -0.35, 0.9]}
  strut_al_top: {node: gearbox, direction: [-0.4, 0.35, 0.9]}
  strut_al_bot: {node: frame_al, direction: [-0.4, 0.35, 0.9]}
  strut_ar_top: {node: gearbox, direction: [-0.4, -0.35, 0.9]}
  strut_ar_bot: {node: frame_ar, direction: [-0.4, -0.35, 0.9]}
