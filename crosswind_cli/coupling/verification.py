"""Independent references for the vehicle-bridge coupling of thesis 6.6-6.7 (used by the
tests and by ``studies/vbi_verification.yaml``).

* :func:`simply_supported_beam_file`: a simply supported spine beam in the FE-file format
  (docs/bridges.md), pinned-roller with torsion held at both ends.
* :func:`sprung_mass_partitioned`: a sprung mass crossing it by cw's partitioned scheme
  (:mod:`.sprung_mass`) on the FE beam's vertical modes.
* :func:`sprung_mass_monolithic`: the same system on the beam's exact sine modes,
  phi_r = sqrt(2 / (m L)) sin(r pi x / L), as one ODE solved by scipy (DOP853, rtol 1e-10).
* :func:`moving_force_midspan`: Fryba's (1972) closed-form series for a constant force
  crossing an undamped simply supported beam, at midspan.

The default beam and vehicle are Yang and Yau's (1997) example: L = 25 m, E = 2.87 GPa,
I = 2.9 m^4, m = 2303 kg/m; m_v = 5750 kg, k_v = 1595 kN/m, at 100 km/h.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import scipy.linalg
import yaml
from scipy.integrate import solve_ivp

from ..constants import GRAVITY
from .sprung_mass import cross_sprung_mass


@dataclass(frozen=True)
class Beam:
    """A simply supported Euler-Bernoulli beam (SI units); defaults of Yang and Yau (1997).

    Attributes
    ----------
    length : float
        Span L [m].
    elastic_modulus : float
        Young's modulus E [Pa].
    inertia : float
        Second moment of area for vertical bending I [m^4].
    mass_per_length : float
        Mass per metre m [kg/m].
    """

    length: float = 25.0  # [m]
    elastic_modulus: float = 2.87e9  # [Pa]
    inertia: float = 2.9  # vertical bending [m^4]
    mass_per_length: float = 2303.0  # [kg/m]

    @property
    def EI(self) -> float:
        """Bending stiffness E I [N m^2]."""
        return self.elastic_modulus * self.inertia

    def omega(self, r):
        """Circular frequency of vertical mode r, (r pi / L)^2 sqrt(E I / m).

        Parameters
        ----------
        r : int or array_like of int
            Mode number(s), 1-based.

        Returns
        -------
        float or ndarray
            Circular frequency [rad/s].
        """
        return (np.asarray(r) * np.pi / self.length) ** 2 * math.sqrt(self.EI / self.mass_per_length)


def simply_supported_beam_file(folder, beam: Beam = Beam(), n_elements: int = 50, name: str = "beam.yaml") -> Path:
    """Write the beam as an FE file (lateral, torsional and axial modes well above the vertical).

    A spine of ``n_elements`` beams at Z = 10 m, pinned at X = 0 (ux, uy, uz, rx held) and on
    a roller at X = L (uy, uz, rx held); lateral inertia 40 I, torsion constant 5 I, polar
    mass moment 4 m [kg m^2/m], deck width 10 m.

    Parameters
    ----------
    folder : str or Path
        Folder to write into.
    beam : Beam
        The beam.
    n_elements : int
        Number of beam elements.
    name : str
        File name.

    Returns
    -------
    Path
        The file written (format of docs/bridges.md).
    """
    x = np.linspace(0.0, beam.length, n_elements + 1)
    E, Iy, rho = beam.elastic_modulus, beam.inertia, beam.mass_per_length
    doc = {
        "deck_width": 10.0,
        "nodes": [[float(v), 0.0, 10.0] for v in x],
        "beam_sections": [{"E": E, "G": E / 2.6, "A": 1.0, "Iy": Iy, "Iz": 40.0 * Iy, "J": 5.0 * Iy,
                           "rho_A": rho, "rho_J": rho * 4.0}],
        "beams": [[k, k + 1, 0, 0.0, 1.0, 0.0] for k in range(n_elements)],
        "supports": [[0, 1, 1, 1, 1, 0, 0], [n_elements, 0, 1, 1, 1, 0, 0]],
        "deck_nodes": list(range(n_elements + 1)),
    }
    path = Path(folder) / name
    path.write_text(yaml.safe_dump(doc))
    return path


def vertical_modes(path, n_vertical: int, n_modes: int = 20):
    """The first vertical modes of an FE-file bridge.

    Parameters
    ----------
    path : str or Path
        FE file (e.g. from :func:`simply_supported_beam_file`).
    n_vertical : int
        Vertical modes wanted.
    n_modes : int
        Modes solved, among which the vertical ones are picked (by :func:`~crosswind_cli.bridge.modes.classify`).

    Returns
    -------
    x : ndarray (n_deck,)
        Deck nodes' positions from the first [m].
    shapes : ndarray (n_deck, 4, n_vertical)
        Mass-normalised shapes uy, uz [m], rx, ry [rad] per unit modal coordinate.
    omega : ndarray (n_vertical,)
        Circular frequencies [rad/s].
    """
    from ..bridge.modes import bridge_modes
    from ..config.bridge import BridgeConfig

    cfg = BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(path)}, "n_modes": n_modes,
                                       "damping": {"ratio_i": 0.0, "ratio_j": 0.0}})
    modes = bridge_modes(cfg)
    keep = [k for k, t in enumerate(modes.types) if t == "vertical"][:n_vertical]
    shapes = np.moveaxis(modes.deck_shapes(), 0, 2)[:, [1, 2, 3, 4], :][:, :, keep]
    return modes.deck_x - modes.deck_x[0], np.ascontiguousarray(shapes), 2 * np.pi * modes.frequencies_hz[keep]


def sprung_mass_partitioned(path, n_vertical, mass, stiffness, damping, speed, dt, tol=1e-10, max_iter=50):
    """A sprung mass crossing an FE-file beam by cw's partitioned scheme, undamped bridge.

    The mass starts over the first deck node and the run ends when it reaches the last.

    Parameters
    ----------
    path : str or Path
        FE file of the beam.
    n_vertical : int
        Vertical modes used.
    mass, stiffness, damping : float
        m_v [kg], k_v [N/m], c_v [N s/m].
    speed : float
        v [m/s].
    dt : float
        Time step [s].
    tol, max_iter : float, int
        Relative convergence tolerance [-] and iteration limit of each step.

    Returns
    -------
    t : ndarray
        Times [s].
    midspan : ndarray
        Midspan deflection [m], up positive.
    vehicle : ndarray (n, 3)
        z [m], z' [m/s], z'' [m/s^2] of the mass.
    iterations : ndarray
        Iterations per step [-].

    Raises
    ------
    RuntimeError
        If a step does not converge.

    References
    ----------
    Thesis 6.7 (partitioned iteration).
    """
    x, phi, omega = vertical_modes(path, n_vertical)
    n = len(omega)
    Me, Ce, Ke = np.eye(n), np.zeros((n, n)), np.diag(omega**2)
    lu, piv = scipy.linalg.lu_factor(Ke + Me / (0.25 * dt * dt))
    n_steps = int(round(x[-1] / speed / dt))
    q, veh, its, failed = cross_sprung_mass(x, phi, Me, Ce, lu, piv.astype(np.int64), float(mass), float(stiffness),
                                            float(damping), float(speed), 0.0, n_steps, float(dt), float(tol),
                                            int(max_iter))
    if failed >= 0:
        raise RuntimeError(f"the sprung-mass iteration did not converge at step {failed}")
    mid = int(np.argmin(np.abs(x - 0.5 * x[-1])))
    return np.arange(n_steps + 1) * dt, q @ phi[mid, 1, :], veh, its


def sprung_mass_monolithic(beam: Beam, n_vertical, mass, stiffness, damping, speed, t_end, n_out=2001):
    """The monolithic reference: the sprung mass on the beam's exact sine modes, one ODE.

    Beam modes phi_r = sqrt(2 / (m L)) sin(r pi x / L), undamped, with the mass's contact
    force on them, integrated by DOP853 (rtol 1e-10) from rest.

    Parameters
    ----------
    beam : Beam
        The beam.
    n_vertical : int
        Modes used.
    mass, stiffness, damping : float
        m_v [kg], k_v [N/m], c_v [N s/m].
    speed : float
        v [m/s].
    t_end : float
        End of the run [s].
    n_out : int
        Output times, evenly spaced over [0, t_end].

    Returns
    -------
    t : ndarray
        Times [s].
    midspan : ndarray
        Midspan deflection [m], up positive.
    z : ndarray
        Displacement of the mass from its static position [m], up positive.
    z_acc : ndarray
        Its acceleration [m/s^2].

    References
    ----------
    Biggs, J. M. (1964). *Introduction to Structural Dynamics*; Yang and Yau (1997).
    """
    r = np.arange(1, n_vertical + 1)
    omega = beam.omega(r)
    amp = math.sqrt(2.0 / (beam.mass_per_length * beam.length))
    L = beam.length

    def rhs(t, y):
        q, qd, z, zd = y[:n_vertical], y[n_vertical:2 * n_vertical], y[-2], y[-1]
        xv = speed * t
        ph = amp * np.sin(r * np.pi * xv / L)
        dph = amp * r * np.pi / L * np.cos(r * np.pi * xv / L)
        w = ph @ q
        wd = ph @ qd + speed * (dph @ q)
        f = stiffness * (w - z) + damping * (wd - zd)
        qdd = -omega**2 * q - (mass * GRAVITY + f) * ph
        return np.concatenate([qd, qdd, [zd, f / mass]])

    t = np.linspace(0.0, t_end, n_out)
    sol = solve_ivp(rhs, (0.0, t_end), np.zeros(2 * n_vertical + 2), t_eval=t, method="DOP853", rtol=1e-10,
                    atol=1e-14)
    mid = amp * np.sin(r * np.pi / 2.0)
    acc = np.array([rhs(tt, yy)[-1] for tt, yy in zip(sol.t, sol.y.T, strict=True)])
    return sol.t, mid @ sol.y[:n_vertical], sol.y[-2], acc


def moving_force_midspan(beam: Beam, force, speed, t, modes=(1, 3, 5)):
    """Fryba's series for a constant force crossing an undamped simply supported beam.

    w(L/2, t) = -sum_r 2 P L^3 / (pi^4 E I r^4 (1 - S_r^2)) (sin(r pi v t / L) - S_r sin(w_r t))
    sin(r pi / 2), S_r = r pi v / (L w_r).

    Parameters
    ----------
    beam : Beam
        The beam.
    force : float
        Downward force P [N].
    speed : float
        v [m/s].
    t : array_like
        Times while the force is on the beam [s], from its entry.
    modes : sequence of int
        Mode numbers summed (the even ones vanish at midspan).

    Returns
    -------
    ndarray
        Midspan deflection [m], up positive.

    References
    ----------
    Fryba, L. (1972). *Vibration of Solids and Structures under Moving Loads*. Noordhoff.
    """
    t = np.asarray(t, dtype=float)
    w = np.zeros_like(t)
    L = beam.length
    for r in modes:
        om = float(beam.omega(r))
        S = r * np.pi * speed / (L * om)
        w += (-2 * force * L**3 / (np.pi**4 * beam.EI * r**4) / (1 - S**2)
              * (np.sin(r * np.pi * speed * t / L) - S * np.sin(om * t)) * np.sin(r * np.pi / 2))
    return w
