"""The long-span bridge (thesis 2.3.1, 6.3, 6.4, 6.7): time integration by Newmark-beta, Rayleigh
damping, and the finite-element core (beam and bar elements, assembly with supports and rigid
links, eigen-solution). The cable-stayed bridge generator builds on the FE core."""

from .newmark import newmark  # imported here: the submodule of the same name would shadow it

# the other names load on first use (``from crosswind_cli.bridge import FEModel``), so that
# importing a submodule (the deck surface the vehicle kernel uses) does not load the FE core
# and scipy.linalg
_SUBMODULE = {
    "BarSection": "assembly",
    "BeamSection": "assembly",
    "DofMap": "assembly",
    "FEModel": "assembly",
    "assemble": "assembly",
    "assemble_global": "assembly",
    "bar_mass_global": "elements",
    "bar_stiffness_global": "elements",
    "beam_local_axes": "elements",
    "beam_mass_local": "elements",
    "beam_stiffness_local": "elements",
    "beam_transformation": "elements",
    "ernst_modulus": "elements",
    "geometric_stiffness_bar": "elements",
    "rayleigh_coefficients": "damping",
    "solve_modes": "assembly",
}


def __getattr__(name: str):
    module = _SUBMODULE.get(name)
    if module is None:
        raise AttributeError(f"module 'crosswind_cli.bridge' has no attribute {name!r}")
    import importlib

    return getattr(importlib.import_module(f".{module}", __name__), name)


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
