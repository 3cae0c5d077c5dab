"""The analyses behind the thesis reproduction studies, one module per chapter, registered
by name (``registry.ANALYSES``): chapter 4 (the lorry on the ground), chapter 6 (the
bridge and the crossing), chapter 8 (the towers), the verdict studies of part 7 and the
vehicle types and the traffic of issue 16, a site's warning table beside operating rules (part 17),
the articulated lorry beside the rigid one (part 18)."""

from . import (  # noqa: F401  (registers the analyses)
    admittance,
    articulated,
    chapter4,
    chapter6,
    chapter8,
    drivers,
    site,
    traffic,
    vehicle_types,
    verdicts,
)
from .registry import ANALYSES, Analysis, analysis

__all__ = ["ANALYSES", "Analysis", "analysis"]
