"""
Prints the coefficients of src/engine/rotation/trig.ts asinTail: the Chebyshev interpolant of
H(X) = (asin(sqrt X) / sqrt X - 1) / X on [1/66, 0.50001], degree 18, as a polynomial in
m = X - 1/4 (c0 + c1 m + ... + c18 m^18), computed by mpmath at 60 digits. It also checks
1 + X H(X) in doubles, evaluated by Estrin's scheme as trig.ts does, against mpmath's
asin(sqrt X) / sqrt X at seeded points (the unit test repeats this against the project's own
double-double reference).

    python3 scripts/fit-asin-tail.py          # needs mpmath (pip install mpmath)
"""
import random
import sys

import mpmath as mp

mp.mp.dps = 60
LO, HI = mp.mpf(1) / 66, mp.mpf('0.50001')  # the wide arcs' X is in [1/64, 1/2]; a margin past both
CENTER = mp.mpf(1) / 4
TERMS = 19


def tail(X):
    r = mp.sqrt(X)
    return (mp.asin(r) / r - 1) / X


def estrin(m, coefficients):
    """c0 + c1 m + ... in doubles, pairs first, as asinTail sums them."""
    terms = list(coefficients)
    power = m
    while len(terms) > 1:
        if len(terms) % 2:
            terms.append(0.0)
        terms = [terms[2 * i] + power * terms[2 * i + 1] for i in range(len(terms) // 2)]
        power = power * power
    return terms[0]


poly, error = mp.chebyfit(lambda m: tail(m + CENTER), [LO - CENTER, HI - CENTER], TERMS, error=True)
coefficients = [float(c) for c in reversed(poly)]
random.seed(3)
worst = 0
for _ in range(4000):
    X = float(LO) + (float(HI) - float(LO)) * random.random()
    value = 1 + X * estrin(X - 0.25, coefficients)
    exact = mp.asin(mp.sqrt(X)) / mp.sqrt(X)
    worst = max(worst, abs(mp.mpf(value) - exact) / exact)
print(f'fit error {mp.nstr(error, 3)}; 1 + X H in doubles off by {mp.nstr(worst, 3)} (relative)', file=sys.stderr)
print(repr(coefficients))
