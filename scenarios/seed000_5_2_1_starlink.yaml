# Seed 000 §5.2.1 "Starlink replacement mission": 6 Starlink satellites (260 kg) on 6 planes, low thrust.
# Table 5.1: a 1.0862 DU, e 0, i 53 deg; RAAN 15, 30, 45, 60, 90, 105 deg. The start plane (ID 0) has its
# RAAN cell empty in the extracted table: read as 0 deg (the fastest order [1..6] of the seed and its
# a_d > a on most legs (Table 5.4) fit a start below 15 deg).
# Table 5.2: hybrid r = 3, N_p 15/10, M_gen 30/20; Table 5.3: a_d [1.0314, 1.25] DU, i_d 53 deg.
# Max mission duration 2 years (730 d, §5.2.1).
# eq. 5.1: M_v = 0.0755 M_s + 50.252 + M_s = 1728.03 kg for M_s = 1560 kg carried;
# dry (structure) = M_v - M_s = 168.032 kg, propellant = M_0 - M_v = 271.968 kg (M_0 = 2000 kg);
# 10 RIT 2X thrusters x 0.171 N = 1.710 N, Isp 3500 s (seed 000 §5.1).
manifest:
  schema: manifest@1
  id: seed000_5_2_1_starlink
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 168.032, propellant: 271.968, isp: 3500.0, thrust: 0.171, n_thrusters: 10, propulsion: low_thrust}
  start_orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 15.0, argp: 0.0, nu: 0.0}}
    - {id: "2", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 30.0, argp: 0.0, nu: 0.0}}
    - {id: "3", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 0.0}}
    - {id: "4", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 60.0, argp: 0.0, nu: 0.0}}
    - {id: "5", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 0.0}}
    - {id: "6", mass: 260.0, orbit: {a: 1.0862, e: 0.0, i: 53.0, raan: 105.0, argp: 0.0, nu: 0.0}}
constraints:
  schema: constraints@1
  max_mission_days: 730.0
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 3, n_particles: [15, 10], n_generations: [30, 20]}
    low_thrust: {fidelity: shape_based}
    leg_variables:
      a_d: [1.0314, 1.25]
      i_d: [53.0, 53.0]
