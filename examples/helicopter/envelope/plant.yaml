rideq: 1
kind: plant
name: example-helicopter-envelope
doc: >
  The example helicopter across its flight envelope: one state-space model
  per airspeed (0, 40, 80, 120 and 150 kt), all in the coordinates
  x = [q; q'] of the stick model, interpolated element-wise by a not-a-knot
  cubic spline to the airspeed of `params:` (which a sweep varies as
  plant.airspeed).  The models v000.mat ... v150.mat are written by
  generate.sh (make demo runs it; they are not kept in the repository).
params:
  airspeed: 80   # kt
source:
  parametric:
    method: cubic
    grid:
      airspeed: [0, 40, 80, 120, 150]
    points:
      - {airspeed: 0, statespace: {mat: v000.mat}}
      - {airspeed: 40, statespace: {mat: v040.mat}}
      - {airspeed: 80, statespace: {mat: v080.mat}}
      - {airspeed: 120, statespace: {mat: v120.mat}}
      - {airspeed: 150, statespace: {mat: v150.mat}}
inputs:
  - hub.x
  - hub.y
  - hub.z
  - strut_fl_top
  - strut_fl_bot
  - strut_fr_top
  - strut_fr_bot
  - strut_al_top
  - strut_al_bot
  - strut_ar_top
  - strut_ar_bot
  - CKPT1.x
  - CKPT1.y
  - CKPT1.z
  - CKPT2.x
  - CKPT2.y
  - CKPT2.z
  - CBN1R.x
  - CBN1R.y
  - CBN1R.z
  - CBN1L.x
  - CBN1L.y
  - CBN1L.z
  - CBN2R.x
  - CBN2R.y
  - CBN2R.z
  - CBN2L.x
  - CBN2L.y
  - CBN2L.z
  - CBN3R.x
  - CBN3R.y
  - CBN3R.z
  - CBN3L.x
  - CBN3L.y
  - CBN3L.z
  - CBN4R.x
  - CBN4R.y
  - CBN4R.z
  - CBN4L.x
  - CBN4L.y
  - CBN4L.z
outputs:
  - hub.x
  - hub.y
  - hub.z
  - strut_fl_top
  - strut_fl_bot
  - strut_fr_top
  - strut_fr_bot
  - strut_al_top
  - strut_al_bot
  - strut_ar_top
  - strut_ar_bot
  - CKPT1.x
  - CKPT1.y
  - CKPT1.z
  - CKPT2.x
  - CKPT2.y
  - CKPT2.z
  - CBN1R.x
  - CBN1R.y
  - CBN1R.z
  - CBN1L.x
  - CBN1L.y
  - CBN1L.z
  - CBN2R.x
  - CBN2R.y
  - CBN2R.z
  - CBN2L.x
  - CBN2L.y
  - CBN2L.z
  - CBN3R.x
  - CBN3R.y
  - CBN3R.z
  - CBN3L.x
  - CBN3L.y
  - CBN3L.z
  - CBN4R.x
  - CBN4R.y
  - CBN4R.z
  - CBN4L.x
  - CBN4L.y
  - CBN4L.z
