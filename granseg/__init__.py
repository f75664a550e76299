"""granseg: segregation of an intruder in a heated granular dense gas.

Theory (Garzó & Vega Reyes): the temperature ratio, the diffusion coefficients D0*, D*,
D^T* in the first and second Sonine approximations and the thermal diffusion factor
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
__version__ = "0.1.0"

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
