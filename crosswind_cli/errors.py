"""The errors cw raises on purpose, one per exit code of the command line (a low module every
layer may import): bad input (2), a run that could not be completed (3), an output the file
system refuses (4)."""

from __future__ import annotations


class ConfigError(Exception):
    """Bad user input (config file, override, sweep key). The CLI exits with code 2."""


class OutputError(Exception):
    """An output that could not be written (disk full, read-only file system, no permission).
    The CLI exits with code 4; nothing partial is left at the output path, and a sweep keeps
    its journal so that ``--resume`` completes it."""


class SimulationError(RuntimeError):
    """A valid run that could not be completed (e.g. the vehicle-bridge iteration did not
    converge). The CLI exits with code 3 and writes no output."""


__all__ = ["ConfigError", "OutputError", "SimulationError"]
