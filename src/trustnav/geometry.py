"""Points on the floor plan and the distance the paper uses (Euclidean)."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True, slots=True)
class Point:
    x: float
    y: float

    def distance_to(self, other: Point) -> float:
        return math.hypot(self.x - other.x, self.y - other.y)

    @classmethod
    def parse(cls, text: str) -> Point:
        """Parse ``"X,Y"`` (as typed on the command line); raises ValueError with a clear message."""
        parts = [p.strip() for p in text.split(",")]
        if len(parts) != 2:
            raise ValueError(f"expected X,Y (two numbers separated by a comma), got {text!r}")
        try:
            x, y = float(parts[0]), float(parts[1])
        except ValueError:
            raise ValueError(f"expected X,Y with numbers, got {text!r}") from None
        if not (math.isfinite(x) and math.isfinite(y)):
            raise ValueError(f"X,Y must be finite numbers, got {text!r}")
        return cls(x, y)


ORIGIN = Point(0.0, 0.0)
