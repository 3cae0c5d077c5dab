"""Wind input of a run (thesis 4.3): steady crosswind, sudden gust and turbulent fields.

The sharp-edged gust of the safety assessment (thesis 4.6.1), the turbulence spectra and the
spectral representation of the fluctuating wind (4.3.1, equations 4.29 to 4.35).
"""

from .inputs import WindInput, build_wind_input

__all__ = ["WindInput", "build_wind_input"]
