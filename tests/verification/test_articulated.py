"""The articulated lorry's kernel against closed forms (docs/articulated.md, "Verification"):
statics against the lever rule, the steady turn and the lane change against the linear
single-track model of the combination, the static rollover threshold against the hand
estimate from tracks, cg heights and roll stiffnesses, the compliant king pin's stiffness
without effect on them."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from crosswind_cli.config.models import CaseConfig
from crosswind_cli.constants import GRAVITY
from crosswind_cli.vehicle import layout as L
from crosswind_cli.vehicle.articulated import layout as A
from crosswind_cli.vehicle.articulated.kernel import integrate_combination
from crosswind_cli.vehicle.articulated.model import (
    articulated_preset,
    pack_combination,
    static_equilibrium,
    unit_static_loads,
)
from crosswind_cli.vehicle.articulated.single_track import LinearCombination
from crosswind_cli.vehicle.model import pack_parameters
from crosswind_cli.wind.inputs import build_wind_input

DT = 0.002


def still_air(speed: float) -> tuple[np.ndarray, object]:
    """The lorry layout's shared block for a level road in still air at ``speed`` [m/s], driver
    off, and the (empty) wind."""
    case = CaseConfig.model_validate({"vehicle": {"speed": speed}, "driver": {"enabled": False},
                                      "wind": {"mean_speed": 0.0, "gust": None}, "assessment": {"window": [0.0, 1.0]}})
    wind = build_wind_input(case.wind, None, 0.0)
    p = pack_parameters(case, wind)
    p[L.P_ROAD: L.P_ROAD + L.N_ROAD_GEOM] = (0.0, 1000.0, -50.0, 100.0)
    return p, wind


def combination(name: str, speed: float, steer=None, **changes) -> tuple:
    """Packed parameters, a level road and the equilibrium of preset ``name`` at ``speed``,
    with an open-loop steer ``(kind, amplitude, start, duration)``; ``changes`` replace the
    coupling's entries (``joint_stiffness=...``) or every axle's friction (``mu=...``)."""
    ap, sets = articulated_preset(name)
    if "mu" in changes:
        mu = changes.pop("mu")
        ap = ap.model_copy(update={u: getattr(ap, u).model_copy(update={"axles": [
            a.model_copy(update={"tyre_friction_coefficient": mu}) for a in getattr(ap, u).axles]})
            for u in ("tractor", "trailer")})
    if changes:
        ap = ap.model_copy(update={"coupling": ap.coupling.model_copy(update=changes)})
    shared, wind = still_air(speed)
    p = pack_combination(ap, sets, shared)
    p[L.P_LATERAL_LIMIT] = 1e9  # the test manoeuvres turn: no lane to leave
    if steer is not None:
        p[A.P_STEER_INPUT: A.P_STEER_INPUT + 4] = steer
    road = np.zeros((2, 2))
    s0 = static_equilibrium(p, road, wind.field_u, wind.field_w)
    return ap, p, road, wind, s0


def run(p, road, wind, s0, seconds: float):
    return integrate_combination(s0, p, road, wind.field_u, wind.field_w, int(round(seconds / DT)), DT)


@pytest.mark.parametrize("name", ["articulated_laden", "articulated_empty"])
def test_axle_loads_at_rest_are_the_lever_rules(name):
    """On a level road at 5 m/s the tyres carry the lever rule's loads (the bodies' weights
    split between the tractor's axles, the king pin and the trailer's group, plus the wheel
    sets' weights) to 1.5 %, and the king pin the trailer's share. Each trailer axle springs on
    its own (no load-sharing valve): the tractor's tyres, carrying more, sink more than the
    trailer's, so the trailer rests pitched nose down (1.5 mrad empty), which moves load onto
    its front axle (by up to 12 % of an axle's, the empty trailer's) and its group's resultant
    forward (1.1 % of the group's load)."""
    ap, p, road, wind, s0 = combination(name, 5.0)
    out, _, end = run(p, road, wind, s0, 1.0)
    assert end == L.END_COMPLETED
    king_pin, front, rear, trailer = unit_static_loads(ap)
    fz = out[-1, L.O_FZ: L.O_FZ + 4]
    fz2 = out[-1, A.OA_FZ2: A.OA_FZ2 + 2 * len(ap.trailer.axles)].reshape(-1, 2).sum(axis=1)
    wheels = [2 * a.wheel_mass * GRAVITY for a in ap.tractor.axles + ap.trailer.axles]
    np.testing.assert_allclose([fz[0] + fz[2], fz[1] + fz[3], fz2.sum()],
                               [front + wheels[0], rear + wheels[1], sum(trailer) + sum(wheels[2:])], rtol=0.015)
    np.testing.assert_allclose(fz2, np.array(trailer) + wheels[2:], rtol=0.12)
    assert out[-1, A.OA_HITCH_F + 2] == pytest.approx(king_pin, rel=0.03)


@pytest.mark.parametrize("name", ["articulated_laden", "articulated_empty"])
def test_steady_turn_matches_the_linear_single_track_model(name):
    """A steady turn at 80 km/h and a small lateral acceleration (about 0.5 m/s^2): the yaw
    rate within 4 % and the articulation angle within 10 % of the linear single-track model's
    (the kernel's tyres also lean with their axles, whose normal force then pushes outward, and
    its suspensions yield laterally: the light empty trailer's slip angles feel it most)."""
    u = 80 / 3.6
    ap = articulated_preset(name)[0]
    lin = LinearCombination.of(ap)
    delta = 0.5 / lin.steady_turn(u, 1.0)["lateral_acceleration"]
    ap, p, road, wind, s0 = combination(name, u, steer=(A.STEER_RAMP, delta, 0.5, 2.0))
    out, _, end = run(p, road, wind, s0, 14.0)
    assert end == L.END_COMPLETED
    tail = out[-500:]
    yaw_rate = np.polyfit(tail[:, L.O_T], np.unwrap(tail[:, L.O_YAW]), 1)[0]
    gamma = float(np.mean(tail[:, A.OA_ARTICULATION]))
    ref = lin.steady_turn(u, delta)
    assert yaw_rate == pytest.approx(ref["yaw_rate"], rel=0.04)
    assert gamma == pytest.approx(ref["articulation"], rel=0.10)


def lateral_acceleration(out, col):
    """The earth-frame lateral acceleration [m/s^2] of a recorded lateral velocity (central
    differences)."""
    return np.gradient(out[:, col], DT)


def linear_lane_change(lin: LinearCombination, u: float, amplitude: float, period: float, seconds: float):
    """The linear model's tractor and trailer lateral accelerations (inertial: v' + u r) and
    yaw rates in the single lane change (one sine period of the road-wheel angle)."""
    M, K, B = lin.matrices(u)
    Minv = np.linalg.inv(M)

    def delta(t):
        return amplitude * math.sin(2 * math.pi * t / period) if 0.0 <= t < period else 0.0

    sol = solve_ivp(lambda t, x: Minv @ (K @ x + B * delta(t)), (0.0, seconds), np.zeros(4), max_step=0.005,
                    dense_output=True, rtol=1e-8, atol=1e-10)
    t = np.arange(0.0, seconds, 0.005)
    x = sol.sol(t)
    dx = np.array([Minv @ (K @ x[:, i] + B * delta(ti)) for i, ti in enumerate(t)]).T
    v1, r1, g, gd = x
    a1 = dx[0] + u * r1
    v2d = dx[0] - (lin.c + lin.e) * dx[1] + u * gd + lin.e * dx[3]
    a2 = v2d + u * (r1 - gd)
    return t, a1, a2, r1, r1 - gd


def stiffened(p: np.ndarray) -> None:
    """The kernel made as rigid as the linear model in place: no aerodynamic loads, lateral and
    vertical suspensions and tyres thirty times stiffer (hardly any roll or lateral give; the
    light wheel sets' frequencies still inside RK4's range at 2 ms)."""
    p[L.P_RHO] = 0.0
    for a in range(int(p[A.P_N_AXLES])):
        ab = A.P_AXLE + a * A.N_AXLE
        for key, factor in ((A.A_KUY, 30.0), (A.A_CUY, 5.0), (A.A_KUZ, 30.0), (A.A_KLZ, 30.0)):
            p[ab + key] *= factor


def lane_change(name: str, amplitude: float, rigid: bool = False) -> tuple[float, float, float]:
    """The kernel's single lane change at 88 km/h: the tractor's peak lateral acceleration
    [m/s^2], the yaw-rate and the lateral-acceleration amplifications (trailer over tractor)."""
    ap, p, road, wind, s0 = combination(name, 88 / 3.6, steer=(A.STEER_SINE, amplitude, 0.5, 2.5))
    if rigid:
        stiffened(p)
        s0 = static_equilibrium(p, road, wind.field_u, wind.field_w)
    out, _, end = run(p, road, wind, s0, 8.5)
    assert end == L.END_COMPLETED
    a1 = lateral_acceleration(out, L.O_VY_EARTH)
    a2 = lateral_acceleration(out, A.OA_VY2_EARTH)
    r1 = np.gradient(np.unwrap(out[:, L.O_YAW]), DT)
    r2 = np.gradient(np.unwrap(out[:, A.OA_YAW2]), DT)
    return np.max(np.abs(a1)), np.max(np.abs(r2)) / np.max(np.abs(r1)), np.max(np.abs(a2)) / np.max(np.abs(a1))


@pytest.mark.parametrize("name", ["articulated_laden", "articulated_empty"])
def test_single_lane_change_against_the_linear_model_and_published_values(name):
    """The single lane change at 88 km/h: one period of a 0.4 Hz sine of the road-wheel angle,
    the tractor's peak lateral acceleration 0.15 g (ISO 14791's single lane change; the
    Australian PBS test at 0.4 Hz). The kernel made as rigid as the linear model (no roll, no
    lateral give, no aerodynamics) amplifies the trailer's yaw rate and lateral acceleration
    as the linear single-track model does, within 5 %; as it is, its roll and its suspensions'
    lateral give raise both (the laden combination's lateral acceleration from 0.95 to 1.23),
    and the laden rearward amplification lies within the published 1.0 (FHWA 2000:
    "semitrailer combinations have an RA equal to 1.0") to 1.24 ("typical tractor-semitrailer
    combinations", FHWA's Western Uniformity Scenario Analysis), here to 1.3
    (docs/research/articulated_verification_sources.md)."""
    u = 88 / 3.6
    lin = LinearCombination.of(articulated_preset(name)[0])
    _, a1, a2, r1, r2 = linear_lane_change(lin, u, 1.0, 2.5, 8.0)
    amplitude = 0.15 * GRAVITY / np.max(np.abs(a1))
    peak, yaw_rigid, acc_rigid = lane_change(name, amplitude, rigid=True)
    assert peak == pytest.approx(0.15 * GRAVITY, rel=0.05)
    assert yaw_rigid == pytest.approx(np.max(np.abs(r2)) / np.max(np.abs(r1)), rel=0.05)
    assert acc_rigid == pytest.approx(np.max(np.abs(a2)) / np.max(np.abs(a1)), rel=0.05)
    peak, yaw, ra = lane_change(name, amplitude)
    assert peak == pytest.approx(0.15 * GRAVITY, rel=0.10)
    assert yaw > yaw_rigid and ra > acc_rigid
    if name == "articulated_laden":
        assert 1.0 <= ra <= 1.3


def rollover_estimate(ap) -> float:
    """Hand estimate of the static rollover threshold [g]: the combination as one roll-coupled
    body (the fifth wheel's roll stiffness ties the units), its sprung mass rolling on the
    suspensions' and tyres' roll stiffnesses in series, the inner wheels lifting when the
    overturning moment of the lateral acceleration and of the cg's shifts (the roll's and the
    lateral suspensions' give) takes the whole weight's half track:
    a_y / g = (T/2) / (h + m_s g h_s^2 / (K - m_s g h_s) + m_s g / sum k_y)."""
    units = (ap.tractor, ap.trailer)
    axles = [a for u in units for a in u.axles]
    m_s = sum(u.body_mass for u in units)
    h_s = sum(u.body_mass * u.cg_height for u in units) / m_s
    m_us = sum(2 * a.wheel_mass for a in axles)
    h = (m_s * h_s + m_us * axles[0].tyre_radius) / (m_s + m_us)
    k_susp = sum(2 * a.suspension_vertical_stiffness * a.half_track ** 2 for a in axles)
    k_tyre = sum(2 * a.tyres * a.tyre_vertical_stiffness * a.half_track ** 2 for a in axles)
    k = 1.0 / (1.0 / k_susp + 1.0 / k_tyre)
    half = sum(a.half_track for a in axles) / len(axles)
    shift = m_s * GRAVITY * h_s ** 2 / (k - m_s * GRAVITY * h_s) * m_s / (m_s + m_us)
    # the lateral suspensions' give moves the sprung mass outward by m_s a_y / sum k_y
    give = m_s * GRAVITY / sum(2 * a.suspension_lateral_stiffness for a in axles) * m_s / (m_s + m_us)
    return half / (h + shift + give), half / h


def test_static_rollover_threshold_of_the_laden_combination():
    """A slowly tightening turn at 60 km/h (a steer ramp over 60 s, friction 1.0 so that the
    tyres hold): the lateral acceleration when the first wheel set lifts off lies below the
    rigid bound T / 2h, within 15 % of the one-body hand estimate (which spreads the trailer's
    high, stiffly sprung mass and the tractor's low, softly sprung one over one roll axis: the
    trailer, higher, lifts first, 10 % below it), with the trailer's inner wheels first, and
    within the published laden values (0.2 g, TRRL LR 788's nine laden articulated vehicles,
    to 0.4 g; 0.35 g the PBS level) (docs/research/articulated_verification_sources.md)."""
    u = 60 / 3.6
    ap = articulated_preset("articulated_laden")[0]
    estimate, rigid = rollover_estimate(ap)
    ap, p, road, wind, s0 = combination("articulated_laden", u, steer=(A.STEER_RAMP, 0.12, 0.5, 60.0), mu=1.0)
    out, _, end = run(p, road, wind, s0, 60.0)
    fz = np.concatenate([out[:, L.O_FZ: L.O_FZ + 4], out[:, A.OA_FZ2: A.OA_FZ2 + 6]], axis=1)
    lifted = np.flatnonzero((fz <= 0.0).any(axis=1))
    assert lifted.size, "no wheel lifted off"
    i = int(lifted[0])
    ay = np.convolve(lateral_acceleration(out, L.O_VY_EARTH), np.ones(51) / 51, mode="same")
    srt = abs(ay[i - 30]) / GRAVITY
    first = int(np.flatnonzero(fz[i] <= 0.0)[0])
    assert first >= 4, "the trailer's wheels lift first"
    assert srt < rigid
    assert srt == pytest.approx(estimate, rel=0.15)
    assert 0.2 <= srt <= 0.4


def test_the_compliant_king_pins_stiffness_does_not_change_the_answers():
    """Four times the joint's stiffness (and twice its damping, the same damping ratio) changes
    the lane change's peak lateral accelerations by less than 1 %: the joint stands in for the
    constraint."""
    u = 88 / 3.6
    results = []
    for k, c in ((5.0e7, 3.6e5), (2.0e8, 7.2e5)):
        _, p, road, wind, s0 = combination("articulated_laden", u, steer=(A.STEER_SINE, 0.01, 0.5, 2.5),
                                           joint_stiffness=k, joint_damping=c)
        out, _, end = run(p, road, wind, s0, 6.0)
        assert end == L.END_COMPLETED
        results.append([np.max(np.abs(lateral_acceleration(out, col))) for col in (L.O_VY_EARTH, A.OA_VY2_EARTH)])
    np.testing.assert_allclose(results[0], results[1], rtol=0.01)


def test_the_combinations_own_preview_driver_holds_it_where_the_lorrys_gains_lose_it():
    """The driver borrowed from another vehicle is no evidence about this one: on a Class B
    road in plane at 100 km/h in still air, the thesis's driver (4.52, its gains the rigid
    lorry's) weaves the laden combination over within 20 s; the preview driver designed on the
    combination's own steering response keeps both units within 0.1 m of the lane for 30 s."""
    from crosswind_cli import Case

    def run(driver, name):
        return Case.from_dict({"vehicle": {"source": name}, "road": {"kind": "plane"}, "driver": driver,
                               "wind": {"gust": None}, "assessment": {"window": "all"},
                               "simulation": {"duration": 30.0}}).simulate()

    thesis = run({"enabled": True}, "articulated_laden")
    assert thesis.end in (L.END_ROLLED_OVER, L.END_LEFT_ROAD, A.END_JACKKNIFED)
    assert thesis.out[-1, L.O_T] < 20.0
    for name in ("articulated_laden", "articulated_empty"):
        run_ = run({"enabled": True, "model": "preview"}, name)
        m = run_.metrics
        assert run_.end == L.END_COMPLETED and run_.status == "ok"
        assert m.max_lateral < 0.1 and m.max_lateral_trailer < 0.1
        assert not m.jackknife and m.max_abs_articulation < math.radians(1.0)


@pytest.mark.parametrize("name", ["articulated_laden", "articulated_empty"])
def test_the_drivers_steering_response_is_the_combinations(name):
    """The response the preview driver is designed on (the kernel's Jacobian at the straight
    course): at a low frequency its gain is the steady lateral acceleration per road-wheel
    angle of the linear single-track model of the combination, within 8 % (the kernel's
    compliances), and its phase lags."""
    from crosswind_cli.vehicle.articulated.driver import CombinationResponse

    u = 80 / 3.6
    ap, p, road, wind, s0 = combination(name, u)
    h = CombinationResponse(p, s0)(0.05)
    ref = LinearCombination.of(ap).steady_turn(u, 1.0)["lateral_acceleration"]
    assert abs(h) == pytest.approx(ref, rel=0.08)
    assert math.atan2(h.imag, h.real) < 0.0


def combination_on_beam(tmp_path, source="articulated_laden", **crossing):
    """A case of the combination creeping (2 m/s, driver off, still air, smooth road) over a
    40 m simply supported beam (f1 = 3.2 Hz)."""
    from crosswind_cli.coupling.verification import Beam, simply_supported_beam_file

    path = simply_supported_beam_file(tmp_path, beam=Beam(40.0, 2.06e11, 0.5, 1.0e4), n_elements=20,
                                      name="beam40.yaml")
    return CaseConfig.model_validate({
        "vehicle": {"source": source, "speed": 2.0}, "driver": {"enabled": False},
        "wind": {"mean_speed": 0.0, "gust": None}, "road": {"kind": "smooth"}, "assessment": {"window": "all"},
        "simulation": {"distance": 45.0, "time_step": 0.002},
        "bridge": {"model": {"kind": "fe_file", "path": str(path)}, "n_modes": 30, "time_step": 0.002,
                   "crossing": {"approach_length": 15.0, "lane_offset": 0.0, **crossing}},
    })


def test_creeping_combination_deflects_the_beam_as_its_static_wheel_loads(tmp_path):
    """Crossing the bridge, every wheel set of both units loads the modes: at 2 m/s over a 40 m
    simply supported beam the midspan deflection equals the static beam formula for the ten
    wheel sets' recorded loads at their recorded places within 1.5 % (the rigid lorry's test
    in test_vehicle_bridge_interaction.py, for the combination), and the deck carries the
    combination's whole weight once all its wheels are on it."""
    from crosswind_cli.coupling.combination_crossing import combination_span
    from crosswind_cli.simulation import simulate

    case = combination_on_beam(tmp_path)
    r = simulate(case)
    h = r.history
    span, EI, x0 = 40.0, 2.06e11 * 0.5, 15.0
    centre = combination_span(case.vehicle.parameters)[0]
    k = int(np.argmin(np.abs(h["body_X"] + centre - x0 - 0.5 * span)))
    fz = np.concatenate([h["wheel_Fz"][k], h["trailer_wheel_Fz"][k]])
    xw = np.concatenate([r.out[k, L.O_XW: L.O_XW + 4], r.out[k, A.OA_XW2: A.OA_XW2 + 6]]) - x0
    assert np.all((xw > 0.0) & (xw < span))  # every wheel on the beam
    x = 0.5 * span
    ref = 0.0
    for P, a in zip(fz, xw, strict=True):
        b = span - max(a, span - a)
        ref -= P * b * x * (span**2 - b**2 - x**2) / (6 * span * EI)
    assert r.bridge.midspan_vertical[k] == pytest.approx(ref, rel=0.015)
    ap = case.vehicle.parameters
    mass = sum(u.body_mass + 2 * sum(a.wheel_mass for a in u.axles) for u in (ap.tractor, ap.trailer))
    deck_fz = np.concatenate([r.out[k, L.O_DECK_FZ: L.O_DECK_FZ + 4], r.out[k, A.OA_DECK_FZ2: A.OA_DECK_FZ2 + 6]])
    assert -deck_fz.sum() == pytest.approx(mass * GRAVITY, rel=0.005)
    assert abs(r.bridge.midspan_vertical[0]) < 1e-12  # nothing on the beam yet


def test_crossing_refuses_the_dense_step(tmp_path):
    from crosswind_cli.errors import ConfigError
    from crosswind_cli.simulation import simulate

    with pytest.raises(ConfigError, match="bridge.crossing.bridge_step"):
        simulate(combination_on_beam(tmp_path, bridge_step="dense"))
