"""The one layout idiom of the DSMC's arrays: named slots along one axis.

Each wing names the slots of its arrays with a Layout (granseg.dsmc.homogeneous.layout,
granseg.dsmc.slab.layout); the kernel templates read the indices from there (rendered as
literal integers), the Python side reads them by name, and so do the tests.
"""
from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Layout:
    """Names of the slots along one axis of an array; a field may span several slots.

    ``layout.name`` is the index of a one-slot field and the ``range`` of a wider one
    (so ``layout.v[1]`` is the y component), ``layout.cols(name)`` a slice for NumPy.
    """

    fields: tuple[tuple[str, int], ...]

    def _start(self, name: str) -> tuple[int, int]:
        start = 0
        for n, width in self.fields:
            if n == name:
                return start, width
            start += width
        raise AttributeError(f"no slot {name!r}; slots: {[n for n, _ in self.fields]}")

    def __getattr__(self, name: str) -> "int | range":
        if name.startswith("__"):
            raise AttributeError(name)
        start, width = self._start(name)
        return start if width == 1 else range(start, start + width)

    def cols(self, name: str) -> slice:
        """The slice of field ``name`` (for array[:, layout.cols("v")])."""
        start, width = self._start(name)
        return slice(start, start + width)

    @property
    def width(self) -> int:
        """Number of slots (the length of the axis)."""
        return sum(w for _, w in self.fields)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.fields)


def scalars(*names: str) -> Layout:
    """A layout of one-slot fields."""
    return Layout(tuple((n, 1) for n in names))
