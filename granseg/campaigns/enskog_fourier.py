"""The Enskog slab's elastic Fourier-flow conductivity, one knob changed at a time (check 3
of tests/test_enskog_slab.py; docs/findings/F16.md): the scenes. Their rows (the
conductivity over the bulk, its parts, thirds and margins) are made by tools/enskog_fourier.

"base" is the former slow test's run at phi = 0.1: L = 20 lambda_ref, 60 cells, walls
1/0.25, 20 000 particles, dt = 0.02/nu, 8/nu + 200/nu, seed 41. The variants change the time
step, the cell size, the particles per cell, the slab length (halved or doubled once), the
seed, the collisions (dilute: Boltzmann) in the same geometry with the same knobs and with
the wall temperature ratio halved (T_top = 0.5: the gradient halved at the same L), and phi.
"""
from __future__ import annotations

from typing import Any

from ..dsmc.campaign import vary

#: The base run's knobs.
BASE = {"phi": 0.1, "length": 20.0, "cells": 60, "particles": 20000, "dt": 0.02,
        "equilibration": 8.0, "duration": 200.0, "seed": 41, "dense": True, "T_top": 0.25}
#: name -> changes to BASE
VARIANTS: dict[str, dict[str, Any]] = {
    "base": {},
    "dilute": {"phi": 0.0, "dense": False},
    "dt_half": {"dt": 0.01},
    "cells_double": {"cells": 120},
    "particles_half": {"particles": 10000, "duration": 400.0},
    "length_double": {"length": 40.0, "cells": 120, "particles": 40000, "equilibration": 30.0},
    "dilute_length_double": {"phi": 0.0, "dense": False, "length": 40.0, "cells": 120,
                             "particles": 40000, "equilibration": 30.0},
    "base_seed42": {"seed": 42},
    "base_seed43": {"seed": 43},
    "dilute_long": {"phi": 0.0, "dense": False, "duration": 2000.0, "seed": 42},
    "length_double_long": {"length": 40.0, "cells": 120, "particles": 40000,
                           "equilibration": 30.0, "duration": 800.0, "seed": 42},
    "dilute_cells_double_long": {"phi": 0.0, "dense": False, "cells": 120, "duration": 2000.0,
                                 "seed": 42},
    "dilute_dt_half_long": {"phi": 0.0, "dense": False, "dt": 0.01, "duration": 2000.0,
                            "seed": 42},
    "dilute_gradient_half_long": {"phi": 0.0, "dense": False, "T_top": 0.5, "duration": 2000.0,
                                  "seed": 42},
    "dilute_length_double_long": {"phi": 0.0, "dense": False, "length": 40.0, "cells": 120,
                                  "particles": 40000, "equilibration": 30.0,
                                  "duration": 1000.0, "seed": 42},
    "dilute_long_seed43": {"phi": 0.0, "dense": False, "duration": 2000.0, "seed": 43},
    "dilute_dt_half_long_seed43": {"phi": 0.0, "dense": False, "dt": 0.01, "duration": 2000.0,
                                   "seed": 43},
    "dt_half_long": {"dt": 0.01, "duration": 800.0, "seed": 42},
    "phi02": {"phi": 0.2, "dt": 0.015},
    "phi02_length_double": {"phi": 0.2, "dt": 0.015, "length": 40.0, "cells": 120,
                            "particles": 40000, "equilibration": 30.0},
}
SLAB: dict[str, Any] = {
    "system": {"d": 3, "alpha": 1.0},
    "effects": {"thermostat": False},
    "observables": {"gamma": False},
    "geometry": {"kind": "slab", "bulk_margin": 3.0},
    "walls": {"T_bottom": 1.0},
    "budget": {"intruders": 0, "sample_every": 0.2, "batches": 16, "checkpoint_every": 1e9},
}
DESCRIPTION = ("Bisection of the Enskog slab's elastic Fourier-flow conductivity "
               "(docs/findings/F16.md): one row per variant of the base run (changes: what "
               "differs), the measured over Enskog conductivity over the bulk, its parts, "
               "thirds and margins.")


def scene(name: str, **kw: Any) -> dict[str, Any]:
    """The Fourier-flow slab of check 3 with BASE changed by kw."""
    p = {**BASE, **kw}
    return vary(SLAB, {"name": f"fourier_{name}", "system": {"phi": p["phi"]},
                       "effects": {"dense": p["dense"]},
                       "geometry": {"length": p["length"], "cells": p["cells"]},
                       "walls": {"T_top": p["T_top"]},
                       "budget": {k: p[k] for k in ("particles", "dt", "equilibration",
                                                    "duration", "seed")},
                       # the stored runs' sampler (one stream, one sweep)
                       **({"enskog": {"sampler": "serial"}} if p["dense"] else {})})
