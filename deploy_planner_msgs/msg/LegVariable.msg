# One strategy variable of a leg (a_d [DU], i_d [deg], n_rev, prop_1 [kg], ...).
string name
float64 value
