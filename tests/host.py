"""What the host's numpy computes exactly, for the tests that pin two code paths bit for bit.

The compiled kernels (numba) call the C library's ``acos`` and ``pow`` and keep every
multiply and add apart. numpy does the same on this project's machines, but not on every
host: with AVX-512 it evaluates ``arccos`` and ``power`` by SVML (not correctly rounded),
and a build that fuses multiply-adds (possible on aarch64) rounds ``numpy.interp`` once
less. These probes tell which kind of host the tests run on; where numpy differs, the
tests compare the paths to a few ulp instead of bit for bit.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np


@lru_cache(maxsize=None)
def libm_transcendentals() -> bool:
    """numpy's arccos and array-exponent power equal math.acos and ``**`` on 20,000 values."""
    rng = np.random.default_rng(0)
    x = rng.uniform(0.0, 1.0, 10_000)
    w = rng.uniform(0.0, 200.0, 10_000)
    exponents = np.full(w.size, 1.425)
    return (all(float(a) == math.acos(float(v)) for a, v in zip(np.arccos(x), x))
            and all(float(p) == float(v) ** 1.425 for p, v in zip(np.power(w, exponents), w)))


@lru_cache(maxsize=None)
def unfused_interp() -> bool:
    """numpy.interp rounds the product and the sum apart (no fused multiply-add)."""
    rng = np.random.default_rng(1)
    xp = np.sort(rng.uniform(0.0, 1.0, 200))
    fp = rng.normal(size=200)
    x = rng.uniform(xp[0], xp[-1], 5000)
    j = np.searchsorted(xp, x, side="right") - 1
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return bool(np.array_equal(np.interp(x, xp, fp), slope * (x - xp[j]) + fp[j]))


def assert_same(got, expected, exact: bool, err_msg: str = "") -> None:
    """Bit for bit where ``exact``, else to 4 ulp of the larger magnitudes."""
    if exact:
        np.testing.assert_array_equal(got, expected, err_msg=err_msg)
    else:
        np.testing.assert_allclose(got, expected, rtol=1e-15 * 4, atol=0, err_msg=err_msg)
