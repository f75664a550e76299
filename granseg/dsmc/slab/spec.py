"""Which operators a slab scene calls for: the switches of its kernel template (slab.py.j2).

A slab scene renders a module that holds only the operators it names: no thermostat code
without the thermostat, no gravity half steps without a field, no intruder loops without
intruders, walls or a periodic z, spatial Enskog collisions only when dense, the gas's
static force only when named.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

from ..scene import Scene
from .layout import template_names
from .sections import enskog_sampler, gas_force as gas_force_amplitude


@dataclass(frozen=True)
class SlabSpec:
    """The switches of the slab template; equal specs share one compiled kernel."""

    template: ClassVar[str] = "slab.py.j2"

    d: int
    thermostat: bool
    intruders: bool
    gravity: bool
    walls: bool
    #: spatial Enskog collisions (dense gas: phi > 0 with effects.dense); otherwise the
    #: dilute (Boltzmann) collisions within a cell
    enskog: bool = False
    #: a static force F0 sin(2 pi z/L) on the gas only ([gas_force] sine != 0)
    gas_force: bool = False
    #: the Enskog collisions by chunks of cells with a stream each, in parallel (the chunked
    #: sampler, sections.enskog_sampler); False: one stream, one sweep (the serial sampler)
    chunked: bool = False

    @property
    def operators(self) -> list[str]:
        ops = ["cell_sort", "gas_gas_collisions", "free_flight"]
        if self.walls:
            ops += ["diffuse_walls", "energy_flux_tally"]
        else:
            ops.append("periodic_z")
        if self.thermostat:
            ops.append("local_thermostat_kicks")
        if self.intruders:
            ops.append("intruder_gas_collisions")
        if self.gravity:
            ops.append("gravity")
        if self.enskog:
            ops.append("enskog_spatial_collisions")
        if self.gas_force:
            ops.append("gas_sine_force")
        if self.chunked:
            ops.append("chunked_cells")
        return ops

    @property
    def key(self) -> str:
        return f"slab_d{self.d}_" + "_".join(self.operators)

    def layouts(self) -> dict[str, Any]:
        """The slot layouts under the template's letters."""
        return template_names(self.d)


def spec_for(scene: Scene) -> SlabSpec:
    """Which operators the slab scene calls for."""
    sy, ef, ob, b = scene.system(), scene["effects"], scene["observables"], scene["budget"]
    return SlabSpec(
        d=int(sy["d"]),
        thermostat=bool(ef["thermostat"] and sy["alpha"] < 1.0),
        intruders=bool(ob["gamma"] and b["intruders"] > 0),
        gravity=bool(scene["field"]["g"] > 0),
        walls=scene.geometry == "slab",
        enskog=scene.dense,
        gas_force=gas_force_amplitude(scene.spec) != 0.0,
        chunked=scene.dense and enskog_sampler(scene.spec) == "chunked",
    )
