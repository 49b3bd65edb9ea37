# Rideshare of 48 satellites on 12 sun-synchronous planes, impulsive tug (issue 14 item 6; docs/scaling.md).
# Planes: all at 550 km (a = 6928.137 km = 1.0862321 DU), e 0, i = 97.59296 deg = the sun-synchronous
# inclination for that a (deploy_planner.astro.j2.sso_inclination: secular J2 RAAN rate = 360 deg per
# tropical year). One altitude for all planes: the impulsive J2-drift leg needs the drift orbit's i equal to
# the target's (docs/routing.md, leg variables), so the planes differ in RAAN only.
# LTANs 10:30 to 12:20 in 10-minute steps (10.5 + p/6 h, p = 0..11; 2.5 deg of RAAN apart, 27.5 deg in all),
# given as ltan_h: the model takes RAAN = mean Sun right ascension at the start epoch + (LTAN - 12 h) x 15 deg/h
# (deploy_planner.astro.sun.ltan_to_raan), i.e. at 2025-01-01T00:00Z RAAN 258.400, 260.900, 263.399,
# 265.900, 268.400, 270.899, 273.400, 275.900, 278.399, 280.900, 283.400, 285.899 deg.
# 2-6 satellites a plane (6, 2, 4, 3, 5, 4, 6, 2, 5, 3, 4, 4). Masses drawn once (numpy default_rng(48)):
# 45 % 6U (8-12 kg), 35 % 12-16U (18-26 kg), 20 % microsatellites (50-150 kg); payload 1409.7 kg.
# Planes 3, 7 and 10 are constellation customers with evenly spaced slots (90, 60, 120 deg, relative to the
# first release on the plane); the other customers only need the orbit (no slot: released together).
# The launcher injects the tug with all satellites on plane 1 (10:30, 550 km): the start orbit.
# The tug sweeps east: drift orbits below the planes (a_d 350-525 km, 1.0549-1.0823 DU) have a faster
# nodal rate (350 km: +0.106 deg/d relative, 2.5 deg in 24 d for 2 x 112 m/s). Delta-v x drift time per
# degree is about v / (3.5 raan_dot) = 2.2 km/s d per leg, so 11 drifts of ~50 d cost ~1.2 km/s.
# Sized by hand routes (planes in LTAN order, one a_d for every drift, Hohmann-time legs) with this load:
# a_d 1.0666 DU 694.2 kg / 485 d, 1.0705 DU 597.4 kg / 597 d (feasible), 1.0627 DU short of propellant,
# 1.0744 DU over 730 d: the 700 kg load admits a band of feasible plans, none of them free.
# Tug: 300 kg dry, 700 kg propellant, Isp 320 s (bipropellant), impulsive: M0 = 2409.7 kg.
# tof1, tof2: fractions of the larger period; the Hohmann times for a_d within its bounds are 0.4892-0.4991
# (0.5 ((a_1 + a_d) / 2 a_1)^1.5); a 180-deg Lambert arc away from them costs much more (0.495 instead of 0.490
# at a_d 1.06: 135 instead of 96 m/s), hence the narrow bounds.
# Phasing: tangent ellipse, f_bound 0.998 (waiting orbit within 0.2 % of a: 15.1 m/s a manoeuvre, 0.062 d per
# degree of phase). Mission at most 730 d. Optimiser: hybrid r = 6 (8 levels), 28-53 s on the 2-core machine,
# feasible at seeds 0-4.
manifest:
  schema: manifest@1
  id: rideshare48_sso_impulsive
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 300.0, propellant: 700.0, isp: 320.0, propulsion: impulsive}
  start_orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "P01.1", mass: 10.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P01.2", mass: 23.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P01.3", mass: 24.9, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P01.4", mass: 22.2, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P01.5", mass: 19.7, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P01.6", mass: 8.3, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.5, argp: 0.0, nu: 0.0}}
    - {id: "P02.1", mass: 21.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.6667, argp: 0.0, nu: 0.0}}
    - {id: "P02.2", mass: 9.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.6667, argp: 0.0, nu: 0.0}}
    - {id: "P03.1", mass: 23.7, slot: 0.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.8333, argp: 0.0, nu: 0.0}}
    - {id: "P03.2", mass: 20.4, slot: 90.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.8333, argp: 0.0, nu: 0.0}}
    - {id: "P03.3", mass: 11.0, slot: 180.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.8333, argp: 0.0, nu: 0.0}}
    - {id: "P03.4", mass: 21.7, slot: 270.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 10.8333, argp: 0.0, nu: 0.0}}
    - {id: "P04.1", mass: 10.8, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.0, argp: 0.0, nu: 0.0}}
    - {id: "P04.2", mass: 65.3, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.0, argp: 0.0, nu: 0.0}}
    - {id: "P04.3", mass: 9.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.0, argp: 0.0, nu: 0.0}}
    - {id: "P05.1", mass: 57.2, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.1667, argp: 0.0, nu: 0.0}}
    - {id: "P05.2", mass: 20.3, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.1667, argp: 0.0, nu: 0.0}}
    - {id: "P05.3", mass: 140.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.1667, argp: 0.0, nu: 0.0}}
    - {id: "P05.4", mass: 92.2, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.1667, argp: 0.0, nu: 0.0}}
    - {id: "P05.5", mass: 10.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.1667, argp: 0.0, nu: 0.0}}
    - {id: "P06.1", mass: 20.3, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.3333, argp: 0.0, nu: 0.0}}
    - {id: "P06.2", mass: 9.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.3333, argp: 0.0, nu: 0.0}}
    - {id: "P06.3", mass: 12.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.3333, argp: 0.0, nu: 0.0}}
    - {id: "P06.4", mass: 9.5, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.3333, argp: 0.0, nu: 0.0}}
    - {id: "P07.1", mass: 19.5, slot: 0.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P07.2", mass: 11.8, slot: 60.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P07.3", mass: 25.9, slot: 120.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P07.4", mass: 131.1, slot: 180.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P07.5", mass: 8.5, slot: 240.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P07.6", mass: 9.6, slot: 300.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.5, argp: 0.0, nu: 0.0}}
    - {id: "P08.1", mass: 119.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.6667, argp: 0.0, nu: 0.0}}
    - {id: "P08.2", mass: 19.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.6667, argp: 0.0, nu: 0.0}}
    - {id: "P09.1", mass: 18.2, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.8333, argp: 0.0, nu: 0.0}}
    - {id: "P09.2", mass: 22.7, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.8333, argp: 0.0, nu: 0.0}}
    - {id: "P09.3", mass: 11.2, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.8333, argp: 0.0, nu: 0.0}}
    - {id: "P09.4", mass: 9.9, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.8333, argp: 0.0, nu: 0.0}}
    - {id: "P09.5", mass: 8.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 11.8333, argp: 0.0, nu: 0.0}}
    - {id: "P10.1", mass: 21.7, slot: 0.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.0, argp: 0.0, nu: 0.0}}
    - {id: "P10.2", mass: 25.9, slot: 120.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.0, argp: 0.0, nu: 0.0}}
    - {id: "P10.3", mass: 19.0, slot: 240.0, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.0, argp: 0.0, nu: 0.0}}
    - {id: "P11.1", mass: 20.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.1667, argp: 0.0, nu: 0.0}}
    - {id: "P11.2", mass: 11.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.1667, argp: 0.0, nu: 0.0}}
    - {id: "P11.3", mass: 9.3, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.1667, argp: 0.0, nu: 0.0}}
    - {id: "P11.4", mass: 23.6, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.1667, argp: 0.0, nu: 0.0}}
    - {id: "P12.1", mass: 9.8, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.3333, argp: 0.0, nu: 0.0}}
    - {id: "P12.2", mass: 25.8, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.3333, argp: 0.0, nu: 0.0}}
    - {id: "P12.3", mass: 10.9, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.3333, argp: 0.0, nu: 0.0}}
    - {id: "P12.4", mass: 142.4, orbit: {a: 1.0862321, e: 0.0, i: 97.59296, ltan_h: 12.3333, argp: 0.0, nu: 0.0}}
constraints:
  schema: constraints@1
  max_mission_days: 730.0
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 6, n_particles: [40, 30], n_generations: [40, 25], max_branches: 24}
    phasing: {f_bound: 0.998, model: tangent_ellipse}
    leg_variables:
      a_d: [1.0549, 1.0823]
      i_d: [97.59296, 97.59296]
      tof1: [0.488, 0.5]
      tof2: [0.488, 0.5]
