rideq: 1
kind: plant
name: nastran-missing-grid
source:
  modal:
    nastran:
      op4: data/nastran-modes.op4
      shapes: PHG
      eigenvalues: LAMA
      grids: [101, 102, {spoint: 900}]
inputs:
  - {name: hub, grid: 101, component: T3}
  - {name: seat, grid: 103, component: T3}
