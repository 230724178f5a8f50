"""Time the symbolic simplification of every catalogue surface, and the 10^6-point evaluation.

Run by hand (not part of the tests)::

    .venv/bin/python benchmarks/smooth_simplify.py

Each surface is built fresh (bypassing the catalogue's memoisation) and its
K, H, kmin, kmax are simplified; then K, H, kmin, kmax and n are evaluated
at 10^6 random parameter points through the lambdify bridge.
"""

import time

import numpy as np
import sympy as sp

from curvlib.smooth import catalogue

R, r, a, b, c = sp.symbols("R r a b c", positive=True)
CASES = [
    ("sphere", lambda: catalogue.sphere.__wrapped__(2)),
    ("sphere(R)", lambda: catalogue.sphere.__wrapped__(R)),
    ("cylinder", lambda: catalogue.cylinder.__wrapped__(2)),
    ("cone", lambda: catalogue.cone.__wrapped__(sp.pi / 6)),
    ("torus", lambda: catalogue.torus.__wrapped__(2, 1)),
    ("torus(R, r)", lambda: catalogue.torus.__wrapped__(R, r)),
    ("ellipsoid", lambda: catalogue.ellipsoid.__wrapped__(1, 2, 3)),
    ("ellipsoid(a, b, c)", lambda: catalogue.ellipsoid.__wrapped__(a, b, c)),
    ("elliptic_paraboloid", lambda: catalogue.elliptic_paraboloid.__wrapped__(1, 2)),
    ("hyperbolic_paraboloid", lambda: catalogue.hyperbolic_paraboloid.__wrapped__(1, 2)),
    ("monkey_saddle", lambda: catalogue.monkey_saddle.__wrapped__()),
    ("catenoid", lambda: catalogue.catenoid.__wrapped__(1)),
    ("helicoid", lambda: catalogue.helicoid.__wrapped__(1)),
    ("enneper", lambda: catalogue.enneper.__wrapped__()),
    ("pseudosphere", lambda: catalogue.pseudosphere.__wrapped__()),
    ("catenoid_helicoid(t)", lambda: catalogue.catenoid_helicoid.__wrapped__(sp.Symbol("t", real=True))),
]


def main():
    _ = catalogue.sphere.__wrapped__(1).K   # warm sympy's caches and imports
    times = {}
    surfaces = {}
    for name, make in CASES:
        t0 = time.perf_counter()
        S = make()
        for q in ("K", "H", "kmin", "kmax"):
            getattr(S, q)
        times[name] = time.perf_counter() - t0
        surfaces[name] = S
        print(f"simplify {name:24s} {times[name]:6.2f} s")
    worst = max(times, key=times.get)
    print(f"slowest: {worst} ({times[worst]:.2f} s)")

    rng = np.random.default_rng(0)
    U, W = rng.uniform(0.1, 3.0, 10 ** 6), rng.uniform(0.1, 3.0, 10 ** 6)
    for name in ("torus", "ellipsoid", "enneper", "monkey_saddle"):
        S = surfaces[name]
        for q in ("K", "H", "kmin", "kmax", "n"):
            f = S.numeric(q)
            f(U[:10], W[:10])
            t0 = time.perf_counter()
            f(U, W)
            print(f"evaluate {name:14s} {q:5s} at 10^6 points: {1e3 * (time.perf_counter() - t0):7.1f} ms")


if __name__ == "__main__":
    main()
