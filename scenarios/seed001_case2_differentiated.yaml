# Seed 001 §4 Case 2 "Differentiated orbits mission" (Table 2): 6 ride-share satellites on
# near-polar circular orbits (600-750 km, i 88.5-91.5 deg, RAAN 54), masses 50-80 kg; disposal
# [D] at 300 km, i 90, RAAN 54. Upper stage: 1000 kg dry, 1500 kg propellant, Isp 450 s.
# a = (6378.137 + h) / 6378.137 DU; omega '-': 0. Starts on the first released satellite's
# orbit (seed 001 §2.1). No J2-drift legs (exploit_j2: false, the RAANs are given equal);
# the target planes still drift with J2 (docs/routing.md). Optimiser: P-ACO (this project's settings).
manifest:
  schema: manifest@1
  id: seed001_case2_differentiated
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 1000.0, propellant: 1500.0, isp: 450.0, propulsion: impulsive}
  start_orbit: {a: 1.1175892, e: 0.0, i: 90.0, raan: 54.0}
  satellites:
    - {id: "1", mass: 50.0, orbit: {a: 1.1175892, e: 0.0, i: 90.0, raan: 54.0}}
    - {id: "2", mass: 60.0, orbit: {a: 1.1019106, e: 0.0, i: 88.5, raan: 54.0}}
    - {id: "3", mass: 80.0, orbit: {a: 1.1066142, e: 0.0, i: 89.2, raan: 54.0}}
    - {id: "4", mass: 70.0, orbit: {a: 1.1128856, e: 0.0, i: 90.6, raan: 54.0}}
    - {id: "5", mass: 80.0, orbit: {a: 1.0940714, e: 0.0, i: 90.1, raan: 54.0}}
    - {id: "6", mass: 50.0, orbit: {a: 1.1097499, e: 0.0, i: 91.5, raan: 54.0}}
  disposal_orbit: {a: 1.0470357, e: 0.0, i: 90.0, raan: 54.0}
constraints:
  schema: constraints@1
  propellant_budget: 1500.0
  penalty_factor: 1000.0
  optimiser:
    algorithm: paco
    paco: {n_ants: 10, n_generations: 15, k: 5, inner: {n_particles: 20, n_generations: 20}}
    exploit_j2: false
    start_on_first_orbit: true
    tof_unit: period
    leg_variables:
      tof1: [0.2, 1.0]
      sweep: [30.0, 330.0]   # arrival anomaly after departure (seed 001 Lambert variable)
