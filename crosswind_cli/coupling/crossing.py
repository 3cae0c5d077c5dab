"""A vehicle crossing the bridge: the coupled road vehicle-bridge-wind run (thesis 6.2 to 6.8).

Packs the case once into arrays (the lorry as on the ground, the bridge's modal system with
its self-excited loads, the deck's wind loads from the same wind realisation as the
vehicle's, the influence factors of Tables 6.1 to 6.3) and calls the jitted loop of
:mod:`.kernel`. The road runs from the vehicle's start over the approach
(``bridge.crossing.approach_length``), the deck and beyond; off the deck it is the ground of
part 1. One wind field covers the approach and the deck.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..aerodynamics.deck_influence import segment_factors, vehicle_wind_angle
from ..bridge.buffeting import BridgeRun, deck_wind_loads, modal_loads, modal_system, modes_for
from ..cache import KeyedCache
from ..config.models import CaseConfig
from ..errors import ConfigError, SimulationError
from ..vehicle import layout as L
from ..vehicle.simulate import VehicleRun, prepare, vehicle_run
from .kernel import integrate_crossing, integrate_crossing_diagonal

BETA, GAMMA = 0.25, 0.5
"""Newmark's average acceleration, as for the bridge alone."""


@dataclass
class CrossingRun:
    """A crossing's three parts (thesis 6.8): the vehicle's run, the bridge's and the iterations.

    Attributes
    ----------
    vehicle : VehicleRun
        The vehicle's histories, verdicts and comfort, with the extra histories
        ``vehicle_on_deck`` [-] and ``deck_vertical_under_vehicle`` [m].
    bridge : BridgeRun
        The bridge's midspan histories [m, rad] at the vehicle's time steps, and its modes.
    iterations : ndarray (n_steps,) of int
        Vehicle-bridge iterations used in each time step [-].
    """

    vehicle: VehicleRun
    bridge: BridgeRun
    iterations: np.ndarray


DIAGONALS: KeyedCache = KeyedCache(4, "bridge step decompositions")
"""The eigen-decompositions of the bridge's Newmark step, per modal system and time step (a
sweep's points share them; the mean wind speed changes the self-excited terms)."""


def _diagonal(system, dt: float):
    """:func:`~crosswind_cli.bridge.modal_state.diagonalise` of ``system`` at ``dt``, cached on
    the matrices' bytes."""
    import hashlib

    from ..bridge import modal_state

    h = hashlib.sha256()
    for a in (system.Me, system.Ce, system.Ke, system.E, system.lam, np.array([dt, BETA, GAMMA])):
        a = np.ascontiguousarray(a, dtype=float)
        h.update(str(a.shape).encode())
        h.update(a.tobytes())
    return DIAGONALS.get(h.hexdigest(), lambda: modal_state.diagonalise(system, dt, BETA, GAMMA))


def _bridge_step(case: CaseConfig, system, dt, phi, deck_x, lu, piv, f_wind, t_w0, wind_dt, nodal, phi_mid, width):
    """The diagonal step's tables, decomposition and window band for the crossing, or None for
    the dense step (``bridge.crossing.bridge_step: dense``, or the decomposition is ill-conditioned)."""
    if case.bridge.crossing.bridge_step != "diagonal":
        return None
    from ..bridge import modal_state

    diag = _diagonal(system, dt)
    band = modal_state.window_band(deck_x, width)
    tables = modal_state.bridge_step_tables(diag, phi, deck_x, lu, piv, f_wind, t_w0, wind_dt, nodal, phi_mid,
                                            band=band, max_condition=modal_state.DEFAULT_MAX_CONDITION,
                                            max_check_error=modal_state.DEFAULT_MAX_CHECK_ERROR)
    if tables is None:
        return None
    return tables, diag, band


class CouplingError(SimulationError):
    """A step of the vehicle-bridge iteration did not converge."""


def lane_y(case: CaseConfig) -> float:
    """Deck-axis Y of the lane's centre.

    Parameters
    ----------
    case : CaseConfig
        A case with a ``bridge`` (``crossing.lane_offset`` [m], ``crossing.lane_side``) and
        its ``wind.from_side``.

    Returns
    -------
    float
        Y of the lane's centre from the deck axis [m]; upwind is -Y for wind from the right.

    References
    ----------
    Thesis 6.8 (the vehicle in Lane 1, upwind, Figure 6.7).
    """
    side = 1.0 if case.wind.from_side == "right" else -1.0
    sign = -side if case.bridge.crossing.lane_side == "upwind" else side
    return sign * case.bridge.crossing.lane_offset


def deck_geometry(case: CaseConfig, length: float, vehicle_acts_on_deck: bool = True) -> np.ndarray:
    """The deck's placement as a vehicle kernel reads it (``layout.D_*``): the deck ``length``
    [m] from the approach's end, the lane's centre across it, the road surface above its axis,
    the on-deck coefficients on, and whether the vehicle acts on it."""
    cr = case.bridge.crossing
    geom = np.zeros(L.N_DECK_GEOM)
    geom[L.D_ON] = 1.0 if vehicle_acts_on_deck else 0.0
    geom[L.D_X0] = cr.approach_length
    geom[L.D_LANE_Y] = lane_y(case)
    geom[L.D_SURFACE_DZ] = cr.surface_height
    geom[L.D_DECK_AERO] = 1.0
    geom[L.D_LENGTH] = length
    return geom


def _check(case: CaseConfig, reach: float) -> None:
    br = case.bridge
    if abs(br.time_step - case.simulation.time_step) > 1e-12:
        raise ConfigError(
            f"bridge.time_step ({br.time_step:g} s) must equal simulation.time_step ({case.simulation.time_step:g} s) "
            "for a crossing: the vehicle and the bridge are iterated within every step"
        )
    if case.wind.onset != 0.0 or case.wind.ramp_time != 0.0:
        raise ConfigError("wind.onset, wind.ramp_time: a crossing needs the full mean wind from t = 0 (the bridge "
                          "starts in its static equilibrium under it, and the vehicle must see the same wind); set both 0")
    if br.crossing.approach_length < reach:
        raise ConfigError(
            f"bridge.crossing.approach_length: {br.crossing.approach_length:g} m is shorter than the vehicle's "
            f"reach {reach:.1f} m; the vehicle must start on the approach road"
        )


def simulate_crossing(case: CaseConfig, seed: int, base_dir=None, vehicle_acts_on_deck: bool = True,
                      road_seed: int | None = None) -> CrossingRun:
    """The vehicle of ``case`` crossing its bridge (thesis 6.7); see the module docstring.

    ``vehicle_acts_on_deck=False`` keeps everything but the vehicle's action on the bridge
    (its tyre forces, its influence on the deck's coefficients, the deck under its tyres):
    the same bridge under the same wind with the same numerics, to isolate what the
    vehicle does to the bridge.

    Parameters
    ----------
    case : CaseConfig
        A case with a vehicle and a ``bridge``; ``bridge.time_step`` must equal
        ``simulation.time_step`` [s].
    seed : int
        Seed of the run's random streams (road and wind).
    base_dir : str or Path, optional
        Folder relative bridge-file paths are taken from (the config's folder).
    vehicle_acts_on_deck : bool
        Let the vehicle act on the bridge (see above).
    road_seed : int, optional
        Seed of the road alone; ``seed`` by default.

    Returns
    -------
    CrossingRun
        The vehicle's run, the bridge's midspan histories and the iterations per step.

    Raises
    ------
    ConfigError
        If the two time steps differ, the mean wind has an onset or a ramp, the approach is
        shorter than the vehicle's reach, the time step is beyond the vehicle's RK4
        stability limit, or the vehicle has no static equilibrium (``EquilibriumError``).
    CouplingError
        If a step's vehicle-bridge iteration does not converge within
        ``bridge.crossing.max_iterations``.

    References
    ----------
    Thesis 6.2 (equations 6.1 and 6.11), 6.4 (6.14-6.24), 6.5 (6.25-6.27), 6.6 (6.28-6.34)
    and 6.7 (the iterative scheme, RK4 for the vehicle and Newmark-beta for the bridge).
    """
    packed = pack_crossing(case, seed, base_dir, vehicle_acts_on_deck, road_seed)
    out, bridge, iterations, failed, end = packed.integrate()
    cr = case.bridge.crossing
    if failed >= 0:
        raise CouplingError(
            f"the vehicle-bridge iteration did not converge at t = {(failed + 1) * packed.dt:.3f} s within "
            f"bridge.crossing.max_iterations = {cr.max_iterations} (tolerance {cr.tolerance:g}); the vehicle was at "
            f"X = {out[failed, L.O_X]:.1f} m"
        )
    run = vehicle_run(case, seed, out, packed.s0, end)
    run.history["vehicle_on_deck"] = out[:, L.O_ON_DECK] > 0.5
    run.history["deck_vertical_under_vehicle"] = out[:, L.O_DECK_Z].copy()
    t = out[:, L.O_T]
    modes, system = packed.modes, packed.system
    bridge_run = BridgeRun(t=t, midspan_lateral=bridge[:, 0].copy(), midspan_vertical=bridge[:, 1].copy(),
                           midspan_torsion=bridge[:, 2].copy(), modes=modes,
                           modal_frequencies=modes.frequencies_hz, modal_damping=system.xi,
                           coefficients=packed.coefficients)
    return CrossingRun(vehicle=run, bridge=bridge_run, iterations=iterations)


@dataclass
class BridgeArrays:
    """The bridge's part of a coupled run, as its kernels take it (:func:`bridge_arrays`).

    Attributes
    ----------
    shapes : ndarray (n_deck, 6, N)
        Deck shapes of all six components per unit modal coordinate.
    phi : ndarray (n_deck, 4, N)
        Their uy, uz [m], rx, ry [rad] components.
    loads : DeckWindLoads
        The deck's nodal wind loads (static and buffeting) at the wind samples ``loads.t`` [s].
    wind_dt : float
        The samples' spacing [s].
    f_wind : ndarray (n_t, N)
        Their generalised forces.
    system : ModalSystem
        The modal system with its self-excited loads.
    lu, piv, al, be : ndarray
        LU factors of the effective stiffness and the lag coefficients at the time step.
    q0, v0, a0 : ndarray (N,)
        The start: the static equilibrium under the mean wind, at rest.
    phi_mid : ndarray (3, N)
        The midspan node's uy, uz, rx shapes.
    """

    shapes: np.ndarray
    phi: np.ndarray
    loads: object
    wind_dt: float
    f_wind: np.ndarray
    system: object
    lu: np.ndarray
    piv: np.ndarray
    al: np.ndarray
    be: np.ndarray
    q0: np.ndarray
    v0: np.ndarray
    a0: np.ndarray
    phi_mid: np.ndarray


def bridge_arrays(case: CaseConfig, modes, field, x_offset: float, duration: float, dt: float) -> BridgeArrays:
    """The bridge's modal system, deck loads and start for a coupled run of ``duration`` [s] at
    step ``dt`` [s], the deck's first node ``x_offset`` [m] along the wind field ``field``
    (None without turbulence).

    Raises
    ------
    ValueError
        If the wind samples are not uniform in time.

    References
    ----------
    Thesis 6.3-6.4 (the modal equations, the static, buffeting and self-excited loads) and 6.7.
    """
    shapes = np.moveaxis(modes.deck_shapes(), 0, 2)  # (n_deck, 6, N)
    phi = np.ascontiguousarray(shapes[:, [1, 2, 3, 4], :])  # uy, uz, rx, ry
    loads = deck_wind_loads(case, modes, field, x_offset, duration)
    t_w = loads.t
    wind_dt = float(t_w[1] - t_w[0])
    if not np.allclose(np.diff(t_w), wind_dt, rtol=1e-9, atol=1e-12):
        raise ValueError("the wind samples must be uniform in time")
    f_wind = np.ascontiguousarray(modal_loads(loads.nodal, shapes))
    f_static = modal_loads(loads.static, shapes)
    system = modal_system(case, modes)
    lu, piv = system.effective_stiffness_lu(dt, BETA, GAMMA)
    al, be = system.lag_coefficients(dt)
    q0 = np.linalg.solve(system.Ke, f_static)
    v0 = np.zeros_like(q0)
    a0 = np.linalg.solve(system.Me, f_wind[0] - system.Ke @ q0)
    x = modes.deck_x - modes.deck_x[0]
    mid = int(np.argmin(np.abs(x - 0.5 * float(x[-1]))))
    return BridgeArrays(shapes=shapes, phi=phi, loads=loads, wind_dt=wind_dt, f_wind=f_wind, system=system, lu=lu,
                        piv=piv, al=al, be=be, q0=q0, v0=v0, a0=a0,
                        phi_mid=np.ascontiguousarray(shapes[mid, 1:4, :]))


@dataclass
class PackedCrossing:
    """A crossing packed into the kernel's arrays (:func:`pack_crossing`); :meth:`integrate`
    runs it (as often as asked: each call starts from t = 0).

    Attributes
    ----------
    method : str
        The bridge's step used: 'diagonal' or 'dense' (``bridge.crossing.bridge_step``, or
        'dense' where the decomposition was declined).
    dt : float
        Time step [s].
    n_steps : int
        Steps of the run.
    s0 : ndarray (layout.N_STATE,)
        The vehicle's initial state.
    modes, system
        The bridge's modes and its modal system.
    coefficients : dict
        The deck's coefficients (``BridgeRun.coefficients``).
    """

    method: str
    dt: float
    n_steps: int
    s0: np.ndarray
    modes: object
    system: object
    coefficients: dict
    _args: tuple
    _fresh_state: object = None

    def integrate(self):
        """Run the kernel: ``(out, bridge, iterations, failed_step, end)`` as
        :func:`~.kernel.integrate_crossing`."""
        if self.method == "diagonal":
            head, tail = self._args
            return integrate_crossing_diagonal(*head, self._fresh_state(), *tail)
        return integrate_crossing(*self._args)


def pack_crossing(case: CaseConfig, seed: int, base_dir=None, vehicle_acts_on_deck: bool = True,
                  road_seed: int | None = None) -> PackedCrossing:
    """The arrays of :func:`simulate_crossing`'s kernel, packed once (same parameters).

    Returns
    -------
    PackedCrossing
        The kernel and its arguments.

    Raises
    ------
    ConfigError
        As :func:`simulate_crossing`.
    """
    br = case.bridge
    cr = br.crossing
    vp = case.vehicle.parameters
    reach = max(vp.cg_to_front_axle, vp.cg_to_rear_axle) + vp.tyre_radius + 5.0
    _check(case, reach)
    modes = modes_for(case, base_dir)
    x_nodes = modes.deck_x
    deck_x = np.ascontiguousarray(x_nodes - x_nodes[0], dtype=float)
    length = float(deck_x[-1])
    p, road_z, road_geom, wind, s0 = prepare(case, seed, min_length=cr.approach_length + length, road_seed=road_seed)
    dt = case.simulation.time_step
    n_steps = int(round(case.end_time() / dt))

    field = None
    if wind.has_field:
        from ..vehicle.simulate import wind_field_for

        field = wind_field_for(case, seed, min_length=cr.approach_length + length)
    b = bridge_arrays(case, modes, field, cr.approach_length, case.end_time(), dt)
    phi, f_wind, system, lu, piv, al, be = b.phi, b.f_wind, b.system, b.lu, b.piv, b.al, b.be
    q0, v0, a0, loads, t_w, wind_dt = b.q0, b.v0, b.a0, b.loads, b.loads.t, b.wind_dt

    r_seg, seg_len, j_min = segment_factors(vehicle_wind_angle(case.mean_wind_speed, case.vehicle.speed,
                                                               wind.direction), vp.reference_length)

    phi_mid = b.phi_mid
    deck_geom = deck_geometry(case, length, vehicle_acts_on_deck)
    p[L.P_DECK : L.P_DECK + L.N_DECK_GEOM] = deck_geom

    influence_on = 1.0 if cr.deck_influence and vehicle_acts_on_deck else 0.0
    nodal = np.ascontiguousarray(loads.nodal)
    r_seg = np.ascontiguousarray(r_seg)
    step = _bridge_step(case, system, dt, phi, deck_x, lu, piv, f_wind, float(t_w[0]), wind_dt, nodal, phi_mid,
                        2.0 * reach + case.vehicle.speed * dt)
    common = dict(dt=dt, n_steps=n_steps, s0=s0, modes=modes, system=system, coefficients=loads.coefficients)
    if step is not None:
        tables, diag, band = step
        from ..bridge.modal_state import bridge_step_state

        head = (s0, p, road_z, wind.field_u, wind.field_w, deck_geom, tables)
        tail = (r_seg, seg_len, j_min, influence_on, reach, n_steps, dt, cr.tolerance, cr.max_iterations)
        return PackedCrossing(method="diagonal", _args=(head, tail), **common,
                              _fresh_state=lambda: bridge_step_state(tables, diag, system, q0, v0, a0,
                                                                     max_window=band + 1))
    return PackedCrossing(method="dense", **common, _args=(
        s0, p, road_z, wind.field_u, wind.field_w, deck_geom,
        deck_x, phi, np.ascontiguousarray(system.Me), np.ascontiguousarray(system.Ce), lu, piv, system.E, al, be,
        q0, v0, a0, f_wind, nodal, float(t_w[0]), wind_dt, r_seg, seg_len, j_min, influence_on,
        phi_mid, reach, n_steps, dt, BETA, GAMMA, cr.tolerance, cr.max_iterations))


def deck_entry_times(case: CaseConfig, length: float) -> dict[str, float]:
    """When the cg enters the deck, reaches midspan and leaves it at the case's speed.

    Parameters
    ----------
    case : CaseConfig
        A case with a vehicle (speed [m/s]) and a ``bridge`` (approach length [m]).
    length : float
        Length of the deck [m].

    Returns
    -------
    dict of str to float
        'enter', 'midspan' and 'leave' [s] from the start of the run.

    References
    ----------
    Thesis 6.8 (on the deck at 16.668 s, midspan at 57.947 s, off at 99.227 s at 60 km/h).
    """
    a = case.bridge.crossing.approach_length
    v = case.vehicle.speed
    return {"enter": a / v, "midspan": (a + 0.5 * length) / v, "leave": (a + length) / v}


__all__ = ["BridgeArrays", "CouplingError", "CrossingRun", "PackedCrossing", "bridge_arrays", "deck_entry_times",
           "deck_geometry", "lane_y", "pack_crossing",
           "simulate_crossing"]
