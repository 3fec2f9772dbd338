# An escaped NUL in a use: path is an error, not a cut at the NUL (issue 18).
rideq: 1
kind: network
use: "a\0b.yaml"
