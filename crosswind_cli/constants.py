"""Constants every layer of cw shares: physical constants (SI units) and the names of the
accident criteria (thesis 2.4.1 and 4.7.2), defined once here."""

from __future__ import annotations

import math

GRAVITY = 9.81
"""Gravitational acceleration g [m/s^2]; the thesis's value (Table 4.2 loads, 6.3 dead loads)."""

CRITERIA: tuple[str, ...] = ("overturning", "axle_overturning", "wheel_unloading", "course_deviation", "rotation")
"""The accident criteria, in the order results list them: overturning (|LTR_v| >= 1, 4.54),
axle overturning (|LTR_f| or |LTR_r| >= 1, 4.53), wheel unloading (a wheel's load falls to
the threshold), course deviation (lateral displacement beyond its limit) and rotation (yaw
beyond its limit); the thresholds are ``assessment.thresholds``."""

COMBINATION_CRITERIA: tuple[str, ...] = ("jackknife",)
"""Criteria only an articulated lorry can fail (part 18): jack-knife, its articulation angle past
the limit (docs/articulated.md, "Criteria"). Searched when a sweep names it; a rigid vehicle
never fails it."""

JACKKNIFE_ANGLE = math.radians(30.0)
"""|Articulation angle| beyond which an articulated lorry's run in a crosswind counts as
jack-knifing [rad]: in lane keeping at speed the angle stays under a degree or two; 30 deg is far
past anything a driver recovers from at speed (docs/articulated.md, "Criteria")."""

__all__ = ["COMBINATION_CRITERIA", "CRITERIA", "GRAVITY", "JACKKNIFE_ANGLE"]
