# The legs of one evaluated candidate.
Leg[] legs
