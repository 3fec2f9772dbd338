#!/bin/sh
# Write the operating-point models that plant.yaml interpolates:
# v000.mat, v040.mat, v080.mat, v120.mat, v150.mat (airspeed in kt), each the
# example helicopter as a state space x = [q; q'] (312 states, the same
# coordinates at every point) with the 41 channels the envelope study uses.
#
# What changes with airspeed here is illustrative, not flight-test data:
# the superimposed modal damping grows with dynamic pressure,
#   zeta = 0.02 + 0.02 (V/150)^2,
# and the rotor's effective mass at the hub with advance ratio,
#   m_hub = 450 + 60 (V/150)^2 kg.
# A MASST-like tool would write these files from its own models.
#
# usage: generate.sh [RIDEQ [DIR]]   (default build/rideq, this directory)
set -eu
RIDEQ=${1:-build/rideq}
HERE=$(cd "$(dirname "$0")" && pwd)
DIR=${2:-$HERE}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
CH=hub.x,hub.y,hub.z
for s in fl fr al ar; do CH=$CH,strut_${s}_top,strut_${s}_bot; done
for seat in CKPT1 CKPT2 CBN1R CBN1L CBN2R CBN2L CBN3R CBN3L CBN4R CBN4L; do
  CH=$CH,$seat.x,$seat.y,$seat.z
done
for V in 0 40 80 120 150; do
  tag=$(printf 'v%03d' "$V")
  cat > "$TMP/$tag-airframe.yaml" <<YAML
rideq: 1
kind: network
use: $HERE/../airframe.yaml
name: airframe-$tag
params: {m_hub: "450 + 60*($V/150)^2"}
YAML
  {
    printf 'rideq: 1\nkind: plant\nname: helicopter-%s\n' "$tag"
    printf 'source: {network: %s-airframe.yaml}\n' "$tag"
    printf 'damping: {modal: "0.02 + 0.02*(%s/150)^2"}\n' "$V"
    sed -n '/^channels:/,$p' "$HERE/../plant.yaml"
  } > "$TMP/$tag.yaml"
  "$RIDEQ" export "$TMP/$tag.yaml" -o "$TMP/$tag.mat" --channels "$CH"
  mv "$TMP/$tag.mat" "$DIR/$tag.mat"
done
