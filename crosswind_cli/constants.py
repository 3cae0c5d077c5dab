"""Physical constants every model of cw shares (SI units)."""

from __future__ import annotations

GRAVITY = 9.81
"""Gravitational acceleration g [m/s^2]; the thesis's value (Table 4.2 loads, 6.3 dead loads)."""

__all__ = ["GRAVITY"]
