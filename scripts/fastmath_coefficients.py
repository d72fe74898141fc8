"""The minimax polynomials of `crates/chromata/src/fastmath.rs`, by the Remez exchange
algorithm in mpmath at 60 digits (`python3 scripts/fastmath_coefficients.py`; mpmath only).

- The logarithm: p(z) = (atanh(s)/s − 1)/z with z = s², 0 ≤ z ≤ ((√2 − 1)/(√2 + 1))², so that
  ln m = 2s + 2s·z·p(z). The error is weighted by z (what p's error does to ln m, relative),
  degree 6.
- The exponential: p(r) = (e^r − 1 − r)/r² on |r| ≤ ln 2/2, so that e^r = 1 + r + r²·p(r);
  degree 9; printed with the weighted error r²·|δp|/e^r.

Prints each polynomial's coefficients as Rust literals (constant term first) and the log2 of
its worst weighted error.
"""

import mpmath as mp

mp.mp.dps = 60


def remez(f, weight, a, b, degree, iterations=40, grid_size=4000):
    n = degree + 1
    nodes = [a + (b - a) * (1 - mp.cos(mp.pi * i / n)) / 2 for i in range(n + 1)]
    grid = [a + (b - a) * i / grid_size for i in range(grid_size + 1)]
    for _ in range(iterations):
        system = mp.matrix(n + 1, n + 1)
        rhs = mp.matrix(n + 1, 1)
        for i, x in enumerate(nodes):
            for j in range(n):
                system[i, j] = x**j
            system[i, n] = (-1) ** i / weight(x)
            rhs[i] = f(x)
        solution = mp.lu_solve(system, rhs)
        coefficients = [solution[j] for j in range(n)]
        errors = [weight(x) * (mp.polyval(coefficients[::-1], x) - f(x)) for x in grid]
        extrema, i = [], 0
        while i <= grid_size:
            j, best = i, i
            while j <= grid_size and (errors[j] >= 0) == (errors[i] >= 0):
                if abs(errors[j]) > abs(errors[best]):
                    best = j
                j += 1
            extrema.append(best)
            i = j
        if len(extrema) < n + 1:
            break
        while len(extrema) > n + 1:
            extrema.pop(0 if abs(errors[extrema[0]]) < abs(errors[extrema[-1]]) else -1)
        nodes = [grid[i] for i in extrema]
    return coefficients


def atanh_part(z):
    if z == 0:
        return mp.mpf(1) / 3
    s = mp.sqrt(z)
    return (mp.atanh(s) / s - 1) / z


def exp_part(r):
    if abs(r) < mp.mpf(10) ** -20:  # the series' first terms: no cancellation
        return mp.mpf(1) / 2 + r / 6
    return (mp.exp(r) - 1 - r) / r**2


def show(name, coefficients, weighted_error):
    worst = max(abs(e) for e in weighted_error)
    print(f"{name}: worst weighted error 2^{mp.nstr(mp.log(worst, 2), 4)}")
    print("    " + ", ".join(repr(float(c)) for c in coefficients))


z_max = ((mp.sqrt(2) - 1) / (mp.sqrt(2) + 1)) ** 2
ln_c = remez(atanh_part, lambda z: max(z, mp.mpf(10) ** -30), mp.mpf(0), z_max, 6)
zs = [z_max * i / 4000 for i in range(4001)]
show("ln (atanh series in z)", ln_c, [z * (mp.polyval(ln_c[::-1], z) - atanh_part(z)) for z in zs])

half = mp.log(2) / 2
exp_c = remez(exp_part, lambda r: mp.mpf(1), -half, half, 9)
rs = [-half + 2 * half * i / 4000 for i in range(4001)]
show("exp", exp_c, [r * r * (mp.polyval(exp_c[::-1], r) - exp_part(r)) / mp.exp(r) for r in rs])
