"""Which operators a homogeneous scene calls for: the switches of its kernel template."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

from ..scene import Scene
from .layout import template_context


@dataclass(frozen=True)
class KernelSpec:
    """The switches of the homogeneous template; equal specs share one compiled kernel."""

    template: ClassVar[str] = "kernel.py.j2"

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

    def layouts(self) -> dict[str, Any]:
        """The slot layouts under the template's letters."""
        return template_context(self.d, self.recollisions)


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
