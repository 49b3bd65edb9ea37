# Seed 000 §5.3.2 "Satellites clustering choice": choose the best n = 6 of N = 9 satellites (50 kg each) and
# their order (optimiser.n_release: 6; only the 6 released are carried). Table 5.13 ("a [AU]" read as DU).
# Table 5.15: hybrid r = 3, N_p 20/10, M_gen 30/20, "stopping after two iterations": here the hybrid runs
# ceil(9/3) = 3 levels and the third only orders the satellites not carried (no legs, equal costs), see
# docs/routing.md "n of N". Table 5.14: a_d [1.0314, 1.6] DU, i_d [97, 103] deg.
# eq. 5.1: M_v = 0.0755 M_s + 50.252 + M_s = 372.90 kg for M_s = 300 kg carried;
# dry (structure) = M_v - M_s = 72.902 kg, propellant = M_0 - M_v = 127.098 kg (M_0 = 500 kg);
# 5 RIT 2X thrusters x 0.171 N = 0.855 N, Isp 3500 s (seed 000 §5.1).
manifest:
  schema: manifest@1
  id: seed000_5_3_2_cluster9c6
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 72.902, propellant: 127.098, isp: 3500.0, thrust: 0.171, n_thrusters: 5, propulsion: low_thrust}
  start_orbit: {a: 1.1, e: 0.0, i: 98.6, raan: 281.37, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1", mass: 50.0, orbit: {a: 1.1087, e: 0.0, i: 98.6, raan: 285.87, argp: 0.0, nu: 0.0}}
    - {id: "2", mass: 50.0, orbit: {a: 1.1277, e: 0.0, i: 98.65, raan: 281.37, argp: 0.0, nu: 0.0}}
    - {id: "3", mass: 50.0, orbit: {a: 1.1171, e: 0.0, i: 98.5, raan: 270.87, argp: 0.0, nu: 0.0}}
    - {id: "4", mass: 50.0, orbit: {a: 1.1152, e: 0.0, i: 98.45, raan: 270.87, argp: 0.0, nu: 0.0}}
    - {id: "5", mass: 50.0, orbit: {a: 1.4, e: 0.0, i: 98.65, raan: 200.0, argp: 0.0, nu: 0.0}}
    - {id: "6", mass: 50.0, orbit: {a: 1.3, e: 0.0, i: 98.55, raan: 50.0, argp: 0.0, nu: 0.0}}
    - {id: "7", mass: 50.0, orbit: {a: 1.2, e: 0.0, i: 98.58, raan: 70.0, argp: 0.0, nu: 0.0}}
    - {id: "8", mass: 50.0, orbit: {a: 1.25, e: 0.0, i: 98.66, raan: 6.0, argp: 0.0, nu: 0.0}}
    - {id: "9", mass: 50.0, orbit: {a: 1.37, e: 0.0, i: 98.49, raan: 134.0, argp: 0.0, nu: 0.0}}
constraints:
  schema: constraints@1
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 3, n_particles: [20, 10, 2], n_generations: [30, 20, 0]}
    low_thrust: {fidelity: shape_based}
    n_release: 6
    leg_variables:
      a_d: [1.0314, 1.6]
      i_d: [97.0, 103.0]
