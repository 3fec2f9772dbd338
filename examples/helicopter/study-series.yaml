rideq: 1
kind: study
use: study.yaml
name: example-helicopter-series
doc: >
  The example study with the alternative seat wiring (seats-series.yaml:
  cushion in series with the Wan-Schimmels k1/c1 through a massless seat
  surface, 11 states per occupied seat, rated at that surface), for
  comparison with the paper's wiring of seats.yaml (docs/paper.md, Fig. 4).
seatmap: seats-series.yaml
