# Which planning run an evaluation batch belongs to.
string run_id
string manifest_id
