# Seed 000 §4.4.2 "Multi-deployment mission constrained optimization" (the §4.4.1 problem): 6 nanosatellites in LEO, low thrust.
# Table 4.10: orbits at the departure epoch (ID 0 = start orbit); the table gives no anomaly: nu = 0.
# Table 4.11: a_d in [1.0314, 1.300] DU, i_d in [66, 68] deg.
# Table 4.12: M0 = 100 kg, T = 0.5 N, Isp = 3500 s; satellites 5 kg each (30 kg of payload).
# Constraints: Table 4.15 (below). M0 is split as dry 50 kg + propellant 20 kg + payload 30 kg (the seed gives only M0; the
# fastest plan of Table 4.13 burns 10.70 kg). Optimiser: pure MOPSO, N_p = 20, M_gen = 30 (§4.4.1).
# The start epoch is not given in the seed; any epoch works (the targets are given at it).
manifest:
  schema: manifest@1
  id: seed000_4_4_2_leo6_constrained
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 50.0, propellant: 20.0, isp: 3500.0, thrust: 0.5, n_thrusters: 1, propulsion: low_thrust}
  start_orbit: {a: 1.05, e: 0.02, i: 66.0, raan: 0.0, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1", mass: 5.0, orbit: {a: 1.06, e: 0.01, i: 67.0, raan: 10.0, argp: 5.0, nu: 0.0}}
    - {id: "2", mass: 5.0, orbit: {a: 1.07, e: 0.02, i: 66.0, raan: 8.0, argp: 0.0, nu: 0.0}}
    - {id: "3", mass: 5.0, orbit: {a: 1.08, e: 0.01, i: 67.0, raan: 328.0, argp: 3.0, nu: 0.0}}
    - {id: "4", mass: 5.0, orbit: {a: 1.09, e: 0.03, i: 66.0, raan: 161.0, argp: 0.0, nu: 0.0}}
    - {id: "5", mass: 5.0, orbit: {a: 1.10, e: 0.0, i: 68.0, raan: 22.0, argp: 0.0, nu: 0.0}}
    - {id: "6", mass: 5.0, orbit: {a: 1.11, e: 0.05, i: 66.0, raan: 159.0, argp: 20.0, nu: 0.0}}
constraints:
  schema: constraints@1
  # Table 4.15: max mission duration 730 d, max release time of ID 5: 90 d.
  max_mission_days: 730.0
  max_release_days: {"5": 90.0}
  penalty_factor: 1000.0
  optimiser:
    algorithm: mopso
    mopso: {n_particles: 20, n_generations: 30}
    # seed 000 ch. 4: shape-based legs (J2-drift two-leg strategy §4.2); "analytical" selectable
    low_thrust: {fidelity: shape_based}
    leg_variables:
      a_d: [1.0314, 1.3]
      i_d: [66.0, 68.0]
