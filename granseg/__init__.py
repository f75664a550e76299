"""granseg: segregation of an intruder in a heated granular dense gas.

Theory (Garzó & Vega Reyes): the temperature ratio, the diffusion coefficients D0*, D*,
D^T* in the first and second Sonine approximations and the thermal diffusion factor
Lambda, evaluated by numba kernels generated from SymPy derivations (derivations/ ->
generated/). SymPy is never imported at run time.
"""
from .coefficients import COEFFICIENT_FIELDS, TransportCoefficients, coefficients
from .thermal_diffusion import thermal_diffusion_factor

__all__ = ["COEFFICIENT_FIELDS", "TransportCoefficients", "coefficients", "thermal_diffusion_factor"]
__version__ = "0.1.0"
