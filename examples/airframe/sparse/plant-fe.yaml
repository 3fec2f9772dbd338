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
  (writes examples/airframe/sparse/fe/, about 60 MB).  The named grids carry the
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
  CKPT1: 394
  CKPT2: 396
  CBN1R: 403
  CBN1L: 405
  CBN2R: 409
  CBN2L: 411
  CBN3R: 415
  CBN3L: 417
  CBN4R: 421
  CBN4L: 423
  frame_fl: 435
  frame_fr: 433
  frame_al: 441
  frame_ar: 439
  gearbox: 574
  hub: 575
channels:
  strut_fl_top: {node: gearbox, direction: [0.4, 0.35, 0.9]}
  strut_fl_bot: {node: frame_fl, direction: [0.4, 0.35, 0.9]}
  strut_fr_top: {node: gearbox, direction: [0.4, -0.35, 0.9]}
  strut_fr_bot: {node: frame_fr, direction: [0.4, -0.35, 0.9]}
  strut_al_top: {node: gearbox, direction: [-0.4, 0.35, 0.9]}
  strut_al_bot: {node: frame_al, direction: [-0.4, 0.35, 0.9]}
  strut_ar_top: {node: gearbox, direction: [-0.4, -0.35, 0.9]}
  strut_ar_bot: {node: frame_ar, direction: [-0.4, -0.35, 0.9]}
