# Seed 000 §5.2.2 case 2: the case-1 Walker constellation with 5 nanosatellites (10 kg) per plane, 72 deg apart
# (slots 0, 72, 144, 216, 288 deg of mean argument of latitude from the first release on the plane).
# The seed gives no start orbit for the Walker cases: the vehicle starts on the plane of the first satellite it
# releases (start_on_first_orbit; the order's first plane is free, as the seed's order [5, 6, 7, 8, 1, 2, 3, 4]
# suggests). Plane k has RAAN (k - 1) x 360 / N_planes deg (Table 5.5: a 1.1568 DU, e 0, i 53 deg).
# Phasing (seed 000 §4.3): impulsive approximation with the gravity loss of eq. 4.2, a_2 > 0.97 a_1
# (N_rev = 5, a_2 = 1.1257 DU for 72 deg). Table 5.6 settings and Table 5.7 bounds as case 1.
# eq. 5.1: M_v = 0.0755 M_s + 50.252 + M_s = 480.45 kg for M_s = 400 kg carried;
# dry (structure) = M_v - M_s = 80.452 kg, propellant = M_0 - M_v = 219.548 kg (M_0 = 700 kg);
# 5 RIT 2X thrusters x 0.171 N = 0.855 N, Isp 3500 s (seed 000 §5.1).
manifest:
  schema: manifest@1
  id: seed000_5_2_2_walker8x5
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 80.452, propellant: 219.548, isp: 3500.0, thrust: 0.171, n_thrusters: 5, propulsion: low_thrust}
  start_orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "1.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "1.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "1.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "1.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "2.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "2.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "2.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "2.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "2.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "3.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "3.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "3.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "3.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "3.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "4.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "4.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "4.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "4.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "4.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "5.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "5.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "5.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "5.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "5.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "6.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "6.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "6.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "6.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "6.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "7.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "7.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "7.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "7.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "7.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 0.0}, slot: 288.0}
    - {id: "8.1", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}, slot: 0.0}
    - {id: "8.2", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}, slot: 72.0}
    - {id: "8.3", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}, slot: 144.0}
    - {id: "8.4", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}, slot: 216.0}
    - {id: "8.5", mass: 10.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 0.0}, slot: 288.0}
constraints:
  schema: constraints@1
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 4, n_particles: [20, 15], n_generations: [40, 20]}
    low_thrust: {fidelity: shape_based}
    start_on_first_orbit: true
    phasing: {f_bound: 0.97, model: circular_hohmann}
    leg_variables:
      a_d: [1.0314, 1.5]
      i_d: [53.0, 53.0]
