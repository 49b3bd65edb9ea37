# Seed 001 §4 Case 1 "Constellation mission" (Table 1): 6 micro-satellites of 50 kg, 3 per
# orbit on two sun-synchronous orbits (600 km, i 97.79; 800 km, i 98.60), 120 deg apart within
# each orbit; disposal orbit [D] at 300 km, i 98, RAAN 54. Upper stage: 1000 kg dry, 1500 kg of
# propellant, Isp 450 s, impulsive. a = (6378.137 + h) / 6378.137 DU; omega is '-' in the
# table: 0. The route starts on the orbit of the first satellite released, chosen by the
# optimiser, at no cost (seed 001 §2.1; start_on_first_orbit). The slots are offsets from the
# first release on each orbit (docs/routing.md). RAANs are equal, so no J2-drift legs
# (exploit_j2: false): phasing on the same orbit, Lambert between orbits (seed 001 §3.3).
# Optimiser: P-ACO (seed 001 gives no settings; these are this project's).
manifest:
  schema: manifest@1
  id: seed001_case1_constellation
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 1000.0, propellant: 1500.0, isp: 450.0, propulsion: impulsive}
  start_orbit: {a: 1.0940714, e: 0.0, i: 97.79, raan: 54.0}
  satellites:
    - {id: "1a", mass: 50.0, slot: 0.0, orbit: {a: 1.0940714, e: 0.0, i: 97.79, raan: 54.0}}
    - {id: "1b", mass: 50.0, slot: 120.0, orbit: {a: 1.0940714, e: 0.0, i: 97.79, raan: 54.0}}
    - {id: "1c", mass: 50.0, slot: 240.0, orbit: {a: 1.0940714, e: 0.0, i: 97.79, raan: 54.0}}
    - {id: "2a", mass: 50.0, slot: 0.0, orbit: {a: 1.1254285, e: 0.0, i: 98.60, raan: 54.0}}
    - {id: "2b", mass: 50.0, slot: 120.0, orbit: {a: 1.1254285, e: 0.0, i: 98.60, raan: 54.0}}
    - {id: "2c", mass: 50.0, slot: 240.0, orbit: {a: 1.1254285, e: 0.0, i: 98.60, raan: 54.0}}
  disposal_orbit: {a: 1.0470357, e: 0.0, i: 98.0, raan: 54.0}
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
    phasing: {f_bound: 0.97, model: tangent_ellipse}
