"""Seeding of the kernels' xoshiro256** generators (the generator itself is in rng.j2).

A seed is expanded by splitmix64, the seeding the generator's authors recommend; several
streams come from consecutive splitmix64 outputs, so they are distinct and reproducible.
"""
from __future__ import annotations

import numpy as np

_MASK = 0xFFFFFFFFFFFFFFFF


def _splitmix64(x: int) -> tuple[int, int]:
    x = (x + 0x9E3779B97F4A7C15) & _MASK
    z = x
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _MASK
    return x, z ^ (z >> 31)


def streams(seed: int, n: int) -> np.ndarray:
    """(n, 4) uint64: the states of n xoshiro256** streams from one seed."""
    out, x = [], seed
    for _ in range(4 * n):
        x, z = _splitmix64(x)
        out.append(z)
    return np.array(out, dtype=np.uint64).reshape(n, 4)


def rng_state(seed: int) -> np.ndarray:
    """uint64[4]: the state of one stream (the first of :func:`streams`)."""
    return streams(seed, 1)[0]
