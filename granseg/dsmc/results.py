"""The result every geometry's result extends: what a run was, what it cost, how it reads.

A result is a dataclass: the base fields below, then the geometry's statistics (one
standard error each), then one bulky field (time series or profiles) that the summary
leaves out. ``headline()`` is the line ``granseg simulate`` prints, ``summary()`` the dict
that ``--json`` prints and result.json holds (NaN as None), ``from_json`` its inverse (the
bulky field empty).
"""
from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import asdict, dataclass
from typing import Any, ClassVar, Mapping


def json_summary(result: Any, bulky: str) -> dict[str, Any]:
    """The fields of a result dataclass but the bulky one, NaN as None (JSON has no NaN)."""
    out = {k: v for k, v in asdict(result).items() if k != bulky}
    return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in out.items()}


def value_and_error(x: float | None, e: float | None) -> str:
    """'x ± e' with 5 and 2 significant digits; '-' for a missing value."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    if e is None or (isinstance(e, float) and math.isnan(e)):
        return f"{x:.5g}"
    return f"{x:.5g} ± {e:.2g}"


@dataclass
class RunResult:
    """What every run reports besides its statistics."""

    #: The name of the bulky field the summary leaves out (set by each result type).
    BULKY: ClassVar[str] = ""

    scene: dict[str, Any]
    seed: int
    operators: list[str]
    complete: bool
    kernel: str = ""  # granseg_dsmc_kernel_<hash of the rendered source>
    collisions: int = 0
    acceptance: float = math.nan
    exceedances: int = 0
    steps: int = 0
    wall_time: float = 0.0

    @property
    def name(self) -> str:
        """The scene's name."""
        return str(self.scene.get("name", ""))

    def summary(self) -> dict[str, Any]:
        """Everything but the bulky field, JSON-ready."""
        return json_summary(self, self.BULKY)

    def to_json(self) -> str:
        """The summary as JSON text (keys sorted, as in result.json)."""
        return json.dumps(self.summary(), indent=2, sort_keys=True)

    @classmethod
    def from_json(cls, data: "str | Mapping[str, Any]") -> "RunResult":
        """The result of a summary (JSON text or dict): None back to NaN, lists back to the
        fields' tuples; the bulky field empty. Unknown keys raise ValueError."""
        raw = json.loads(data) if isinstance(data, str) else dict(data)
        fields = {f.name: f for f in dataclasses.fields(cls)}
        unknown = sorted(set(raw) - set(fields))
        if unknown:
            raise ValueError(f"{cls.__name__}.from_json: unknown keys {unknown}")
        kw = {}
        for k, v in raw.items():
            default = fields[k].default
            if v is None and isinstance(default, float):
                v = math.nan
            elif isinstance(default, tuple) and isinstance(v, list):
                v = tuple(math.nan if x is None else x for x in v)
            kw[k] = v
        return cls(**kw)

    def headline(self) -> str:
        """One line for the CLI: the scene's name and its main numbers."""
        raise NotImplementedError
