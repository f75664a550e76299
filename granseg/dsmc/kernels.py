"""The one kernel loader: render a spec's jinja2 template, cache it by content hash, import it.

A spec (granseg.dsmc.homogeneous.spec.KernelSpec, granseg.dsmc.slab.spec.SlabSpec) names
its template (``spec.template``), the operators the scene calls for (``spec.operators``)
and the slot layouts the template reads (``spec.layouts()``); the template emits a module
containing only those operators (no thermostat code for free cooling, no streaming unless
D0 is observed, no chi factor when dilute, ...). The rendered source is written once,
under a name that is the hash of its text, to ``$GRANSEG_CACHE`` (default
``~/.cache/granseg``) and imported from there, so numba's ``cache=True`` reuses the machine
code across processes.

Templates (templates/): ``kernel.py.j2`` (homogeneous) and ``slab.py.j2`` assemble their
entry points from shared fragments (``rng.j2``, ``collide.j2``, ...) and their own
(``thermostat.j2``, ``streaming.j2``, ``enskog_collide.j2``). ``sampler.py.j2`` renders the
random number generators alone, for tests of their distributions.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import threading
from pathlib import Path
from types import ModuleType
from typing import Any, Hashable, Protocol

import jinja2

_TEMPLATES = Path(__file__).with_name("templates")
_LOCK = threading.Lock()
_LOADED: dict[str, ModuleType] = {}
_BY_SPEC: dict[Hashable, ModuleType] = {}  # one render per spec and process


class Spec(Protocol):
    """What the loader needs of a kernel spec (a frozen dataclass of template switches)."""

    template: str

    @property
    def key(self) -> str: ...

    @property
    def operators(self) -> list[str]: ...

    def layouts(self) -> dict[str, Any]: ...


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(_TEMPLATES)),
        trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )


def render(spec: Spec) -> str:
    """The kernel module's source for this spec."""
    return _environment().get_template(spec.template).render(
        key=spec.key, operators=spec.operators, **spec.__dict__, **spec.layouts())


def cache_dir() -> Path:
    """Where rendered kernels (and numba's cache of them) live."""
    root = os.environ.get("GRANSEG_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "granseg")
    path = Path(root) / "dsmc_kernels"
    path.mkdir(parents=True, exist_ok=True)
    return path


def load(spec: Spec) -> ModuleType:
    """Render (if needed), write (once, atomically) and import the kernel module for spec.

    A process renders each spec once: later edits of the template do not reach a running
    process (whose driver may not match them)."""
    if spec not in _BY_SPEC:
        _BY_SPEC[spec] = _import(render(spec))
    return _BY_SPEC[spec]


def load_sampler() -> ModuleType:
    """The kernels' random number generators on their own (``draw_normals``), for tests."""
    return _import(_environment().get_template("sampler.py.j2").render())


def _import(source: str) -> ModuleType:
    """Import `source` as a module named after its hash, written once to cache_dir()."""
    digest = hashlib.sha256(source.encode()).hexdigest()[:16]
    modname = f"granseg_dsmc_kernel_{digest}"
    with _LOCK:
        if modname in _LOADED:
            return _LOADED[modname]
        path = cache_dir() / f"{modname}.py"
        if not path.exists() or path.read_text() != source:
            tmp = path.with_suffix(f".tmp{os.getpid()}_{threading.get_ident()}")
            tmp.write_text(source)
            os.replace(tmp, path)
        spec_ = importlib.util.spec_from_file_location(modname, path)
        module = importlib.util.module_from_spec(spec_)
        sys.modules[modname] = module
        spec_.loader.exec_module(module)
        _LOADED[modname] = module
        return module
