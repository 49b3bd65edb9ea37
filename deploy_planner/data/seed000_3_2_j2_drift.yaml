# seed 000 §3.2 numerical example: Tables 3.2 (orbits) and 3.3 (bounds); M0 = 100 kg, Isp = 350 s.
# KP_1's periapsis (0.99 DU) lies below the Earth's surface, as printed in the seed; the example
# is reproduced as given, so no minimum-periapsis check is applied (r_min: 0).
body: earth
epoch: "2026-01-01T00:00:00Z"
vehicle: {mass: 100.0, isp: 350.0}
from: {a: 1.1, e: 0.1, i: 67.0, raan: 30.0, argp: 0.0, nu: 0.0}
to: {a: 1.3, e: 0.0, i: 67.0, raan: 0.0, argp: 0.0, nu: 0.0}
bounds:
  a_d: [1.05, 1.5]
  i_d: [67.0, 67.0]
samples: 50000
seed: 1
r_min: 0.0
