"""Specialized DSMC kernels: render the jinja2 template for the operators a scene needs.

The scene decides which operators exist (:func:`spec_for`); the template emits a module
containing only those (no thermostat code for free cooling, no streaming unless D0 is
observed, no chi factor when dilute, no intruder loop without intruders, no energy tally
without the cooling-rate observable). The rendered source is written once, under a name
that is the hash of its text, to ``$GRANSEG_CACHE`` (default ``~/.cache/granseg``) and
imported from there, so numba's ``cache=True`` reuses the machine code across processes.

Templates: ``kernel.py.j2`` assembles the entry points from one fragment per operator
(``rng.j2``, ``thermostat.j2``, ``streaming.j2``, ``collide.j2``); slot indices come from
:mod:`granseg.dsmc.layout`. ``sampler.py.j2`` renders the random number generators alone,
for tests of their distributions.
"""
from __future__ import annotations

import hashlib
import importlib.util
import os
import sys
import threading
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import jinja2

from . import layout
from .scene import Scene

_TEMPLATES = Path(__file__).with_name("templates")
_LOCK = threading.Lock()
_LOADED: dict[str, ModuleType] = {}
_BY_SPEC: dict[KernelSpec, ModuleType] = {}  # filled below: one render per spec and process


@dataclass(frozen=True)
class KernelSpec:
    """The switches of the template; equal specs share one compiled kernel."""

    d: int
    thermostat: bool
    intruders: bool
    positions: bool
    dense: bool
    energy_loss: bool
    recollisions: bool = False

    @property
    def operators(self) -> list[str]:
        ops = ["gas_gas_collisions"]
        if self.dense:
            ops.append("enskog_chi")
        if self.thermostat:
            ops.append("thermostat_kicks")
        if self.intruders:
            ops.append("intruder_gas_collisions")
        if self.positions:
            ops.append("intruder_streaming")
        if self.energy_loss:
            ops.append("energy_loss_tally")
        if self.recollisions:
            ops.append("recollision_tally")
        return ops

    @property
    def key(self) -> str:
        return f"d{self.d}_" + "_".join(self.operators)


def spec_for(scene: Scene) -> KernelSpec:
    """Which operators the scene calls for."""
    sy, ef, ob = scene.system(), scene["effects"], scene["observables"]
    heated = ef["thermostat"] and not (sy["alpha"] == 1.0)  # xi^2 = zeta T/m = 0 at alpha = 1
    intruders = (ob["gamma"] or ob["D0"]) and scene["budget"]["intruders"] > 0
    return KernelSpec(
        d=int(sy["d"]),
        thermostat=bool(heated),
        intruders=bool(intruders),
        positions=bool(ob["D0"] and intruders),
        dense=scene.dense,
        energy_loss=bool(ob["cooling_rate"]),
        recollisions=bool(ob["recollisions"]),
    )


def _environment() -> jinja2.Environment:
    return jinja2.Environment(
        loader=jinja2.FileSystemLoader(str(_TEMPLATES)),
        trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True,
        undefined=jinja2.StrictUndefined,
    )


def render(spec: KernelSpec) -> str:
    """The kernel module's source for this spec."""
    return _environment().get_template("kernel.py.j2").render(
        key=spec.key, operators=spec.operators, **spec.__dict__,
        **layout.template_context(spec.d, spec.recollisions))


def cache_dir() -> Path:
    """Where rendered kernels (and numba's cache of them) live."""
    root = os.environ.get("GRANSEG_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.expanduser("~/.cache"), "granseg")
    path = Path(root) / "dsmc_kernels"
    path.mkdir(parents=True, exist_ok=True)
    return path


def load(spec: KernelSpec) -> ModuleType:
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
