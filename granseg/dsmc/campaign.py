"""Campaigns: run every point of one or more scenes, on local processes or a Dask cluster.

Points are independent runs (each with its own seed), so the campaign is an embarrassingly
parallel map: concurrent.futures.ProcessPoolExecutor by default, a Dask distributed
Client when a scheduler address (tcp://host:port) is given. Each worker renders/loads its
kernels from the shared cache directory, so only the first run of a spec compiles.
"""
from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from .scene import Scene, load_scene
from .dispatch import AnyResult, simulate

#: Seconds to wait for a Dask scheduler before giving up with an OSError.
SCHEDULER_CONNECT_TIMEOUT = 5.0


def check_workers(workers: Any) -> None:
    """ValueError unless workers is None (automatic) or an integer >= 1."""
    if workers is None:
        return
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"--workers = {workers!r} is invalid; allowed: an integer >= 1 "
                         "(or omit it for min(points, cpu count))")


def expand(scenes: "Scene | str | Path | Mapping[str, Any] | Sequence[Any]",
           overrides: Mapping[str, Any] | None = None) -> list[Scene]:
    """All single-point Scenes of `scenes` (one scene or a list of them): the edge where
    paths, names and dicts become Scenes, each validated once."""
    if isinstance(scenes, (Scene, str, Path, Mapping)):
        scenes = [scenes]
    out: list[Scene] = []
    for s in scenes:
        out.extend(load_scene(s, overrides).points())
    return out


def _run_point(scene: Scene, out: str | None, resume: bool, threads: int | None) -> AnyResult:
    return simulate(scene, out=out, resume=resume, progress=False, threads=threads)


def run_campaign(scenes: "Scene | str | Path | Mapping[str, Any] | Sequence[Any]", *,
                 overrides: Mapping[str, Any] | None = None, scheduler: str | None = None,
                 workers: int | None = None, out: "str | Path | None" = None,
                 resume: bool = False, progress: bool = True,
                 threads: int | None = None) -> list[AnyResult]:
    """Run every point of `scenes`; results in point order.

    scheduler: a Dask scheduler address (``tcp://...``) or a distributed.Client; None runs
    on local processes (``workers`` of them, an integer >= 1; default min(points, cpu
    count)). An unreachable scheduler raises OSError after SCHEDULER_CONNECT_TIMEOUT seconds.
    threads: per run; default NUMBA_NUM_THREADS for a serial campaign, and that divided
    among the local worker processes otherwise (results do not depend on it).
    """
    check_workers(workers)
    points = expand(scenes, overrides)
    out_s = None if out is None else str(out)
    if scheduler is not None:
        return _run_dask(points, scheduler, out_s, resume, threads)
    n = workers or min(len(points), os.cpu_count() or 1)
    if n <= 1 or len(points) == 1:
        return [simulate(p, out=out_s, resume=resume, progress=progress, threads=threads)
                for p in points]
    if threads is None:
        import numba
        threads = max(1, numba.config.NUMBA_NUM_THREADS // n)
    ctx = multiprocessing.get_context("spawn")  # no fork of a process holding LLVM/threads
    with cf.ProcessPoolExecutor(max_workers=n, mp_context=ctx) as pool:
        futs = [pool.submit(_run_point, p, out_s, resume, threads) for p in points]
        _progress(futs, progress)
        return [f.result() for f in futs]


def _progress(futs: Iterable[cf.Future], enabled: bool) -> None:
    if not enabled:
        return
    from tqdm import tqdm
    import sys
    futs = list(futs)
    for _ in tqdm(cf.as_completed(futs), total=len(futs), desc="campaign", unit="point",
                  file=sys.stderr, delay=3.0, leave=False):
        pass


def _run_dask(points: list[Scene], scheduler: Any, out: str | None,
              resume: bool, threads: int | None) -> list[AnyResult]:
    from distributed import Client

    client = scheduler if isinstance(scheduler, Client) else \
        Client(scheduler, timeout=SCHEDULER_CONNECT_TIMEOUT)
    try:
        futs = client.map(_run_point, points, out=out, resume=resume, threads=threads,
                          pure=False)
        return client.gather(futs)
    finally:
        if client is not scheduler:
            client.close()
