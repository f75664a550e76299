"""The scenes of ``granseg cost``: one homogeneous run per rung of its budget ladder and the
slab rungs for Lambda, at the state point being costed (granseg.cost measures them)."""
from __future__ import annotations

from typing import Any

from .. import chain
from ..dsmc.campaign import vary

#: A rung's homogeneous run without its size: gamma and D0* from 16 sub-ensembles.
BASE: dict[str, Any] = {
    "observables": {"gamma": True, "D0": True, "cooling_rate": False, "a2": False,
                    "subensembles": 16},
    "budget": {"sample_every": 0.25, "equilibration": 5.0, "batches": 10,
               "checkpoint_every": 30.0},
}


def msd_window(point: dict[str, Any]) -> tuple[float, float]:
    """(msd_fit_from, msd_segment) for this intruder: the fit starts after >= 8 velocity
    relaxation times 1/(nu nu_D*) ((n4); docs/DSMC.md) and the segment is 3x that."""
    _, v = chain.evaluate(point["d"], point["M"], point["omega"], point["phi"], point["alpha"],
                          point["alpha0"], 0.0, 1)
    fit = max(0.5, round(8.0 / float(v["nu_D_star"]) * 4) / 4)
    return fit, 3.0 * fit


def rung_scene(point: dict[str, Any], rung: Any, name: str, seed: int) -> dict[str, Any]:
    """The scene dict of one rung (particles, segments, dt, key; a new seed per rung: the
    rungs are independent)."""
    fit, seg = msd_window(point)
    system = {k: point[k] for k in ("d", "M", "omega", "phi", "alpha")}
    if point["alpha0"] is not None:
        system["alpha0"] = point["alpha0"]
    return vary(BASE, {"name": f"cost_{name}_{rung.key}", "system": system,
                       "observables": {"msd_segment": seg, "msd_fit_from": fit},
                       "budget": {"particles": rung.particles, "intruders": rung.particles,
                                  "dt": rung.dt, "duration": rung.segments * seg,
                                  "seed": seed}})


def slab_scene(point: dict[str, Any], particles: int, duration: float,
               name: str) -> dict[str, Any] | None:
    """The slab scene of one Lambda rung at the point (the fig2 slab's fast budget, resized),
    or None where the slab cannot run it (phi > 0 needs the Enskog slab; g* != 0 is set by
    a field, not by the point)."""
    if point["phi"] != 0.0 or point["gstar"] != 0.0 or point["d"] != 3:
        return None
    from .slab_fig2 import scene_for

    a0 = point["alpha"] if point["alpha0"] is None else point["alpha0"]
    sc = scene_for(point["omega"], point["alpha"], a0, 0.0, "fast", 500 + particles // 100)
    return vary(sc, {"name": f"cost_{name}_slab_N{particles}_t{duration:g}",
                     "system": {"M": point["M"]},
                     "budget": {"particles": particles, "intruders": particles,
                                "duration": duration}})
