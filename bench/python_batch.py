#!/usr/bin/env python3
"""The generated Python module on N states at once against a loop over single states, and the
single-state cost of two files of the same robot (before and after a change of the back-end).

    eomgen generate robots/planar_2r.yaml --lang python -o DIR
    eomgen generate robots/puma560.yaml --lang python -o DIR
    python3 bench/python_batch.py DIR [BEFORE_DIR]

Batched: planar_2r's functions on N = 100,000 random states in one call (the least of 20 runs) and
in a Python loop of single-state calls (the least of 3). Single state: puma560's mass_matrix and
inverse_dynamics, the least of 200 rounds of 100 calls, DIR's and BEFORE_DIR's rounds
interleaved so that both see the same load.
"""

import importlib.util
import sys
import timeit

import numpy as np


def load(directory, name, alias):
    spec = importlib.util.spec_from_file_location(alias, f"{directory}/{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def least(f, number, repeat):
    """The least time of one call over `repeat` runs of `number` calls (timeit's: no collection)."""
    return min(timeit.Timer(f).repeat(repeat=repeat, number=number)) / number


def batched(directory, n=100_000):
    r = load(directory, "planar_2r", "planar_2r_new")
    rng = np.random.default_rng(1)
    q, qd, qdd = (rng.uniform(-2, 2, (n, r.nv)) for _ in range(3))
    calls = {
        "mass_matrix": (q,),
        "inverse_dynamics": (q, qd, qdd),
        "forward_dynamics": (q, qd, qdd),
        "tip_pose": (q, 0),
    }
    print(f"planar_2r, N = {n} states:")
    for name, args in calls.items():
        f = getattr(r, name)
        once = least(lambda: f(*args), 1, 20)
        rows = [tuple(a[k] if isinstance(a, np.ndarray) else a for a in args) for k in range(n)]
        loop = least(lambda: [f(*a) for a in rows], 1, 3)
        print(f"  {name:18} batched {once * 1e3:8.2f} ms ({once / n * 1e9:6.1f} ns/state), "
              f"loop {loop * 1e3:8.1f} ms ({loop / n * 1e6:5.2f} us/state): {loop / once:5.0f}x")


def single(directories):
    modules = [load(d, "puma560", f"puma560_{k}") for k, d in enumerate(directories)]
    rng = np.random.default_rng(2)
    q, qd, qdd = (rng.uniform(-2, 2, 6) for _ in range(3))
    print("puma560, one state (least of 200 rounds of 100 calls):")
    for name, args in (("mass_matrix", (q,)), ("inverse_dynamics", (q, qd, qdd))):
        best = [float("inf")] * len(modules)
        for _ in range(200):
            for k, m in enumerate(modules):
                best[k] = min(best[k], least(lambda f=getattr(m, name): f(*args), 100, 1))
        figures = ", ".join(f"{label} {t * 1e6:.2f} us" for label, t in zip(("after", "before"), best))
        print(f"  {name:18} {figures}")


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    batched(sys.argv[1])
    single(sys.argv[1:])
