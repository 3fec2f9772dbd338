rideq: 1
kind: study
name: floor-record
seatmap: seats.yaml
floor:
  fs: 5000
  settle: 10
  records:
    - {seat: S, file: sine.csv}
rating: {purpose: comfort, exposure: 60}
