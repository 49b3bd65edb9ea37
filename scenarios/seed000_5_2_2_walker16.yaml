# Seed 000 §5.2.2 case 3: Walker constellation of 16 planes 22.5 deg apart, one 10 kg nanosatellite per plane.
# The seed gives no start orbit for the Walker cases: the vehicle starts on the plane of the first satellite it
# releases (start_on_first_orbit; the order's first plane is free, as the seed's order [5, 6, 7, 8, 1, 2, 3, 4]
# suggests). Plane k has RAAN (k - 1) x 360 / N_planes deg (Table 5.5: a 1.1568 DU, e 0, i 53 deg).
# "The same number of thrusters as before was kept": read as case 1's two thrusters (case 3 is "the same
# problem as in case 1"); case 2 had five. Table 5.8: hybrid r = 4, N_p 30/25/20/15, M_gen 50/40/30/20;
# bounds of Table 5.7.
# eq. 5.1: M_v = 0.0755 M_s + 50.252 + M_s = 222.33 kg for M_s = 160 kg carried;
# dry (structure) = M_v - M_s = 62.332 kg, propellant = M_0 - M_v = 77.668 kg (M_0 = 300 kg);
# 2 RIT 2X thrusters x 0.171 N = 0.342 N, Isp 3500 s (seed 000 §5.1).
manifest:
  schema: manifest@1
  id: seed000_5_2_2_walker16
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 62.332, propellant: 77.668, isp: 3500.0, thrust: 0.171, n_thrusters: 2, propulsion: low_thrust}
  start_orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}}
    - {id: "2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 22.5, argp: 0.0, nu: 0.0}}
    - {id: "3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}}
    - {id: "4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 67.5, argp: 0.0, nu: 0.0}}
    - {id: "5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}}
    - {id: "6", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 112.5, argp: 0.0, nu: 0.0}}
    - {id: "7", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}}
    - {id: "8", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 157.5, argp: 0.0, nu: 0.0}}
    - {id: "9", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}}
    - {id: "10", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 202.5, argp: 0.0, nu: 0.0}}
    - {id: "11", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}}
    - {id: "12", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 247.5, argp: 0.0, nu: 0.0}}
    - {id: "13", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}}
    - {id: "14", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 292.5, argp: 0.0, nu: 0.0}}
    - {id: "15", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}}
    - {id: "16", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 337.5, argp: 0.0, nu: 0.0}}
constraints:
  schema: constraints@1
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 4, n_particles: [30, 25, 20, 15], n_generations: [50, 40, 30, 20]}
    low_thrust: {fidelity: shape_based}
    start_on_first_orbit: true
    leg_variables:
      a_d: [1.0314, 1.5]
      i_d: [53.0, 53.0]
