"""Verification of the vehicle-bridge coupling (thesis 6.6, 6.7) against independent results.

* A sprung mass crossing a simply supported beam (the case of Yang and Yau 1997: L = 25 m,
  EI = 2.87e9 x 2.9 N m^2, m = 2303 kg/m, m_v = 5750 kg, k_v = 1595 kN/m, 100 km/h) by cw's
  partitioned iteration on the FE beam's modes, against the monolithic ODE of the same
  system on the beam's exact sine modes solved by scipy to 1e-10.
* The moving-force limit (a very soft suspension): the midspan deflection against the
  closed-form series of Fryba (1972).
* The lorry creeping over a simply supported beam: the midspan deflection with the lorry's
  cg at midspan against the static beam formula for its two measured axle loads.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml
from scipy.integrate import solve_ivp

from crosswind_cli.bridge.modes import bridge_modes
from crosswind_cli.config.bridge import BridgeConfig
from crosswind_cli.coupling.kernel import shape_values
from crosswind_cli.coupling.sprung_mass import GRAVITY, cross_sprung_mass
from crosswind_cli.vehicle.kernel import deck_surface

L_BEAM = 25.0
E_MOD = 2.87e9
I_VERT = 2.9
M_BAR = 2303.0


def beam_file(tmp_path, length=L_BEAM, n_el=50, E=E_MOD, Iy=I_VERT, rho_A=M_BAR, name="beam.yaml"):
    """A simply supported spine beam along X (pinned-roller, torsion held at both ends)."""
    x = np.linspace(0.0, length, n_el + 1)
    doc = {
        "deck_width": 10.0,
        "nodes": [[float(v), 0.0, 10.0] for v in x],
        "beam_sections": [{"E": E, "G": E / 2.6, "A": 1.0, "Iy": Iy, "Iz": 40.0 * Iy, "J": 5.0 * Iy,
                           "rho_A": rho_A, "rho_J": rho_A * 4.0}],
        "beams": [[k, k + 1, 0, 0.0, 1.0, 0.0] for k in range(n_el)],
        "supports": [[0, 1, 1, 1, 1, 0, 0], [n_el, 0, 1, 1, 1, 0, 0]],
        "deck_nodes": list(range(n_el + 1)),
    }
    path = tmp_path / name
    path.write_text(yaml.safe_dump(doc))
    return path


def vertical_modes(path, n_vertical):
    cfg = BridgeConfig.model_validate({"model": {"kind": "fe_file", "path": str(path)}, "n_modes": 20,
                                       "damping": {"ratio_i": 0.0, "ratio_j": 0.0}})
    modes = bridge_modes(cfg)
    keep = [k for k, t in enumerate(modes.types) if t == "vertical"][:n_vertical]
    shapes = np.moveaxis(modes.deck_shapes(), 0, 2)[:, [1, 2, 3, 4], :][:, :, keep]
    return modes.deck_x - modes.deck_x[0], np.ascontiguousarray(shapes), 2 * np.pi * modes.frequencies_hz[keep]


def partitioned(path, n_vertical, mass, k, c, speed, dt, tol=1e-10):
    x, phi, omega = vertical_modes(path, n_vertical)
    n = len(omega)
    Me, Ce, Ke = np.eye(n), np.zeros((n, n)), np.diag(omega**2)
    import scipy.linalg

    keff = Ke + Me / (0.25 * dt * dt)
    lu, piv = scipy.linalg.lu_factor(keff)
    n_steps = int(round(x[-1] / speed / dt))
    q, veh, its, failed = cross_sprung_mass(x, phi, Me, Ce, lu, piv.astype(np.int64), mass, k, c, speed, 0.0,
                                            n_steps, dt, tol, 50)
    assert failed == -1
    mid = int(np.argmin(np.abs(x - 0.5 * x[-1])))
    return np.arange(n_steps + 1) * dt, q @ phi[mid, 1, :], veh, its


def monolithic(n_vertical, mass, k, c, speed, t_end):
    """The same system on the exact modes sqrt(2 / (m L)) sin(r pi x / L), one ODE."""
    r = np.arange(1, n_vertical + 1)
    omega = (r * np.pi / L_BEAM) ** 2 * math.sqrt(E_MOD * I_VERT / M_BAR)
    amp = math.sqrt(2.0 / (M_BAR * L_BEAM))

    def rhs(t, y):
        q, qd, z, zd = y[:n_vertical], y[n_vertical:2 * n_vertical], y[-2], y[-1]
        xv = speed * t
        ph = amp * np.sin(r * np.pi * xv / L_BEAM)
        dph = amp * r * np.pi / L_BEAM * np.cos(r * np.pi * xv / L_BEAM)
        w = ph @ q
        wd = ph @ qd + speed * (dph @ q)
        f = k * (w - z) + c * (wd - zd)
        qdd = -omega**2 * q - (mass * GRAVITY + f) * ph
        return np.concatenate([qd, qdd, [zd, f / mass]])

    t = np.linspace(0.0, t_end, 2001)
    sol = solve_ivp(rhs, (0.0, t_end), np.zeros(2 * n_vertical + 2), t_eval=t, method="DOP853", rtol=1e-10,
                    atol=1e-14)
    mid = amp * np.sin(r * np.pi / 2.0)
    acc = np.array([rhs(tt, yy)[-1] for tt, yy in zip(sol.t, sol.y.T, strict=True)])
    return sol.t, mid @ sol.y[:n_vertical], sol.y[-2], acc


def test_shape_values_are_work_consistent_with_deck_surface(tmp_path):
    x, phi, _ = vertical_modes(beam_file(tmp_path, n_el=10), 3)
    from crosswind_cli.coupling.kernel import deck_window

    rng = np.random.default_rng(3)
    q = rng.normal(size=phi.shape[2])
    wx = np.empty(len(x))
    win = np.empty((len(x), 8))
    deck_window(x, phi, q, q * 0.0, 0, len(x), wx, win)
    buf = np.empty((2, phi.shape[2]))
    for xd in (0.3, 7.9, 12.5, 24.99):
        found, zb, _, _, _, _ = deck_surface(wx, win, xd, 1.5, 0.4)
        shape_values(x, phi, xd, 1.5, 0.4, buf)
        assert found
        assert zb == pytest.approx(buf[1] @ q, rel=1e-12, abs=1e-15)
    # between nodes the Hermite interpolation follows the exact first sine mode closely
    amp = math.sqrt(2.0 / (M_BAR * L_BEAM))
    for xd in (3.1, 9.7, 16.2):
        shape_values(x, phi, xd, 0.0, 0.0, buf)
        assert abs(buf[1, 0]) == pytest.approx(amp * math.sin(math.pi * xd / L_BEAM), rel=2e-3)


@pytest.mark.parametrize("damping", [0.0, 2.0e4])
def test_sprung_mass_matches_the_monolithic_solution(tmp_path, damping):
    """Yang and Yau (1997)'s sprung mass at 100 km/h; max midspan deflection (2.41 mm) within
    0.1 % and the mass's peak acceleration within 0.2 % of the monolithic ODE, histories within
    0.1 % (deflection) and 0.2 % (mass displacement) of their peaks (seen: about 3e-5)."""
    speed = 100.0 / 3.6
    args = (5750.0, 1595e3, damping, speed)
    t_p, w_p, veh, its = partitioned(beam_file(tmp_path), 3, *args, dt=2e-4)
    t_m, w_m, z_m, acc_m = monolithic(3, *args, t_end=t_p[-1])
    assert np.max(np.abs(w_p)) == pytest.approx(np.max(np.abs(w_m)), rel=1e-3)
    assert np.max(np.abs(veh[:, 2])) == pytest.approx(np.max(np.abs(acc_m)), rel=2e-3)
    w_on = np.interp(t_m, t_p, w_p)
    assert np.max(np.abs(w_on - w_m)) < 1e-3 * np.max(np.abs(w_m))
    z_on = np.interp(t_m, t_p, veh[:, 0])
    assert np.max(np.abs(z_on - z_m)) < 2e-3 * np.max(np.abs(z_m))
    assert its.max() >= 2  # a tight tolerance needs the iteration, and it converges


def test_moving_force_limit_matches_fryba(tmp_path):
    """A soft suspension carries a constant force m_v g: Fryba's series for the midspan."""
    speed = 100.0 / 3.6
    mass = 5750.0
    t_p, w_p, _, _ = partitioned(beam_file(tmp_path), 5, mass, 50.0, 0.0, speed, dt=2e-4)
    P = mass * GRAVITY
    EI = E_MOD * I_VERT
    w_ref = np.zeros_like(t_p)
    for r in (1, 3, 5):  # even modes vanish at midspan
        om = (r * np.pi / L_BEAM) ** 2 * math.sqrt(EI / M_BAR)
        S = r * np.pi * speed / (L_BEAM * om)
        w_ref += (-2 * P * L_BEAM**3 / (np.pi**4 * EI * r**4) / (1 - S**2)
                  * (np.sin(r * np.pi * speed * t_p / L_BEAM) - S * np.sin(om * t_p)) * np.sin(r * np.pi / 2))
    assert np.max(np.abs(w_p)) == pytest.approx(np.max(np.abs(w_ref)), rel=0.01)
    assert np.max(np.abs(w_p - w_ref)) < 0.015 * np.max(np.abs(w_ref))


def lorry_on_beam(tmp_path, **crossing):
    from crosswind_cli.config.models import CaseConfig

    path = beam_file(tmp_path, length=40.0, n_el=20, E=2.06e11, Iy=0.5, rho_A=1.0e4, name="beam40.yaml")
    return CaseConfig.model_validate({
        "vehicle": {"speed": 2.0},
        "wind": {"mean_speed": 0.0, "gust": None},
        "road": {"kind": "smooth"},
        "assessment": {"window": "all"},
        "simulation": {"distance": 40.0},
        "bridge": {"model": {"kind": "fe_file", "path": str(path)}, "n_modes": 30,
                   "crossing": {"approach_length": 15.0, "lane_offset": 0.0, **crossing}},
    })


def test_creeping_lorry_deflects_the_beam_as_its_static_axle_loads(tmp_path):
    """At 2 m/s over a 40 m simply supported beam (f1 = 3.2 Hz) the midspan deflection with
    the cg at midspan equals the static beam formula for the two axle loads within 1 %."""
    from crosswind_cli.vehicle.simulate import simulate

    case = lorry_on_beam(tmp_path)
    r = simulate(case)
    h = r.history
    span, EI = 40.0, 2.06e11 * 0.5
    xc = h["body_X"] - 15.0
    k = int(np.argmin(np.abs(xc - 0.5 * span)))
    vp = case.vehicle.parameters
    fz = h["wheel_Fz"][k]
    loads = [(fz[0] + fz[2], xc[k] + vp.cg_to_front_axle), (fz[1] + fz[3], xc[k] - vp.cg_to_rear_axle)]
    x = 0.5 * span
    ref = 0.0
    for P, a in loads:
        b = span - max(a, span - a)  # the load's distance from the nearer support's far side
        ref -= P * b * x * (span**2 - b**2 - x**2) / (6 * span * EI)
    assert r.bridge.midspan_vertical[k] == pytest.approx(ref, rel=0.01)
    assert h["deck_vertical_under_vehicle"][k] == pytest.approx(r.bridge.midspan_vertical[k], rel=0.02)
    assert h["vehicle_on_deck"][k] and not h["vehicle_on_deck"][0]
    assert abs(r.bridge.midspan_vertical[0]) < 1e-12  # nothing on the beam yet, no wind
    assert r.iterations.max() >= 1


def test_iteration_tolerance_and_loud_failure(tmp_path):
    from crosswind_cli.coupling.crossing import CouplingError
    from crosswind_cli.vehicle.simulate import simulate

    loose = simulate(lorry_on_beam(tmp_path, tolerance=1e-4))
    tight = simulate(lorry_on_beam(tmp_path, tolerance=1e-13, max_iterations=50))
    assert tight.iterations.max() > loose.iterations.max()
    scale = np.max(np.abs(tight.bridge.midspan_vertical))
    assert np.max(np.abs(tight.bridge.midspan_vertical - loose.bridge.midspan_vertical)) < 1e-3 * scale
    with pytest.raises(CouplingError, match="did not converge at t = .*max_iterations = 1"):
        simulate(lorry_on_beam(tmp_path, tolerance=1e-15, max_iterations=1))
