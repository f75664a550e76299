"""The periodic-box check shared by the dilute and the Enskog slab tests: a slab scene
without walls must reproduce the homogeneous DSMC's gamma and collision frequencies."""
from __future__ import annotations

import math


def assert_box_matches_homogeneous(box, hom, gamma_rel_err: float) -> None:
    """gamma within 3.5 combined sigma (the box's own error below gamma_rel_err of gamma),
    both collision frequencies within 1 %."""
    assert abs(box.gamma - hom.gamma) < 3.5 * math.hypot(box.gamma_err, hom.gamma_err)
    assert box.gamma_err < gamma_rel_err * box.gamma
    assert abs(box.nu_coll_gas / hom.nu_coll_gas - 1) < 0.01
    assert abs(box.nu_coll_intruder / hom.nu_coll_intruder - 1) < 0.01
