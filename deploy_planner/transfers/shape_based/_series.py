"""Call-free atan, sin, cos and exp for small arguments, for the node loop (docs/shape_based.md D18).

Truncated Taylor series evaluated by Horner's rule. At |x| = SMALL_ANGLE the
first omitted term is below 2e-20 relative (atan: x^22 / 23, sin: x^12 / 13!,
cos: x^12 / 12!); the smaller bounds of the tiers use fewer terms with the same
margin, and exp_small stops at x^9 for |x| <= SMALL_EXP. The results are libm's
to within 1 ulp (`test_series.py`). With no libm call in it, the node loop has
no call at all, and LLVM vectorises it.
"""
from numba import njit

SMALL_ANGLE = 0.15  # [rad] bound of tier 1
# tiers: the argument bound [rad] below which fewer terms keep the first omitted
# term below 1e-18 relative
TIER_BOUND = (0.0, SMALL_ANGLE, 1.0 / 32.0, 1.0 / 256.0)


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def atan_small(x, tier=1):
    """atan(x) for |x| <= TIER_BOUND[tier]: series to x^21 (tier 1), x^11 (2), x^7 (3).

    tier must be a constant (inlined), so only one branch is compiled.
    """
    y = x * x
    if tier == 3:
        p = 1.0 / 7.0
        p = -1.0 / 5.0 + y * p
    elif tier == 2:
        p = 1.0 / 11.0
        p = -1.0 / 9.0 + y * p
        p = 1.0 / 7.0 + y * p
        p = -1.0 / 5.0 + y * p
    else:
        p = -1.0 / 21.0
        p = 1.0 / 19.0 + y * p
        p = -1.0 / 17.0 + y * p
        p = 1.0 / 15.0 + y * p
        p = -1.0 / 13.0 + y * p
        p = 1.0 / 11.0 + y * p
        p = -1.0 / 9.0 + y * p
        p = 1.0 / 7.0 + y * p
        p = -1.0 / 5.0 + y * p
    p = 1.0 / 3.0 + y * p
    p = -(y * p)  # atan(x) = x (1 - y/3 + y^2/5 - ...)
    return x + x * p


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def sin_cos_small(x, tier=1):
    """(sin x, cos x) for |x| <= TIER_BOUND[tier]: series to x^11 and x^10 (tier 1),
    x^7 and x^8 (2), x^5 and x^6 (3). tier must be a constant (inlined)."""
    y = x * x
    if tier == 3:
        s = 1.0 / 120.0
        c = -1.0 / 720.0
    elif tier == 2:
        s = -1.0 / 5040.0
        s = 1.0 / 120.0 + y * s
        c = 1.0 / 40320.0
        c = -1.0 / 720.0 + y * c
    else:
        s = -1.0 / 39916800.0
        s = 1.0 / 362880.0 + y * s
        s = -1.0 / 5040.0 + y * s
        s = 1.0 / 120.0 + y * s
        c = -1.0 / 3628800.0
        c = 1.0 / 40320.0 + y * c
        c = -1.0 / 720.0 + y * c
    s = -1.0 / 6.0 + y * s
    c = 1.0 / 24.0 + y * c
    c = -0.5 + y * c
    return x + x * (y * s), 1.0 + y * c


SMALL_EXP = 0.0625  # [-]


@njit(cache=True, nogil=True, error_model="numpy", inline="always")
def exp_small(x):
    """exp(x) for |x| <= SMALL_EXP (series to x^9; first omitted term < 3e-19 relative)."""
    p = 1.0 / 362880.0
    p = 1.0 / 40320.0 + x * p
    p = 1.0 / 5040.0 + x * p
    p = 1.0 / 720.0 + x * p
    p = 1.0 / 120.0 + x * p
    p = 1.0 / 24.0 + x * p
    p = 1.0 / 6.0 + x * p
    p = 0.5 + x * p
    p = 1.0 + x * p
    return 1.0 + x * p
