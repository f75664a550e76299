"""What every result shares: its JSON summary (NaN as None)."""
from __future__ import annotations

import math
from dataclasses import asdict
from typing import Any


def json_summary(result: Any, bulky: str) -> dict[str, Any]:
    """The fields of a result dataclass but the bulky one, NaN as None (JSON has no NaN);
    shared by the homogeneous Result and the slab's SlabResult."""
    out = {k: v for k, v in asdict(result).items() if k != bulky}
    return {k: (None if isinstance(v, float) and math.isnan(v) else v) for k, v in out.items()}
