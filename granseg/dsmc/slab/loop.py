"""The slab run: the block loop, checkpoints (with extension of a finished run) and files.

Units (docs/DSMC.md, "Slab"): m = sigma = 1, mean number density n_ref = 1, so the mean free
path of the mean density is lambda_ref = 1/(sqrt(2) B_d); times in 1/nu at (n, T) = (1, 1/2).
The cross-section A of the slab is fixed by n_ref: A = N/L, a cell's volume A dz.

Each block: ``advance`` (sort, per cell: half kick, interleaved collisions, half kick; free
flight with the walls), one snapshot ``sample`` of the per-cell sums. The cumulative
tallies (energy crossing the planes, collisional energy loss, collisions per cell) and the
snapshot sums are accumulated into ``budget.batches`` contiguous production batches; every
error is the spread of the batch values (delete-one-batch jackknife for fitted numbers).
"""
from __future__ import annotations

import json
import time
from pathlib import Path

import numpy as np

from .. import checkpoint
from ..kernels import load
from ..outputs import RunFiles, progress_bar, write_result
from ..scene import Scene, load_scene
from ..threads import use_threads
from . import enskog, equilibrium, flux
from .sections import OPTIONAL_DEFAULTS
from .analysis import analyse
from .layout import PARAMS, PROFILE, TALLY
from .profile_csv import write_profiles
from .result import SlabResult
from .setup import SlabSetup, initial_state, setup, work_arrays
from .spec import spec_for
from .thermostat import remove_drift, reposition_intruders, update_thermostat


def upgrade(fmt: int, scene: dict, st: dict[str, np.ndarray]) -> tuple[dict, dict]:
    """A checkpoint of an earlier simulator as the current one.

    Format checkpoint.FORMAT_SLAB_MIDPOINT: the runs made before the kinetic equation was
    named read chi0 at the midpoint, so a dense scene with intruders that names no [enskog]
    rule gets equation = "standard" (what it ran), and the cells get the contact column
    (1/2). Any format: a dense scene that names no enskog.sampler and holds one random
    stream (st["rng"] of shape (4,): made before the chunked sampler) gets sampler =
    "serial", what it ran. Anything else passes unchanged."""
    sp = spec_for(load_scene(scene))
    one_stream = np.ndim(st.get("rng", np.zeros((2, 4)))) == 1
    serial = sp.enskog and one_stream and "sampler" not in scene.get("enskog", {})
    if fmt != checkpoint.FORMAT_SLAB_MIDPOINT and not serial:
        return scene, st
    scene = json.loads(json.dumps(scene))
    st = dict(st)
    if fmt == checkpoint.FORMAT_SLAB_MIDPOINT:
        if "enskog" not in scene and sp.enskog and sp.intruders:
            scene["enskog"] = {**OPTIONAL_DEFAULTS["enskog"], "equation": "standard"}
        cells = st["cells"]
        st["cells"] = np.concatenate([cells, np.full((cells.shape[0], 1), 0.5)], axis=1)
    if serial:
        scene["enskog"] = {**OPTIONAL_DEFAULTS["enskog"], **scene.get("enskog", {}),
                           "sampler": "serial"}
    return scene, st


def stored(path) -> tuple[dict, dict[str, np.ndarray]]:
    """(scene, state) of a slab checkpoint of the current or the midpoint format (upgraded)."""
    fmt, scene = checkpoint.format_and_scene(path)
    if fmt not in (checkpoint.FORMAT, checkpoint.FORMAT_SLAB_MIDPOINT):
        raise ValueError(f"{path}: checkpoint format {fmt}, expected {checkpoint.FORMAT}")
    return upgrade(fmt, scene, checkpoint.load(path, scene, fmt))


def load_or_extend(path, scene: dict, su: SlabSetup) -> dict[str, np.ndarray]:
    """The checkpoint's state for `scene`, or, when the checkpoint's scene differs only by a
    shorter production (budget.duration and budget.batches in the same proportion, so the
    batches are equally long), that state with empty batches appended: the production then
    continues where it stopped, and the extended run is bit-identical to one run at the
    longer budget from the start (the batch of a block, block * batches // n_prod, is the
    same in both). Anything else: checkpoint.load's ValueError."""
    old, st = stored(path)
    new = json.loads(json.dumps(scene, sort_keys=True))

    def rest(s: dict) -> dict:
        return {**s, "budget": {k: v for k, v in s["budget"].items()
                                if k not in ("duration", "batches")}}

    if old == new:
        return st
    if rest(old) != rest(new):
        raise ValueError(f"{path}: checkpoint belongs to a different scene; "
                         "remove it or run without --resume")
    nb0, nb = old["budget"]["batches"], new["budget"]["batches"]
    n_prod0 = max(nb0, round(old["budget"]["duration"] / (su.steps_per_block
                                                           * su.params[PARAMS.dt])))
    if nb < nb0 or nb * n_prod0 != nb0 * su.n_prod:
        raise ValueError(
            f"budget.batches = {nb} cannot extend the checkpoint's {nb0} batches of "
            f"{n_prod0} blocks; allowed: a run extended keeps the batch length "
            f"(budget.duration = {old['budget']['duration']:g} * batches / {nb0})")
    for k in ("acc_prof", "acc_tally", "acc_n", "acc_flux", "acc_flux_n"):
        if k in st:  # the flux's only with [flux]
            st[k] = np.concatenate([st[k], np.zeros((nb - nb0,) + st[k].shape[1:])])
    return st


def reanalyse(sc: Scene, st: dict[str, np.ndarray], *,
              last_batches: int | None = None) -> SlabResult:
    """The SlabResult of a stored slab state (a checkpoint's arrays) by the current
    estimators, over its last `last_batches` production batches that hold data (all when
    None): every batch's accumulators are in the state, so a window is a slice of them."""
    su, spec = setup(sc), spec_for(sc)
    st = dict(st)
    complete = int(st["block"]) >= su.n_equil + su.n_prod
    if last_batches is not None:
        used = np.flatnonzero(st["acc_n"][:, 0] > 0)
        if isinstance(last_batches, bool) or not isinstance(last_batches, int) \
                or not 2 <= last_batches <= used.size:
            raise ValueError(f"last_batches = {last_batches!r} is invalid; allowed: None or an "
                             f"integer in [2, {used.size}] (the batches holding data)")
        keep = used[used.size - last_batches:]
        for k in ("acc_prof", "acc_tally", "acc_n"):
            st[k] = st[k][keep[0]:]
    return analyse(sc, su, spec, st, complete)


def run(sc: Scene, *, out: "str | Path | None" = None, resume: bool = False,
        progress: bool = True, max_blocks: int | None = None,
        threads: int | None = None) -> SlabResult:
    """Run a single-point slab scene (arguments: granseg.dsmc.simulate; threads: those of
    the chunked Enskog sampler, which gives the same numbers on any count; the other slab
    kernels are serial)."""
    su = setup(sc)
    spec = spec_for(sc)
    kern = load(spec)
    paths = None if out is None else RunFiles.for_scene(out, sc)
    scene_dict = sc.to_dict()
    if resume and paths and paths.checkpoint.exists():
        st = load_or_extend(paths.checkpoint, scene_dict, su)
    else:
        st = initial_state(sc, su, spec)
    work = work_arrays(su, st)
    prof = np.zeros((su.ncell, PROFILE.width))
    p = su.params
    se = su.steps_per_block * p[PARAMS.dt]
    total = su.n_equil + su.n_prod
    nb = sc["budget"]["batches"]
    wall0 = time.perf_counter()
    last = wall0
    ran = 0
    bar = progress_bar(sc, total, int(st["block"])) if progress else None
    try:
        while int(st["block"]) < total and (max_blocks is None or ran < max_blocks):
            blk = int(st["block"])
            before = st["tally"].copy()
            with use_threads(threads):
                step = kern.advance(su.steps_per_block, int(st["step"]), st["gas"], st["intr"],
                                    st["rng"], st["cells"], st["tally"], st["counts"], p, *work)
            st["step"] = np.int64(step)
            if not spec.walls and spec.thermostat:
                remove_drift(st, su.d)
            prof[:] = 0.0
            kern.sample(st["gas"], st["intr"], su.ncell, su.L, prof)
            if spec.enskog:
                enskog.update(st, prof[:, PROFILE.n], su.vcell, se, sc)
            inc = st["tally"] - before
            if blk < su.n_equil:
                if spec.intruders and blk == su.n_equil // 2:
                    weight = equilibrium.start_weights(su.d, su.phi * st["enskog_n"],
                                                       sc.system()["omega"]) \
                        if spec.gas_force and spec.enskog else None
                    reposition_intruders(st, su, sc["budget"]["seed"], prof,
                                          sc["geometry"]["intruder_start_lambda"], weight)
                if spec.thermostat:
                    update_thermostat(sc, su, st, blk, inc[:su.ncell, TALLY.eloss],
                                       prof[:, PROFILE.n], se)
            else:
                k = (blk - su.n_equil) * nb // su.n_prod
                st["acc_prof"][k] += prof
                st["acc_tally"][k] += inc
                st["acc_n"][k] += (1.0, se)
            if "flux" in sc.spec:  # the intruder-flux windows and resets (slab.flux)
                flux.record(sc, su, st, blk, prof)
            st["block"] = np.int64(blk + 1)
            ran += 1
            if bar is not None:
                bar.update(1)
            now = time.perf_counter()
            if paths and now - last > sc["budget"]["checkpoint_every"]:
                checkpoint.save(paths.checkpoint, st, scene_dict)
                last = now
    finally:
        if bar is not None:
            bar.close()
    complete = int(st["block"]) >= total
    res = analyse(sc, su, spec, st, complete)
    res.kernel = kern.__name__
    res.wall_time = time.perf_counter() - wall0
    if paths:
        checkpoint.save(paths.checkpoint, st, scene_dict)
        write_profiles(paths, res, su.ncell)
        if complete:
            write_result(paths, res)
    return res
