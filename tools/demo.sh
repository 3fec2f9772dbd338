#!/bin/sh
# `make demo`: run the example helicopter study (the embedded default):
# baseline, strut absorbers (msa), mast absorber (mva) and both, every seat
# rated per ISO 2631-1; results in build/demo/.  Also exports the plant to a
# MAT-file for examples/helicopter/statespace/study.yaml (the statespace
# route of the same study) and writes the operating-point models of the
# flight-envelope plant (examples/helicopter/envelope/generate.sh).
set -e
RIDEQ=${1:-build/rideq}
OUT=$(dirname "$RIDEQ")/demo
"$RIDEQ" export examples/helicopter/plant.yaml -o examples/helicopter/statespace/plant.mat
sh examples/helicopter/envelope/generate.sh "$RIDEQ"
"$RIDEQ" run examples/helicopter/study.yaml --overall -o "$OUT"
