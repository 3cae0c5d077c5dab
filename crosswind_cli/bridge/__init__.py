"""The long-span bridge (thesis 2.3.1, 6.3, 6.4, 6.7): time integration by Newmark-beta, Rayleigh
damping, and the finite-element core (beam and bar elements, assembly with supports and rigid
links, eigen-solution). The cable-stayed bridge generator builds on the FE core."""

from .assembly import (
    BarSection,
    BeamSection,
    DofMap,
    FEModel,
    assemble,
    assemble_global,
    solve_modes,
)
from .damping import rayleigh_coefficients
from .elements import (
    bar_mass_global,
    bar_stiffness_global,
    beam_local_axes,
    beam_mass_local,
    beam_stiffness_local,
    beam_transformation,
    ernst_modulus,
    geometric_stiffness_bar,
)
from .newmark import newmark

__all__ = [
    "BarSection",
    "BeamSection",
    "DofMap",
    "FEModel",
    "assemble",
    "assemble_global",
    "bar_mass_global",
    "bar_stiffness_global",
    "beam_local_axes",
    "beam_mass_local",
    "beam_stiffness_local",
    "beam_transformation",
    "ernst_modulus",
    "geometric_stiffness_bar",
    "newmark",
    "rayleigh_coefficients",
    "solve_modes",
]
