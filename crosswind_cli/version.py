"""The version of cw (results files, study notes and journals carry it)."""

__version__ = "0.1.0"
