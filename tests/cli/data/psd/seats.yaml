rideq: 1
kind: seatmap
name: psd-probe
seat: {use: probe.yaml, floor: floor, surface: surface}
rating: {node: probe, axes: [z]}
seats:
  - {name: S, role: crew, floor: m}
