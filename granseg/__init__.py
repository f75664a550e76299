"""granseg: segregation of an intruder in a heated granular dense gas.

Theory (Garzó & Vega Reyes): the temperature ratio, the diffusion coefficients D0*, D*,
D^T* in the Sonine approximations of order 1 to 6 (1 and 2 are the paper's first and
second; 4, the default, is converged to 1 % in Lambda) and the thermal diffusion factor
Lambda, evaluated by numba kernels generated from SymPy derivations (derivations/ ->
generated/). SymPy is never imported at run time.

    coefficients, thermal_diffusion_factor   theory at given parameters
    coefficients_and_lambda                  both from one pass of the chain
    phase_diagram                            BNE/RBNE boundary Lambda = 0
    simulate                                 DSMC of the Enskog(-Lorentz) equation for a scene
"""
from .coefficients import (COEFFICIENT_FIELDS, TransportCoefficients, coefficients, coefficients_and_lambda,
                           thermal_diffusion_factor)

__all__ = ["COEFFICIENT_FIELDS", "PhaseDiagram", "TransportCoefficients", "coefficients",
           "coefficients_and_lambda", "phase_diagram", "simulate", "thermal_diffusion_factor"]

def _version() -> str:
    """The installed distribution's version (pyproject.toml is the one place it is set)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("granseg")
    except PackageNotFoundError:  # a source tree that was never installed
        return "0+unknown"


__version__ = _version()

# Heavier parts load on first use, so that `import granseg` stays fast.
_LAZY = {"phase_diagram": ("granseg.phase_boundary", "phase_diagram"),
         "PhaseDiagram": ("granseg.phase_boundary", "PhaseDiagram"),
         "simulate": ("granseg.dsmc", "simulate")}


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        module, attr = _LAZY[name]
        value = getattr(importlib.import_module(module), attr)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'granseg' has no attribute {name!r}")
