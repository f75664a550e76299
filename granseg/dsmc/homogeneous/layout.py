"""Named state of the homogeneous DSMC: every slot of the particle rows and of the small arrays.

The kernel template reads the indices from here (they are rendered into the kernel as
literal integers), the Python side reads them by name, and so do the tests. Adding a slot
is one edit here; nothing else counts positions.

    gas row       v (d components), clock [, id, last: only with the recollision tally]
    intruder row  v (d), r (d), clock, bridge
    p             the run's constants (time step, thermostat, candidate rates, collision rule)
    carry         per group: what one kernel call hands to the next (NTC remainders,
                  majorants, tallies); shape (groups, CARRY.width)
    counts        per group: integer tallies (candidates, collisions, majorant
                  exceedances, repeated collisions); shape (groups, COUNTS.width)
    rng           per group one xoshiro256** state, then one per regrouping chunk:
                  shape (groups + chunks, 4) (granseg.dsmc.homogeneous.setup.regroup_chunks)
    gb            the gas groups' row boundaries (their sizes change at every regrouping)

``clock`` is the step up to which a row's lazy thermostat kicks (and, for intruders,
streaming) are realized, stored as float64 (exact below 2^53); ``bridge`` is an intruder's
pending variance of the position noise not yet drawn (docs/DSMC.md, "Thermostat").
"""
from __future__ import annotations

from ..layout import Layout, scalars


def gas_row(d: int, tagged: bool = False) -> Layout:
    """A gas particle: velocity and kick clock (32 B for d = 3); ``tagged`` adds its
    identity and that of its last collision partner (the recollision tally)."""
    return Layout((("v", d), ("clock", 1)) + ((("id", 1), ("last", 1)) if tagged else ()))


def intruder_row(d: int) -> Layout:
    """An intruder: velocity, position, clock, pending bridge variance (one 64 B cache
    line for d = 3)."""
    return Layout((("v", d), ("r", d), ("clock", 1), ("bridge", 1)))


#: Constants of a run: dt, s2 = xi^2 dt (kick variance per step and component), cgg / cig
#: (gas-gas / intruder-gas candidates per step per unit majorant and per gas particle /
#: intruder of the group, without chi), the
#: restitution coefficients, mu = m/(m + m0), and the contact values chi, chi0.
PARAMS = scalars("dt", "s2", "cgg", "cig", "alpha", "alpha0", "mu", "chi", "chi0")


#: Carried between kernel calls: NTC remainders, majorants |g|_max, energy lost (gas-gas).
CARRY = scalars("rem_gg", "rem_ig", "gmax", "gmax0", "eloss")


#: Integer tallies: candidates and collisions of both kinds, majorant exceedances, and
#: gas-gas collisions of a pair whose previous collisions were with each other.
COUNTS = scalars("cand_gg", "coll_gg", "cand_ig", "coll_ig", "exceed_gg", "exceed_ig",
                  "recoll_gg")


def template_context(d: int, tagged: bool = False) -> dict[str, Layout]:
    """The layouts under the names the kernel template uses."""
    return {"G": gas_row(d, tagged), "I": intruder_row(d), "P": PARAMS, "C": CARRY,
            "N": COUNTS}
