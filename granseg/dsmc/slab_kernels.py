"""Specialized kernels of the slab geometry (templates/slab.py.j2).

Like the homogeneous kernels (granseg.dsmc.kernels, whose renderer, RNG and collision
fragments and on-disk cache this shares), a slab scene renders a module that holds only
the operators it names: no thermostat code without the thermostat, no gravity half steps
without a field, no intruder loops without intruders, walls or a periodic z.
"""
from __future__ import annotations

from dataclasses import dataclass
from types import ModuleType

from . import slab_layout
from .kernels import _environment, _import

_BY_SPEC: dict["SlabSpec", ModuleType] = {}


@dataclass(frozen=True)
class SlabSpec:
    """The switches of the slab template; equal specs share one compiled kernel."""

    d: int
    thermostat: bool
    intruders: bool
    gravity: bool
    walls: bool
    #: spatial Enskog collisions (dense gas: phi > 0 with effects.dense); otherwise the
    #: dilute (Boltzmann) collisions within a cell
    enskog: bool = False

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
        return ops

    @property
    def key(self) -> str:
        return f"slab_d{self.d}_" + "_".join(self.operators)


def render(spec: SlabSpec) -> str:
    """The slab kernel module's source for this spec."""
    return _environment().get_template("slab.py.j2").render(
        key=spec.key, operators=spec.operators, **spec.__dict__,
        **slab_layout.template_names(spec.d))


def load(spec: SlabSpec) -> ModuleType:
    """Render, cache and import the slab kernel for spec (once per process)."""
    if spec not in _BY_SPEC:
        _BY_SPEC[spec] = _import(render(spec))
    return _BY_SPEC[spec]
