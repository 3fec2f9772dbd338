#!/bin/sh
# `make demo`: run the example helicopter study (the embedded default):
# baseline, strut absorbers (msa), mast absorber (mva) and both, every seat
# rated per ISO 2631-1 over the rotor-speed band of its loads, with the
# overall rating; results in build/demo/.  Then the band study
# (study-band.yaml: the damped strut absorber beside the paper's undamped
# one, rated at the band's worst) into build/demo/band/, and the figures
# docs/paper.md shows copied into docs/img/paper/.  Also exports the plant
# to a MAT-file for examples/helicopter/statespace/study.yaml (the
# statespace route of the same study) and writes the operating-point models
# of the flight-envelope plant (examples/helicopter/envelope/generate.sh).
set -e
RIDEQ=${1:-build/rideq}
OUT=$(dirname "$RIDEQ")/demo
"$RIDEQ" export examples/helicopter/plant.yaml -o examples/helicopter/statespace/plant.mat
sh examples/helicopter/envelope/generate.sh "$RIDEQ"
"$RIDEQ" run examples/helicopter/study.yaml --overall -o "$OUT"
"$RIDEQ" run examples/helicopter/study-band.yaml -o "$OUT/band"
IMG=docs/img/paper
mkdir -p "$IMG"
for f in weighting comfort-msa comfort-mva comfort-msa+mva overall seatmap-baseline; do
  cp "$OUT/plots/$f.svg" "$IMG/$f.svg"
done
cp "$OUT/band/plots/band-pi.svg" "$IMG/band-pi.svg"
echo "figures of docs/paper.md in $IMG/"
