"""Safety assessment of a run (thesis 4.6.1): LTR indices, accident criteria and verdicts."""

from ..constants import CRITERIA
from .safety import SafetyMetrics, assess_safety, load_transfer_ratios

__all__ = ["CRITERIA", "SafetyMetrics", "assess_safety", "load_transfer_ratios"]
