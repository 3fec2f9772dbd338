rideq: 1
kind: study
use: study.yaml
name: population
doc: >
  "A range of biodynamic properties to account for the variability of
  different populations": every seat's occupant is the Wan-Schimmels model
  with each of its 14 masses, stiffnesses and dampings (the seat contact
  k_c, c_c being the cushion the body sits on) drawn independently
  per seat from a normal distribution about the published value with a
  coefficient of variation of 7.5 %, truncated at +-15 % (two standard
  deviations).  Seeded: the draws are the same on every machine.
  `rideq sweep population.yaml` writes the per-sample results (sweep.csv)
  and the 5th, 50th and 95th percentiles of a_v per seat and of PI per
  configuration (population.csv, population.json).
population:
  samples: 40
  seed: 2631
  per_seat: true
  params:
    occupant.m1: {dist: normal, cv: 0.075, within: 0.15}
    occupant.m2: {dist: normal, cv: 0.075, within: 0.15}
    occupant.m3: {dist: normal, cv: 0.075, within: 0.15}
    occupant.m4: {dist: normal, cv: 0.075, within: 0.15}
    occupant.k_c: {dist: normal, cv: 0.075, within: 0.15}
    occupant.k2: {dist: normal, cv: 0.075, within: 0.15}
    occupant.k3: {dist: normal, cv: 0.075, within: 0.15}
    occupant.k4: {dist: normal, cv: 0.075, within: 0.15}
    occupant.k31: {dist: normal, cv: 0.075, within: 0.15}
    occupant.c_c: {dist: normal, cv: 0.075, within: 0.15}
    occupant.c2: {dist: normal, cv: 0.075, within: 0.15}
    occupant.c3: {dist: normal, cv: 0.075, within: 0.15}
    occupant.c4: {dist: normal, cv: 0.075, within: 0.15}
    occupant.c31: {dist: normal, cv: 0.075, within: 0.15}
  percentiles: [5, 50, 95]
  results: ["pi", "a_v.max"]
