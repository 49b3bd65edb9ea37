# A dated event of a timeline. Fields that do not apply to the kind are "" or empty.
uint8 KIND_BURN = 0
uint8 KIND_COAST = 1
uint8 KIND_DRIFT_WAIT = 2
uint8 KIND_PHASING = 3
uint8 KIND_RELEASE = 4
uint8 KIND_DISPOSAL = 5

uint8 kind                   # KIND_*
Epoch start
Epoch end
string satellite_id     # "" for an event of no satellite (disposal)
string part              # the leg part it flies (coast, transfer_1, ...)
string leg_kind          # kind of the leg it belongs to
float64[<=1] propellant_kg
float64[<=1] dv_km_s         # impulse of a burn
float64[<=1] n_rev           # revolutions of a phasing
float64[<=1] a_d_du          # drift orbit of a drift_wait [DU]
float64[<=1] i_d_deg
Orbit[<=1] elements          # a release's target elements at its epoch
float64[<=1] mass_after_kg   # vehicle mass after a release
LegPart[] durations      # a disposal's parts
