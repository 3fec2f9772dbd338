# 25 undeclared nodes: 20 errors with suggestions, the rest counted.
rideq: 1
kind: network
ports: [p]
nodes: {q: {mass: 1}}
elements:
  - {spring: [p, q0], k: 1}
  - {spring: [p, q1], k: 1}
  - {spring: [p, q2], k: 1}
  - {spring: [p, q3], k: 1}
  - {spring: [p, q4], k: 1}
  - {spring: [p, q5], k: 1}
  - {spring: [p, q6], k: 1}
  - {spring: [p, q7], k: 1}
  - {spring: [p, q8], k: 1}
  - {spring: [p, q9], k: 1}
  - {spring: [p, q10], k: 1}
  - {spring: [p, q11], k: 1}
  - {spring: [p, q12], k: 1}
  - {spring: [p, q13], k: 1}
  - {spring: [p, q14], k: 1}
  - {spring: [p, q15], k: 1}
  - {spring: [p, q16], k: 1}
  - {spring: [p, q17], k: 1}
  - {spring: [p, q18], k: 1}
  - {spring: [p, q19], k: 1}
  - {spring: [p, q20], k: 1}
  - {spring: [p, q21], k: 1}
  - {spring: [p, q22], k: 1}
  - {spring: [p, q23], k: 1}
  - {spring: [p, q24], k: 1}
