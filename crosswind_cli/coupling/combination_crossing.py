"""The articulated lorry crossing the bridge (thesis 6.7 for the combination, part 18): the case
packed as for the rigid lorry's crossing (:mod:`crosswind_cli.coupling.crossing`: the bridge's
modal system, the deck's wind loads from the vehicle's wind realisation, the influence factors
of Tables 6.1-6.3 over the combination's length), the combination as on the ground
(:mod:`crosswind_cli.vehicle.articulated.simulate`), and the loop of
:mod:`crosswind_cli.coupling.combination_kernel`: every wheel set's tyre forces on the modes, each
unit on the deck's surface under its own wheels and in the on-deck coefficients while its cg is
over the deck.
"""

from __future__ import annotations

import numpy as np

from ..aerodynamics.deck_influence import segment_factors, vehicle_wind_angle
from ..bridge.buffeting import BridgeRun, modes_for
from ..config.models import CaseConfig
from ..errors import ConfigError
from ..vehicle import layout as L
from ..vehicle.articulated import layout as A
from ..vehicle.articulated.simulate import prepare_combination
from ..vehicle.simulate import vehicle_run
from .combination_kernel import integrate_combination_crossing
from .crossing import CouplingError, CrossingRun, _bridge_step, _check, bridge_arrays, deck_geometry

MARGIN = 5.0
"""Deck beyond the outermost wheels that the window keeps [m] (the rigid lorry's)."""


def combination_span(ap) -> tuple[float, float, float]:
    """Where the combination's wheels lie along it at rest, from the tractor's cg (ahead
    positive) [m]: the middle of the foremost and the rearmost, the half-length of the window
    covering them all (with the tyres' radius and ``MARGIN``), and the foremost wheel's reach."""
    c = ap.coupling
    trailer_cg = c.tractor_position - c.trailer_position
    xs = [a.position for a in ap.tractor.axles] + [trailer_cg + a.position for a in ap.trailer.axles]
    radius = max(a.tyre_radius for a in (*ap.tractor.axles, *ap.trailer.axles))
    centre = 0.5 * (max(xs) + min(xs))
    return centre, 0.5 * (max(xs) - min(xs)) + radius + MARGIN, max(xs) + radius + MARGIN


def simulate_combination_crossing(case: CaseConfig, seed: int, base_dir=None, vehicle_acts_on_deck: bool = True,
                                  road_seed: int | None = None) -> CrossingRun:
    """The case's articulated lorry crossing its bridge (as
    :func:`~crosswind_cli.coupling.crossing.simulate_crossing`; the bridge's step diagonal).

    Raises
    ------
    ConfigError
        As the rigid lorry's crossing, and for ``bridge.crossing.bridge_step: dense`` (the
        combination's crossing has the diagonal step only) or a bridge whose step has no
        well-conditioned diagonal form.
    CouplingError
        If a step's vehicle-bridge iteration does not converge.
    """
    cr = case.bridge.crossing
    ap = case.vehicle.parameters
    if cr.bridge_step != "diagonal":
        raise ConfigError("bridge.crossing.bridge_step: the articulated lorry crosses on the diagonal step only (the "
                          "dense step is the rigid lorry's reference); give bridge_step: diagonal")
    centre, reach, front = combination_span(ap)
    _check(case, front)
    modes = modes_for(case, base_dir)
    deck_x = np.ascontiguousarray(modes.deck_x - modes.deck_x[0], dtype=float)
    length = float(deck_x[-1])
    p, road_z, wind, s0 = prepare_combination(case, seed, road_seed=road_seed, min_length=cr.approach_length + length)
    dt = case.simulation.time_step
    n_steps = int(round(case.end_time() / dt))
    field = None
    if wind.has_field:
        from ..vehicle.simulate import wind_field_for

        field = wind_field_for(case, seed, min_length=cr.approach_length + length)
    b = bridge_arrays(case, modes, field, cr.approach_length, case.end_time(), dt)
    r_seg, seg_len, j_min = segment_factors(vehicle_wind_angle(case.mean_wind_speed, case.vehicle.speed,
                                                               wind.direction), ap.tractor.reference_length)
    deck_geom = deck_geometry(case, length, vehicle_acts_on_deck)
    p[L.P_DECK: L.P_DECK + L.N_DECK_GEOM] = deck_geom
    influence_on = 1.0 if cr.deck_influence and vehicle_acts_on_deck else 0.0
    nodal = np.ascontiguousarray(b.loads.nodal)
    step = _bridge_step(case, b.system, dt, b.phi, deck_x, b.lu, b.piv, b.f_wind, float(b.loads.t[0]), b.wind_dt,
                        nodal, b.phi_mid, 2.0 * reach + case.vehicle.speed * dt)
    if step is None:
        raise ConfigError("bridge: the bridge's Newmark step has no well-conditioned diagonal form here, and the "
                          "articulated lorry's crossing has no dense step")
    tables, diag, band = step
    from ..bridge.modal_state import bridge_step_state

    state = bridge_step_state(tables, diag, b.system, b.q0, b.v0, b.a0, max_window=band + 1)
    out, bridge, iterations, failed, end = integrate_combination_crossing(
        s0, p, road_z, wind.field_u, wind.field_w, deck_geom, tables, state, np.ascontiguousarray(r_seg), seg_len,
        j_min, influence_on, centre, reach, n_steps, dt, cr.tolerance, cr.max_iterations)
    if failed >= 0:
        raise CouplingError(
            f"the vehicle-bridge iteration did not converge at t = {(failed + 1) * dt:.3f} s within "
            f"bridge.crossing.max_iterations = {cr.max_iterations} (tolerance {cr.tolerance:g}); the tractor was at "
            f"X = {out[failed, L.O_X]:.1f} m")
    n_sets = 2 * (int(p[A.P_N_AXLES]) - A.TRACTOR_AXLES)
    run = vehicle_run(case, seed, out, s0, end, combination=(n_sets, s0[A.N_BODY + A.B_Y]))
    run.history["vehicle_on_deck"] = out[:, L.O_ON_DECK] > 0.5
    run.history["deck_vertical_under_vehicle"] = out[:, L.O_DECK_Z].copy()
    bridge_run = BridgeRun(t=out[:, L.O_T], midspan_lateral=bridge[:, 0].copy(), midspan_vertical=bridge[:, 1].copy(),
                           midspan_torsion=bridge[:, 2].copy(), modes=modes, modal_frequencies=modes.frequencies_hz,
                           modal_damping=b.system.xi, coefficients=b.loads.coefficients)
    return CrossingRun(vehicle=run, bridge=bridge_run, iterations=iterations)
