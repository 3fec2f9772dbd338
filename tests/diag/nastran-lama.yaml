rideq: 1
kind: plant
name: nastran-eigenvalues-size
source:
  modal:
    nastran:
      op4: data/nastran-modes.op4
      shapes: PHG
      eigenvalues: PHG
      grids: [101, 102, {spoint: 900}]
inputs:
  - {name: hub, grid: 101, component: T3}
