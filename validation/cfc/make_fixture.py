#!/usr/bin/env python3
"""Build tests/fixtures/cfc_crashmetrics.csv: a deterministic test signal filtered by the
independent reference implementation `crashmetrics.signals.cfc_filter` (PyPI crashmetrics 0.6.0, MIT)
at CFC 60, 180, 600 and 1000.

Run from the repository root:  python3 validation/cfc/make_fixture.py
The input signal is stored in full in the fixture, so the Rust tests never regenerate it.
"""

import math
import sys
from pathlib import Path

import numpy as np
import crashmetrics
from crashmetrics.signals import cfc_filter

FS_HZ = 10_000.0  # sample rate [Hz]
DURATION_S = 0.3  # record length [s]
SEED = 211  # noise seed (numpy PCG64 default_rng)
CLASSES = (60, 180, 600, 1000)
OUT = Path(__file__).resolve().parents[2] / "tests" / "fixtures" / "cfc_crashmetrics.csv"


def signal(t):
    """Sum of sines spanning every class's pass- and stop-band, a step, and seeded noise."""
    rng = np.random.default_rng(SEED)
    x = (
        10.0 * np.sin(2 * math.pi * 15.0 * t + 0.3)
        + 5.0 * np.sin(2 * math.pi * 120.0 * t + 1.1)
        + 3.0 * np.sin(2 * math.pi * 700.0 * t + 2.0)
        + 2.0 * np.sin(2 * math.pi * 1800.0 * t + 0.7)
        + 1.5 * np.sin(2 * math.pi * 3300.0 * t)
    )
    x = x + np.where(t >= 0.1, 20.0, 0.0)  # step of 20 at t = 0.1 s
    x = x + 4.0 + rng.normal(0.0, 1.0, t.size)  # offset (nonzero ends) and white noise
    return x


def main():
    n = int(round(DURATION_S * FS_HZ)) + 1
    t = np.arange(n) / FS_HZ
    x = signal(t)
    cols = [cfc_filter(t, x, c) for c in CLASSES]  # default pad_ms = 10.0
    OUT.parent.mkdir(parents=True, exist_ok=True)
    with OUT.open("w") as f:
        f.write("time[s],input," + ",".join(f"cfc{c}" for c in CLASSES) + "\n")
        for i in range(n):
            row = [t[i], x[i]] + [col[i] for col in cols]
            f.write(",".join(repr(float(v)) for v in row) + "\n")
    print(f"crashmetrics {crashmetrics.__version__ if hasattr(crashmetrics, '__version__') else '?'}; "
          f"wrote {n} rows to {OUT}", file=sys.stderr)


if __name__ == "__main__":
    main()
