"""Scenes: a validated description of one DSMC run (or a sweep of runs).

A scene is a TOML file (or an equivalent dict) with the sections

    [system]       d, M, omega, phi, alpha, alpha0 (defaults to alpha)
    [effects]      thermostat (false = free cooling), dense (false = Boltzmann, chi = chi0 = 1)
    [observables]  gamma, D0, cooling_rate, a2 (booleans); msd_segment, msd_fit_from (1/nu)
    [budget]       particles, intruders, dt and durations in units of 1/nu, seed, ...
    [sweep]        optional: lists of values for keys of [system] (cartesian product)

and, for the slab wing (a walled slab or a periodic box resolved along z), [geometry],
[walls], [field] and the optional [enskog] (granseg.dsmc.slab.sections); a scene without
[geometry] is the homogeneous box. Plus the top-level ``name`` and ``description``. Unknown keys and out-of-range values raise
ValueError naming the key and the allowed range. Every number must be finite (TOML accepts
``inf`` and ``nan``; a scene does not), and sizes have upper limits (:data:`LIMITS`) so that a
typo cannot ask for 1e11 particles or 1e5 hours of run time. Times are in units of 1/nu with
nu = n sigma^(d-1) sqrt(2 T/m) at the thermostat's target temperature (see docs/DSMC.md).
"""
from __future__ import annotations

import copy
import difflib
import itertools
import math
import tomllib
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, Iterator, Mapping

from ..parameters import M_RANGE, OMEGA_RANGE, PHI_MAX
from .slab import sections as slab_sections

#: Defaults of every section; a key absent here is unknown.
DEFAULTS: dict[str, dict[str, Any]] = {
    "system": {"d": 3, "M": 1.0, "omega": 1.0, "phi": 0.0, "alpha": 1.0, "alpha0": None},
    "effects": {"thermostat": True, "dense": True},
    "observables": {
        "gamma": True, "D0": False, "cooling_rate": True, "a2": True,
        "msd_segment": 4.0, "msd_fit_from": 1.5, "subensembles": 8, "recollisions": False,
    },
    "budget": {
        "particles": 20000, "intruders": 20000, "dt": 2.5e-4, "sample_every": 0.25,
        "equilibration": 5.0, "duration": 40.0, "seed": 1, "batches": 10,
        "checkpoint_every": 30.0, "group_size": 4096, "regroup_every": 0.25,
    },
}
#: Optional sections of the slab geometry (granseg.dsmc.slab.sections); a scene that names
#: [geometry] gets all three with their defaults, a homogeneous scene none of them.
SLAB_DEFAULTS = slab_sections.DEFAULTS
#: Optional sections that exist only when named: [enskog], [gas_force]
#: (granseg.dsmc.slab.sections).
OPTIONAL_DEFAULTS = slab_sections.OPTIONAL_DEFAULTS
TOP_LEVEL = ({"name", "description", "sweep"} | set(DEFAULTS) | set(SLAB_DEFAULTS)
             | set(OPTIONAL_DEFAULTS))
SWEEPABLE = set(DEFAULTS["system"]) | {"seed"}

#: Upper limits of the run size (see :func:`_validate_point`); the parameter window
#: (phi, M, omega) is the theory's, granseg.parameters.PHI_MAX, M_RANGE and OMEGA_RANGE.
LIMITS: dict[str, float] = {
    # per species; state rows are float64: a gas particle holds d + 1 numbers (32 B for d = 3),
    # an intruder 2 d + 2 (64 B), so 5e7 of each is ~1.6 GB + 3.2 GB before temporaries
    "particles": 5e7,
    # (equilibration + duration) / dt: the kernel's step count
    "steps": 1e10,
    # (equilibration + duration) / sample_every: samples kept in memory and in timeseries.csv
    "samples": 1e7,
}
#: The window of M and omega: where the theory the thermostat strength and the initial
#: intruder temperature come from is tested finite.
WINDOW = {"M": M_RANGE, "omega": OMEGA_RANGE}
#: Bytes of state per particle (float64 rows of simulate.initial_state), for the messages.
STATE_BYTES = {"particles": lambda d: 8 * (d + 1), "intruders": lambda d: 8 * (2 * d + 2)}


def _check(cond: bool, key: str, allowed: str, value: Any) -> None:
    if not cond:
        raise ValueError(f"{key} = {value!r} is invalid; allowed: {allowed}")


#: The keys that take integers (an exactly integral float such as 1e4 is taken as one).
INTEGER_KEYS = (("budget", "particles"), ("budget", "intruders"), ("budget", "seed"),
                ("budget", "batches"), ("budget", "group_size"), ("observables", "subensembles"))


def _validate_point(s: Mapping[str, Mapping[str, Any]]) -> None:
    """Range checks of one resolved parameter point (the messages name key and range)."""
    sy, b, ob = s["system"], s["budget"], s["observables"]
    _check(sy["d"] in (2, 3) and not isinstance(sy["d"], bool), "system.d", "2 or 3", sy["d"])
    d = sy["d"]
    for k, (lo, hi) in WINDOW.items():
        _check(_is_finite(sy[k]) and lo <= sy[k] <= hi, f"system.{k}",
               f"a finite number in [{lo:g}, {hi:g}] (the range the theory handles)", sy[k])
    pm = PHI_MAX[d]
    _check(_is_finite(sy["phi"]) and 0 <= sy["phi"] < pm, "system.phi",
           f"[0, {pm}) for d = {d}", sy["phi"])
    for k in ("alpha", "alpha0"):
        _check(_is_finite(sy[k]) and 0 < sy[k] <= 1, f"system.{k}", "(0, 1]", sy[k])
    for k in ("thermostat", "dense"):
        _check(isinstance(s["effects"][k], bool), f"effects.{k}", "true or false", s["effects"][k])
    for k in ("gamma", "D0", "cooling_rate", "a2", "recollisions"):
        _check(isinstance(ob[k], bool), f"observables.{k}", "true or false", ob[k])
    for section, k in INTEGER_KEYS:
        x = s[section][k]
        _check(isinstance(x, int) and not isinstance(x, bool), f"{section}.{k}", "an integer", x)
    _check(b["particles"] >= 2, "budget.particles", ">= 2", b["particles"])
    needs_intruders = ob["gamma"] or ob["D0"]
    _check(b["intruders"] >= (1 if needs_intruders else 0), "budget.intruders",
           ">= 1 when gamma or D0 is observed, else >= 0", b["intruders"])
    nmax = LIMITS["particles"]
    for k in ("particles", "intruders"):
        per = STATE_BYTES[k](d)
        _check(b[k] <= nmax, f"budget.{k}",
               f"<= {nmax:.0e} per species (each takes {per} B of state for d = {d}, "
               f"{nmax * per / 1e9:.1f} GB at the limit)", b[k])
    _check(b["seed"] >= 0, "budget.seed", ">= 0", b["seed"])
    _check(b["group_size"] == 0 or 2 <= b["group_size"] <= nmax, "budget.group_size",
           f"0 (one group: candidates from the whole gas) or an integer in [2, {nmax:.0e}]",
           b["group_size"])
    _check(b["batches"] >= 2, "budget.batches", ">= 2", b["batches"])
    _check(ob["subensembles"] >= 2, "observables.subensembles", ">= 2", ob["subensembles"])
    for k in ("dt", "sample_every", "checkpoint_every", "regroup_every"):
        _check(_is_finite(b[k]) and b[k] > 0, f"budget.{k}", "a finite number > 0", b[k])
    _check(b["dt"] <= 0.05, "budget.dt", "(0, 0.05] (units of 1/nu)", b["dt"])
    _check(b["sample_every"] >= b["dt"], "budget.sample_every", ">= budget.dt", b["sample_every"])
    for k in ("equilibration", "duration"):
        _check(_is_finite(b[k]) and b[k] >= 0, f"budget.{k}", "a finite number >= 0", b[k])
    _check(b["duration"] >= b["sample_every"], "budget.duration", ">= budget.sample_every",
           b["duration"])
    run = b["equilibration"] + b["duration"]
    smax, nsmax = LIMITS["steps"], LIMITS["samples"]
    _check(run / b["dt"] <= smax, "budget.duration",
           f"(budget.equilibration + budget.duration) / budget.dt <= {smax:.0e} steps "
           f"(here {run / b['dt']:.3g})", b["duration"])
    _check(run / b["sample_every"] <= nsmax, "budget.duration",
           f"(budget.equilibration + budget.duration) / budget.sample_every <= {nsmax:.0e} "
           f"samples (here {run / b['sample_every']:.3g})", b["duration"])
    seg, fit = ob["msd_segment"], ob["msd_fit_from"]
    _check(_is_finite(seg) and seg > 0, "observables.msd_segment", "a finite number > 0", seg)
    _check(_is_finite(fit) and fit >= 0, "observables.msd_fit_from", "a finite number >= 0", fit)
    if ob["D0"]:
        _check(seg >= 2 * b["sample_every"], "observables.msd_segment",
               ">= 2 * budget.sample_every", seg)
        _check(fit < seg, "observables.msd_fit_from", "[0, observables.msd_segment)", fit)
        _check(seg <= b["duration"], "budget.duration",
               f">= observables.msd_segment = {seg:g} (one MSD segment must fit in the "
               "production; or lower observables.msd_segment)", b["duration"])
        _check(ob["subensembles"] <= b["intruders"], "observables.subensembles",
               "<= budget.intruders", ob["subensembles"])


def is_dense(spec: Mapping[str, Mapping[str, Any]]) -> bool:
    """A dense point (the one definition, see Scene.dense): effects.dense and phi > 0."""
    return bool(spec["effects"]["dense"] and spec["system"]["phi"] > 0)


def _is_num(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _is_finite(x: Any) -> bool:
    """A real number (not a bool) that is neither inf nor nan (nor an int beyond float)."""
    if not _is_num(x):
        return False
    try:
        return math.isfinite(x)
    except OverflowError:  # an int too large for a float
        return False


@dataclass(frozen=True)
class Scene:
    """A validated scene: ``spec`` holds every section with defaults filled in.

    ``spec["system"]["alpha0"]`` is None when alpha0 is tied to alpha (the paper's
    alpha0 = alpha sweeps); :meth:`system` resolves it.
    """

    name: str
    spec: dict[str, dict[str, Any]]
    sweep: dict[str, list[Any]] = field(default_factory=dict)
    description: str = ""

    @property
    def geometry(self) -> str:
        """'homogeneous', or the slab geometry's kind ('slab', 'periodic')."""
        return self.spec["geometry"]["kind"] if "geometry" in self.spec else "homogeneous"

    @property
    def dense(self) -> bool:
        """Enskog collisions (contact values chi, chi0 of (7.2), (7.3); in a slab the
        spatial Enskog collisions): effects.dense with system.phi > 0."""
        return is_dense(self.spec)

    @property
    def is_sweep(self) -> bool:
        return bool(self.sweep)

    def __getitem__(self, section: str) -> dict[str, Any]:
        return self.system() if section == "system" else self.spec[section]

    def system(self) -> dict[str, Any]:
        """[system] with alpha0 resolved (alpha0 = alpha when not given)."""
        sy = dict(self.spec["system"])
        if sy["alpha0"] is None:
            sy["alpha0"] = sy["alpha"]
        return sy

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"name": self.name, "description": self.description}
        out.update(copy.deepcopy(self.spec))
        if out["system"]["alpha0"] is None:
            del out["system"]["alpha0"]
        if self.sweep:
            out["sweep"] = copy.deepcopy(self.sweep)
        return out

    def points(self) -> Iterator["Scene"]:
        """The single-point scenes of a sweep (cartesian product, first key slowest).

        Each point gets its own seed, base_seed * 1000 + index, unless the sweep is over seed.
        The points are built as Scenes directly: :func:`from_dict` validated every one of
        them already.
        """
        if not self.sweep:
            yield self
            return
        keys = list(self.sweep)
        for i, values in enumerate(itertools.product(*(self.sweep[k] for k in keys))):
            spec = copy.deepcopy(self.spec)
            for k, val in zip(keys, values):
                spec["budget" if k == "seed" else "system"][k] = val
            if "seed" not in keys:
                spec["budget"]["seed"] = self.spec["budget"]["seed"] * 1000 + i
            label = ",".join(f"{k}={val:g}" for k, val in zip(keys, values))
            yield Scene(name=f"{self.name}[{label}]", spec=spec, description=self.description)

    def label(self) -> str:
        """A file-system safe label of this point."""
        return "".join(c if c.isalnum() or c in "-_.=," else "_" for c in self.name)


def from_dict(raw: Mapping[str, Any]) -> Scene:
    """Validate a scene dict (TOML layout) and fill in defaults."""
    if not isinstance(raw, Mapping):
        raise ValueError(f"a scene must be a table/dict, got {type(raw).__name__}")
    for key in ("name", "description"):
        if key in raw and not isinstance(raw[key], str):
            raise ValueError(f"{key} must be a string, got {raw[key]!r}")
    for key in raw:
        if key not in TOP_LEVEL:
            raise ValueError(f"unknown key {key!r}; allowed top-level keys: {sorted(TOP_LEVEL)}")
    # the slab's sections exist (all three, with defaults) only when the scene names one
    sections = {**DEFAULTS, **(SLAB_DEFAULTS if any(k in raw for k in SLAB_DEFAULTS) else {}),
                **{k: v for k, v in OPTIONAL_DEFAULTS.items() if k in raw}}
    spec: dict[str, dict[str, Any]] = {}
    for section, defaults in sections.items():
        given = raw.get(section, {}) or {}
        if not isinstance(given, Mapping):
            raise ValueError(f"{section} must be a table")
        for key in given:
            if key not in defaults:
                raise ValueError(f"unknown key '{section}.{key}'; allowed: {sorted(defaults)}")
        spec[section] = {**defaults, **dict(given)}
    for section, k in INTEGER_KEYS:  # 1e4 is an integer; 1.5 stays a float and is refused
        x = spec[section][k]
        if isinstance(x, float) and x.is_integer() and abs(x) < 2 ** 53:
            spec[section][k] = int(x)
    sweep = dict(raw.get("sweep", {}) or {})
    for k, v in sweep.items():
        if k not in SWEEPABLE:
            raise ValueError(f"unknown key 'sweep.{k}'; sweepable: {sorted(SWEEPABLE)}")
        if not isinstance(v, (list, tuple)) or not v:
            raise ValueError(f"sweep.{k} must be a non-empty list, got {v!r}")
        sweep[k] = list(v)
    sy = spec["system"]
    for k in ("M", "omega", "phi", "alpha", "alpha0"):
        if _is_finite(sy[k]):
            sy[k] = float(sy[k])
        if k in sweep:
            sweep[k] = [float(v) if _is_finite(v) else v for v in sweep[k]]
    for values in itertools.product(*sweep.values()):  # every point of the sweep
        trial = copy.deepcopy(spec)
        for k, val in zip(sweep, values):
            trial["budget" if k == "seed" else "system"][k] = val
        if trial["system"]["alpha0"] is None:
            trial["system"]["alpha0"] = trial["system"]["alpha"]
        if "geometry" in trial:
            slab_sections.validate(trial)
        slab_sections.validate_optional(trial, is_dense(trial))
        _validate_point(trial)
    name = str(raw.get("name", "scene"))
    return Scene(name=name, spec=spec, sweep=sweep, description=str(raw.get("description", "")))


def builtin_names() -> list[str]:
    """Names of the scenes shipped in granseg/scenes/."""
    root = resources.files("granseg") / "scenes"
    return sorted(p.name[:-5] for p in root.iterdir() if p.name.endswith(".toml"))


def load_scene(scene: "str | Path | Mapping[str, Any] | Scene",
               overrides: "Mapping[str, Any] | None" = None) -> Scene:
    """A Scene from a path, a built-in name, a dict or a Scene, with optional dotted overrides.

    This is the edge: everything after it (simulate, the campaign) takes Scenes. A Scene
    without overrides is returned as it is (it was validated when it was made)."""
    if isinstance(scene, Scene):
        if not overrides:
            return scene
        raw = scene.to_dict()
    elif isinstance(scene, Mapping):
        raw = copy.deepcopy(dict(scene))
    else:
        path = Path(scene)
        if not path.suffix and not path.exists():
            names = builtin_names()
            if str(scene) not in names:
                raise ValueError(f"no scene file {str(scene)!r} and no built-in scene of that "
                                 f"name; built-ins: {names}")
            text = (resources.files("granseg") / "scenes" / f"{scene}.toml").read_text()
        else:
            if not path.exists():
                raise ValueError(f"scene file {str(path)!r} does not exist")
            text = path.read_text()
        try:
            raw = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise ValueError(f"{scene}: invalid TOML: {exc}") from None
        raw.setdefault("name", path.stem)
    for key, value in (overrides or {}).items():
        _set_dotted(raw, key, value)
    return from_dict(raw)


def _set_dotted(raw: dict[str, Any], key: str, value: Any) -> None:
    """Set 'section.key' (or a bare key that names exactly one section's key) in raw."""
    if "." in key:
        section, sub = key.split(".", 1)
    else:
        owners = [s for s, keys in DEFAULTS.items() if key in keys]
        if key in ("name", "description"):
            raw[key] = value
            return
        if len(owners) != 1:
            raise ValueError(f"unknown key {key!r} in --set; use section.key with section in "
                             f"{sorted(DEFAULTS)}")
        section, sub = owners[0], key
    if section == "sweep":
        if sub not in SWEEPABLE:
            raise ValueError(f"unknown key 'sweep.{sub}'; sweepable: {sorted(SWEEPABLE)}")
    elif section not in (all_ := {**DEFAULTS, **SLAB_DEFAULTS, **OPTIONAL_DEFAULTS}) \
            or sub not in all_[section]:
        raise ValueError(_unknown_key(section, sub, all_))
    raw.setdefault(section, {})
    raw[section][sub] = value
    if section == "system" and sub in raw.get("sweep", {}):
        raw["sweep"].pop(sub)  # an explicit value replaces the sweep over that key
        if not raw["sweep"]:
            raw.pop("sweep")


def _unknown_key(section: str, sub: str, sections: Mapping[str, Mapping[str, Any]]) -> str:
    """The message for an unknown --set key: the nearest known key, the sections, and the
    keys of the section meant."""
    keys = [f"{s}.{k}" for s, d in sections.items() for k in d]
    near = difflib.get_close_matches(f"{section}.{sub}", keys, n=1, cutoff=0.75)
    meant = section if section in sections else (near[0].split(".")[0] if near else None)
    text = f"unknown key '{section}.{sub}'" + (f" (did you mean {near[0]!r}?)" if near else "")
    text += f"; sections: {sorted(sections)}"
    if meant:
        text += f"; keys of [{meant}]: {', '.join(sorted(sections[meant]))}"
    return text


def parse_value(text: str) -> Any:
    """A --set value: TOML scalar or array syntax, else the bare string."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        return text
