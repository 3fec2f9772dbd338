rideq: 1
kind: plant
name: nastran-no-file
source:
  modal:
    nastran:
      op4: data/nastran-nope.op4
      shapes: PHG
      eigenvalues: LAMA
      grids: [101, 102, {spoint: 900}]
inputs:
  - {name: hub, grid: 101, component: T3}
  - {name: seat, grid: 102, component: T3}
