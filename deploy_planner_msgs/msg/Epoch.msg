# A UTC instant: seconds since 1970-01-01T00:00:00Z (POSIX time, no leap seconds) and the
# nanoseconds after them. The fields are those of builtin_interfaces/Time, but sec is int64:
# Time's int32 ends in January 2038 and starts in 1901, inside the mission epochs the planner
# accepts (1900 to 2200).
int64 sec
uint32 nanosec   # [0, 1e9)
