"""Natural frequencies of the lorry from a numerical linearisation of the kernel about its
static equilibrium (thesis 4.7.3.1 quotes 1.94 Hz vertical and 2.54 Hz roll).

The Jacobian of the kernel's right-hand side is taken by central differences about the
equilibrium at the forward speed (driver off: the delay makes the driver loop infinite-
dimensional). Its complex eigenvalues give damped natural frequencies; each mode is named
by the body coordinate that dominates its (scaled) eigenvector.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..config.models import CaseConfig
from . import layout as L
from .simulate import prepare
from .stability import state_jacobian

BODY_COORDS = {
    "lateral": L.S_Y,
    "vertical": L.S_Z,
    "roll": L.S_ROLL,
    "pitch": L.S_PITCH,
    "yaw": L.S_YAW,
}


@dataclass(frozen=True)
class Mode:
    """An oscillatory mode of the linearised lorry (thesis 4.7.3.1).

    Attributes
    ----------
    frequency_hz : float
        Damped natural frequency Im(lambda) / 2 pi [Hz].
    undamped_hz : float
        |lambda| / 2 pi [Hz].
    damping_ratio : float
        -Re(lambda) / |lambda| [-].
    dominant : str
        The body coordinate ('lateral', 'vertical', 'roll', 'pitch', 'yaw') or 'wheel' with
        the largest scaled amplitude.
    participation : dict of str to float
        Each coordinate's share of the scaled amplitudes [-], summing to 1.
    """

    frequency_hz: float  # damped natural frequency [Hz]
    undamped_hz: float  # |lambda| / 2 pi [Hz]
    damping_ratio: float  # [-]
    dominant: str  # body coordinate or 'wheel'
    participation: dict[str, float]


def jacobian(case: CaseConfig, eps: float = 1e-7) -> tuple[np.ndarray, np.ndarray]:
    """Central-difference Jacobian of the state derivative at the static equilibrium.

    Parameters
    ----------
    case : CaseConfig
        The case (the vehicle, its speed, road and wind; its ``seed`` for the road).
    eps : float
        Relative perturbation of each state [-].

    Returns
    -------
    J : ndarray (layout.N_STATE, layout.N_STATE)
        d(ds/dt)/ds with the driver off [SI units of each state per unit state].
    s0 : ndarray (layout.N_STATE,)
        The equilibrium state linearised about.

    Raises
    ------
    ConfigError
        If the case cannot be prepared (no equilibrium, time step beyond the RK4 limit).
    """
    p, road_z, road_geom, wind, s0 = prepare(case, case.seed)
    return state_jacobian(p, road_z, road_geom, wind, s0, eps), s0


def natural_modes(case: CaseConfig) -> list[Mode]:
    """Oscillatory modes of the linearised lorry, lowest frequency first.

    The eigenvalues of the Jacobian (the road position X left out) with a positive
    imaginary part; angles are scaled by the half track (roll) and the mean axle distance
    (pitch, yaw) to compare with displacements when naming the dominant coordinate.

    Parameters
    ----------
    case : CaseConfig
        The case.

    Returns
    -------
    list of Mode
        The modes, by damped frequency.

    References
    ----------
    Thesis 4.7.3.1 (natural frequencies of the lorry, 1.94 Hz vertical and 2.54 Hz roll).
    """
    J, _ = jacobian(case)
    # the position along the road is not a dynamic coordinate
    keep = [i for i in range(L.N_STATE) if i != L.S_X]
    A = J[np.ix_(keep, keep)]
    vals, vecs = np.linalg.eig(A)
    vp = case.vehicle.parameters
    # scale angles by a typical lever arm so that they compare with displacements
    scale = np.ones(L.N_STATE)
    scale[L.S_ROLL] = vp.half_track
    scale[L.S_PITCH] = 0.5 * (vp.cg_to_front_axle + vp.cg_to_rear_axle)
    scale[L.S_YAW] = 0.5 * (vp.cg_to_front_axle + vp.cg_to_rear_axle)
    modes = []
    for k, lam in enumerate(vals):
        if lam.imag <= 1e-6:
            continue
        full = np.zeros(L.N_STATE, dtype=complex)
        full[keep] = vecs[:, k]
        amp = {name: abs(full[idx]) * scale[idx] for name, idx in BODY_COORDS.items()}
        wheel = max(abs(full[L.s_wheel(i, c)]) for i in range(4) for c in (0, 1))
        amp_all = dict(amp, wheel=wheel)
        total = sum(amp_all.values()) or 1.0
        part = {k2: v / total for k2, v in amp_all.items()}
        dominant = max(amp_all, key=amp_all.get)
        modes.append(
            Mode(
                frequency_hz=lam.imag / (2 * np.pi),
                undamped_hz=abs(lam) / (2 * np.pi),
                damping_ratio=-lam.real / abs(lam),
                dominant=dominant,
                participation=part,
            )
        )
    modes.sort(key=lambda m: m.frequency_hz)
    return modes


def eigenvalues(case: CaseConfig) -> np.ndarray:
    """Eigenvalues of the linearised lorry (road position X left out).

    Parameters
    ----------
    case : CaseConfig
        The case.

    Returns
    -------
    ndarray of complex
        Eigenvalues lambda [1/s] of the Jacobian at the static equilibrium, driver off.
    """
    J, _ = jacobian(case)
    keep = [i for i in range(L.N_STATE) if i != L.S_X]
    return np.linalg.eigvals(J[np.ix_(keep, keep)])
