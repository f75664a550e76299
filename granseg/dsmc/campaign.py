"""Campaigns: run every point of one or more scenes, on local processes or a Dask cluster,
and keep what they measured in one store.

Points are independent runs (each with its own seed), so a campaign is an embarrassingly
parallel map: concurrent.futures.ProcessPoolExecutor by default, a Dask distributed
Client when a scheduler address (tcp://host:port) is given. Each worker renders/loads its
kernels from the shared cache directory, so only the first run of a spec compiles.

:class:`Campaign` adds what a data-producing campaign needs: a row builder (scene, result)
-> row, run-or-reuse keyed on the scene's :func:`digest` (a stored row with the same digest
is reused, a changed scene is run again) and one :class:`Store`: ``<stem>.json`` of schema
``{description, scenes, points}`` (scenes by digest; every point carries the digest of its
scene, or ``derived_from``: the digests of the runs a derived row combines) and
``<stem>.csv`` (the table's columns), both written atomically.
"""
from __future__ import annotations

import concurrent.futures as cf
import copy
import hashlib
import json
import multiprocessing
import os
import sys
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import Any, Callable, Iterable, Iterator, Mapping, Sequence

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


def digest(scene: "Scene | Mapping[str, Any]") -> str:
    """A stable hash of the validated scene (its description, prose, left out): equal for
    scenes that run the same simulation into the same run directory."""
    d = load_scene(scene).to_dict()
    d.pop("description", None)
    text = json.dumps(d, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _run_point(scene: Scene, out: str | None, resume: bool, threads: int | None) -> AnyResult:
    return simulate(scene, out=out, resume=resume, progress=False, threads=threads)


def _completed(points: list[Scene], *, scheduler: Any = None, workers: int | None = None,
               out: str | None = None, resume: bool = False, progress: bool = True,
               threads: int | None = None) -> Iterator[tuple[int, AnyResult]]:
    """(index, result) of every point as it finishes: serially, on local processes or on a
    Dask scheduler."""
    if not points:
        return
    if scheduler is not None:
        yield from enumerate(_run_dask(points, scheduler, out, resume, threads))
        return
    n = workers or min(len(points), os.cpu_count() or 1)
    if n <= 1 or len(points) == 1:
        for i, p in enumerate(points):
            yield i, simulate(p, out=out, resume=resume, progress=progress, threads=threads)
        return
    if threads is None:
        import numba
        threads = max(1, numba.config.NUMBA_NUM_THREADS // n)
    ctx = multiprocessing.get_context("spawn")  # no fork of a process holding LLVM/threads
    with cf.ProcessPoolExecutor(max_workers=n, mp_context=ctx) as pool:
        futs = {pool.submit(_run_point, p, out, resume, threads): i
                for i, p in enumerate(points)}
        for f in _progress(futs, progress):
            yield futs[f], f.result()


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
    got = dict(_completed(points, scheduler=scheduler, workers=workers,
                          out=None if out is None else str(out), resume=resume,
                          progress=progress, threads=threads))
    return [got[i] for i in range(len(points))]


def _progress(futs: Iterable[cf.Future], enabled: bool) -> Iterator[cf.Future]:
    futs = list(futs)
    done = cf.as_completed(futs)
    if not enabled:
        yield from done
        return
    from tqdm import tqdm
    yield from tqdm(done, total=len(futs), desc="campaign", unit="point", file=sys.stderr,
                    delay=3.0, leave=False)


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


# ---------------------------------------------------------------------------- the store

def plain(x: Any) -> Any:
    """A CSV cell as csv.writer writes it ('' for None)."""
    return "" if x is None else x


def six_digits(x: Any) -> Any:
    """A CSV cell with floats to 6 significant digits ('' for None)."""
    return f"{x:.6g}" if isinstance(x, float) else plain(x)


@dataclass
class Store:
    """``<stem>.json`` ({description, scenes, points}) and ``<stem>.csv`` (the points' columns,
    when given), written together and atomically: both go to temporary files first and
    replace the old ones only when both are complete."""

    stem: Path
    columns: Sequence[str] = ()
    cell: Callable[[Any], Any] = plain

    @property
    def json_path(self) -> Path:
        return self.stem.with_name(self.stem.name + ".json")

    @property
    def csv_path(self) -> Path:
        return self.stem.with_name(self.stem.name + ".csv")

    def load(self) -> dict[str, Any]:
        """The stored data ({description, scenes, points}; empty ones if absent)."""
        if not self.json_path.exists():
            return {"description": "", "scenes": {}, "points": []}
        return json.loads(self.json_path.read_text())

    def write(self, description: str, scenes: Mapping[str, Any], points: Sequence[dict],
              csv_points: Sequence[dict] | None = None) -> None:
        """Replace both files; csv_points (default: points) are the CSV's rows."""
        import csv
        import io

        self.stem.parent.mkdir(parents=True, exist_ok=True)
        text = {self.json_path: json.dumps(
            {"description": description, "scenes": dict(scenes), "points": list(points)},
            indent=1, sort_keys=True, default=float) + "\n"}
        if self.columns:
            buf = io.StringIO(newline="")
            w = csv.DictWriter(buf, list(self.columns), extrasaction="ignore")
            w.writeheader()
            for r in points if csv_points is None else csv_points:
                w.writerow({k: self.cell(r.get(k)) for k in self.columns})
            text[self.csv_path] = buf.getvalue()
        tmps = {p: p.with_name(p.name + ".tmp") for p in text}
        try:
            for p, t in tmps.items():
                with open(t, "w", newline="") as fh:
                    fh.write(text[p])
            for p, t in tmps.items():
                os.replace(t, p)
        finally:
            for t in tmps.values():
                t.unlink(missing_ok=True)


# ---------------------------------------------------------------------------- campaigns

def vary(base: Mapping[str, Any], changes: Mapping[str, Any]) -> dict[str, Any]:
    """The scene `base` with `changes` applied section by section (a section's keys are
    updated, other keys replaced): a base scene plus one variation is one point."""
    out = copy.deepcopy(dict(base))
    for key, value in changes.items():
        if isinstance(value, Mapping) and isinstance(out.get(key), Mapping):
            out[key] = {**out[key], **copy.deepcopy(dict(value))}
        else:
            out[key] = copy.deepcopy(value)
    return out


def finished_result(scene: "Scene | Mapping[str, Any]", runs: "str | Path") -> Any:
    """The result.json of a finished run of `scene` under `runs` (attributes as the
    result's summary), or None when absent or of another scene."""
    sc = load_scene(scene)
    path = Path(runs) / sc.label() / "result.json"
    if not path.exists():
        return None
    summary = json.loads(path.read_text())
    return SimpleNamespace(**summary) if summary.get("scene") == sc.to_dict() else None


@dataclass
class Campaign:
    """Scenes (dicts: a base scene plus variations; or paths, built-in names, TOMLs with
    [sweep]), what one run's row holds, and where the rows are kept.

    row(scene, result) -> dict is the row of one run; arrange(rows) -> rows orders the run
    rows (and adds columns that compare rows; default: stored rows in their place, new ones
    after them in the order of the scenes); derive(rows) -> rows computes the rows that
    combine runs (each with ``derived_from``: their digests; a stored one of the same inputs
    is kept as stored, stored ones of other keys are kept), sorted by derived_key; csv:
    which rows form the CSV ("runs" or "derived"), columns its columns (none: JSON only)."""

    stem: str
    description: str
    scenes: Sequence[Any]
    row: Callable[[Mapping[str, Any], Any], dict]
    columns: Sequence[str] = ()
    cell: Callable[[Any], Any] = plain
    arrange: Callable[[list[dict]], list[dict]] | None = None
    derive: Callable[[list[dict]], list[dict]] | None = None
    derived_key: Callable[[dict], Any] = lambda r: r["derived_from"]
    csv: str = "runs"
    log: Callable[[str], None] = field(default=lambda s: print(s, flush=True))

    def store(self, data: "str | Path") -> Store:
        return Store(Path(data) / self.stem, self.columns, self.cell)

    def points(self) -> list[dict[str, Any]]:
        """The single-point scenes as dicts: a dict without a sweep as given (so the store
        keeps it as written), anything else (a path, a built-in name, a TOML with [sweep])
        as the validated points of its sweep."""
        out: list[dict[str, Any]] = []
        for sc in self.scenes:
            if isinstance(sc, Mapping) and "sweep" not in sc:
                out.append(dict(sc))
            else:
                out.extend(p.to_dict() for p in expand(sc))
        return out

    def run(self, data: "str | Path", runs: "str | Path", *, resume: bool = False,
            collect: bool = False, workers: int | None = 1, scheduler: Any = None,
            threads: int | None = None, progress: bool = False) -> list[dict]:
        """Run the scenes whose digest has no stored row (resuming their checkpoints under
        `runs` with resume; reusing a finished run there with resume or collect; with
        collect nothing is simulated) and store every row as it comes; rows of other scenes
        already stored are kept. Returns the stored points."""
        check_workers(workers)
        store = self.store(data)
        old = store.load()
        rows = {r["digest"]: r for r in old["points"] if "digest" in r}
        scenes = dict(old["scenes"])
        todo = []
        points = self.points()
        for sc in points:
            d = digest(sc)
            if d in rows:
                continue
            done = finished_result(sc, runs) if (resume or collect) else None
            if done is not None:
                rows[d], scenes[d] = {**self.row(sc, done), "digest": d}, copy.deepcopy(dict(sc))
            elif not collect:
                todo.append(sc)
        # without arrange: stored rows keep their place, new ones follow in scene order
        rank = {d: (0, i) for i, d in enumerate(rows)}
        rank.update({digest(sc): (1, i) for i, sc in enumerate(points)
                     if digest(sc) not in rank})
        points = self._write(store, rows, scenes, rank)
        for i, res in _completed([load_scene(s) for s in todo], scheduler=scheduler,
                                 workers=workers, out=str(runs), resume=resume,
                                 progress=progress, threads=threads):
            sc, d = todo[i], digest(todo[i])
            rows[d], scenes[d] = {**self.row(sc, res), "digest": d}, copy.deepcopy(dict(sc))
            self.log(f"{sc.get('name', d)}: " + ", ".join(
                f"{k} = {rows[d][k]:.5g}" for k in ("Lambda", "Lambda_err", "gamma", "D0_star")
                if isinstance(rows[d].get(k), float)))
            points = self._write(store, rows, scenes, rank)
        return points

    def _write(self, store: Store, rows: dict[str, dict], scenes: dict[str, Any],
               rank: dict[str, tuple[int, int]]) -> list[dict]:
        now = store.load()  # rows another process stored meanwhile are kept
        rows.update({r["digest"]: r for r in now["points"]
                     if "digest" in r and r["digest"] not in rows})
        scenes.update({d: s for d, s in now["scenes"].items() if d not in scenes})
        runs = sorted(rows.values(), key=lambda r: rank.get(r["digest"], (2, 0)))
        if self.arrange is not None:
            runs = self.arrange(runs)
        old = [r for r in now["points"] if "derived_from" in r]
        same = {_inputs(r): r for r in old}
        key = self.derived_key
        derived = {json.dumps(key(r)): r for r in old}
        for r in self.derive(runs) if self.derive else []:
            derived[json.dumps(key(r))] = same.get(_inputs(r), r)
        derived_rows = sorted(derived.values(), key=key)
        points = runs + derived_rows
        used = {d for r in points for d in ([r["digest"]] if "digest" in r
                                           else r.get("derived_from", []))}
        table = derived_rows if self.csv == "derived" else runs
        store.write(self.description, {d: s for d, s in scenes.items() if d in used}, points,
                    table)
        return points


def _inputs(derived: dict) -> str:
    """What a derived row is made of: the runs it combines and its text fields (a stored
    derived row of the same inputs is kept as it is, not recomputed)."""
    return json.dumps([derived["derived_from"],
                       {k: v for k, v in derived.items() if isinstance(v, str)}], sort_keys=True)


def load_points(stem: str, data: "str | Path | None" = None) -> dict[str, Any]:
    """A stored campaign's {description, scenes, points} (granseg/data/<stem>.json by
    default; empty ones if absent)."""
    if data is None:
        from importlib import resources
        path = resources.files("granseg") / "data" / f"{stem}.json"
        if not path.is_file():
            return {"description": "", "scenes": {}, "points": []}
        return json.loads(path.read_text())
    return Store(Path(data) / stem).load()
