"""cw: crosswind safety and ride comfort of road vehicles on ground and long-span bridges.

Implements the system of the PhD thesis "Crosswind effects on road vehicles moving on
ground and long-span bridges" (2014): the advanced lorry model of chapter 4, road
roughness, crosswind gusts, quasi-steady aerodynamics, the cable-stayed bridge of chapters
5 and 6, the tower's shielding of chapter 8, and the safety and ride-comfort assessments.

The way in from Python is :class:`crosswind_cli.case.Case` (``from crosswind_cli import
Case``, loaded on first use so that ``import crosswind_cli`` stays light); docs/api.md.
"""

from .numba_cache import choose_cache_dir
from .version import __version__

choose_cache_dir()  # a read-only install with no writable home still caches its kernels


def __getattr__(name: str):
    if name == "Case":
        from .case import Case

        return Case
    raise AttributeError(f"module 'crosswind_cli' has no attribute {name!r}")


__all__ = ["Case", "__version__"]
