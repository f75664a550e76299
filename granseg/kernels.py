"""Access to the generated numeric kernels, one module per dimension.

The modules in generated/ (installed as ``granseg._generated``) are emitted by
``python -m tools.regenerate`` from derivations/; this is the only place the package
touches them.
"""
from __future__ import annotations

import importlib
from functools import lru_cache
from types import ModuleType

import numpy as np

from .parameters import Parameters


@lru_cache(maxsize=None)
def module(d: int) -> ModuleType:
    """The generated kernel module for dimension d."""
    return importlib.import_module(f"granseg._generated.kernels_d{d}")


def orders(d: int) -> tuple[int, ...]:
    return module(d).ORDERS


def evaluate(p: Parameters, order: int, *, dgamma: bool = True, equipartition: bool = False) -> dict[str, np.ndarray]:
    """Run the generated chain on validated parameters; {field: array of p.shape}."""
    mod = module(p.d)
    flat = [np.ravel(a) for a in (p.M, p.omega, p.phi, p.alpha, p.alpha0, p.gstar)]
    out = np.empty((flat[0].size, len(mod.FIELDS)))
    mod.evaluate(*flat, order, bool(dgamma), bool(equipartition), out)
    return {name: out[:, i].reshape(p.shape) for i, name in enumerate(mod.FIELDS)}
