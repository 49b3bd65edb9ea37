# Walker 53:96/8/1 deployment, low-thrust tug (issue 14 item 6; docs/scaling.md). The orbit of seed 000
# §5.2.2 Table 5.5 (a 1.1568 DU, e 0, i 53 deg); 8 planes with RAAN (p - 1) x 45 deg, 12 satellites of 10 kg
# a plane, slots 0, 30, ..., 330 deg of mean argument of latitude relative to the first release on the plane
# (docs/routing.md, Slots). nu is the nominal Walker phase at the start epoch, 30 (s - 1) + 3.75 (p - 1) deg
# (F = 1: 360 F / 96 between adjacent planes); the route model does not use it: each plane's slot reference
# is set by its first release, so the inter-plane phase offset is not enforced (docs/scaling.md).
# The seed gives no start orbit for the Walker cases: start_on_first_orbit, as seed000_5_2_2_walker8x5.
# eq. 5.1: M_v = 0.0755 M_s + 50.252 + M_s = 1082.732 kg for M_s = 960 kg carried; dry (structure) =
# M_v - M_s = 122.732 kg; propellant 300 kg (M0 = 1382.732 kg); 10 RIT 2X thrusters x 0.171 N = 1.71 N
# (as seed000_5_2_1_starlink), Isp 3500 s (seed 000 §5.1).
# Hand routes (planes 1..8 in RAAN order, slots in order, one a_d for every drift): a_d 1.25 DU 162.1 kg / 464.5 d,
# a_d 1.4 DU 265.4 kg / 289.9 d (docs/scaling.md); 300 kg and at most 730 d leave room between them.
# Phasing: seed 000 §4.3 impulsive approximation with gravity loss (circular_hohmann), f_bound 0.995
# (a_2 > 0.995 a_1: 12 revolutions, 0.94 d and ~1.4 kg for 30 deg; with the seed's 0.97: 2 revolutions and
# ~8.4 kg, for each of the 88 phasings). Drift variables as seed000_5_2_2_walker8x5 (Table 5.7): a_d [1.0314, 1.5] DU, i_d 53 deg.
# Optimiser: hybrid r = 6 (16 levels), 8 branches a level, a larger first level (with N_p [20, 15], M_gen
# [20, 10] seed 1 found no feasible plan); 43-53 s on the 2-core machine, feasible at seeds 0-4.
manifest:
  schema: manifest@1
  id: walker96_low_thrust
  body: earth
  strategy: auto
  start_epoch: "2025-01-01T00:00:00Z"
  vehicle: {dry_mass: 122.732, propellant: 300.0, isp: 3500.0, thrust: 0.171, n_thrusters: 10, propulsion: low_thrust}
  start_orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}
  satellites:
    - {id: "1.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 0.0}}
    - {id: "1.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 30.0}}
    - {id: "1.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 60.0}}
    - {id: "1.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 90.0}}
    - {id: "1.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 120.0}}
    - {id: "1.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 150.0}}
    - {id: "1.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 180.0}}
    - {id: "1.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 210.0}}
    - {id: "1.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 240.0}}
    - {id: "1.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 270.0}}
    - {id: "1.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 300.0}}
    - {id: "1.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 0.0, argp: 0.0, nu: 330.0}}
    - {id: "2.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 3.75}}
    - {id: "2.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 33.75}}
    - {id: "2.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 63.75}}
    - {id: "2.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 93.75}}
    - {id: "2.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 123.75}}
    - {id: "2.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 153.75}}
    - {id: "2.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 183.75}}
    - {id: "2.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 213.75}}
    - {id: "2.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 243.75}}
    - {id: "2.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 273.75}}
    - {id: "2.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 303.75}}
    - {id: "2.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 45.0, argp: 0.0, nu: 333.75}}
    - {id: "3.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 7.5}}
    - {id: "3.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 37.5}}
    - {id: "3.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 67.5}}
    - {id: "3.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 97.5}}
    - {id: "3.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 127.5}}
    - {id: "3.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 157.5}}
    - {id: "3.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 187.5}}
    - {id: "3.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 217.5}}
    - {id: "3.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 247.5}}
    - {id: "3.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 277.5}}
    - {id: "3.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 307.5}}
    - {id: "3.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 90.0, argp: 0.0, nu: 337.5}}
    - {id: "4.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 11.25}}
    - {id: "4.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 41.25}}
    - {id: "4.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 71.25}}
    - {id: "4.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 101.25}}
    - {id: "4.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 131.25}}
    - {id: "4.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 161.25}}
    - {id: "4.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 191.25}}
    - {id: "4.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 221.25}}
    - {id: "4.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 251.25}}
    - {id: "4.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 281.25}}
    - {id: "4.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 311.25}}
    - {id: "4.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 135.0, argp: 0.0, nu: 341.25}}
    - {id: "5.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 15.0}}
    - {id: "5.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 45.0}}
    - {id: "5.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 75.0}}
    - {id: "5.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 105.0}}
    - {id: "5.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 135.0}}
    - {id: "5.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 165.0}}
    - {id: "5.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 195.0}}
    - {id: "5.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 225.0}}
    - {id: "5.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 255.0}}
    - {id: "5.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 285.0}}
    - {id: "5.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 315.0}}
    - {id: "5.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 180.0, argp: 0.0, nu: 345.0}}
    - {id: "6.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 18.75}}
    - {id: "6.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 48.75}}
    - {id: "6.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 78.75}}
    - {id: "6.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 108.75}}
    - {id: "6.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 138.75}}
    - {id: "6.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 168.75}}
    - {id: "6.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 198.75}}
    - {id: "6.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 228.75}}
    - {id: "6.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 258.75}}
    - {id: "6.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 288.75}}
    - {id: "6.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 318.75}}
    - {id: "6.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 225.0, argp: 0.0, nu: 348.75}}
    - {id: "7.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 22.5}}
    - {id: "7.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 52.5}}
    - {id: "7.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 82.5}}
    - {id: "7.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 112.5}}
    - {id: "7.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 142.5}}
    - {id: "7.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 172.5}}
    - {id: "7.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 202.5}}
    - {id: "7.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 232.5}}
    - {id: "7.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 262.5}}
    - {id: "7.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 292.5}}
    - {id: "7.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 322.5}}
    - {id: "7.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 270.0, argp: 0.0, nu: 352.5}}
    - {id: "8.01", mass: 10.0, slot: 0.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 26.25}}
    - {id: "8.02", mass: 10.0, slot: 30.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 56.25}}
    - {id: "8.03", mass: 10.0, slot: 60.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 86.25}}
    - {id: "8.04", mass: 10.0, slot: 90.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 116.25}}
    - {id: "8.05", mass: 10.0, slot: 120.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 146.25}}
    - {id: "8.06", mass: 10.0, slot: 150.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 176.25}}
    - {id: "8.07", mass: 10.0, slot: 180.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 206.25}}
    - {id: "8.08", mass: 10.0, slot: 210.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 236.25}}
    - {id: "8.09", mass: 10.0, slot: 240.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 266.25}}
    - {id: "8.10", mass: 10.0, slot: 270.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 296.25}}
    - {id: "8.11", mass: 10.0, slot: 300.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 326.25}}
    - {id: "8.12", mass: 10.0, slot: 330.0, orbit: {a: 1.1568, e: 0.0, i: 53.0, raan: 315.0, argp: 0.0, nu: 356.25}}
constraints:
  schema: constraints@1
  max_mission_days: 730.0
  penalty_factor: 1000.0
  optimiser:
    algorithm: hybrid
    hybrid: {r: 6, n_particles: [60, 15], n_generations: [40, 10], max_branches: 8}
    low_thrust: {fidelity: shape_based}
    start_on_first_orbit: true
    phasing: {f_bound: 0.995, model: circular_hohmann}
    leg_variables:
      a_d: [1.0314, 1.5]
      i_d: [53.0, 53.0]
