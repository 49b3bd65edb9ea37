# Mission limits and optimiser settings (topic /deploy/constraints, latched).
uint16 INTERFACE_VERSION = 1

float64[<=1] max_mission_days          # [d]; empty: unconstrained
ReleaseDeadline[] max_release_days
float64[<=1] propellant_budget_kg      # [kg]; empty: unconstrained
float64 penalty_factor 1000.0          # F of the penalty on violated constraints
# Optimiser and route-model settings, one parameter per leaf, named by its dotted path
# ("algorithm", "mopso.n_particles", "budget.wall_s"). PARAMETER_NOT_SET is an explicit null;
# a null inside a double array ("paco.limits") is NaN. Keys and ranges: docs/optimisers.md.
rcl_interfaces/Parameter[] optimiser
