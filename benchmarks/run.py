"""`make bench`: speed figures of cw (a benchmark, not a test).

Prints:
* microseconds per RK4 step of the vehicle kernel (warm, 100 000 steps), of the minimal lorry
  (``benchmarks/minimal_lorry.py``, the floor) in the same process and their ratio, the
  interpreted kernel's, and the reference counts left in the compiled step;
* first-run compile time of the kernels (empty numba cache) and warm start-up of `cw`;
* warm wall time of `cw sweep configs/ground.yaml` (the Figure 4.30 study; and its speed-up from
  one to two jobs, the whole command, paired) and of the demo
  (`cw sweep configs/tower.yaml`) on all cores;
* the bridge: modal Newmark per step, 100 s of buffeting, the full FE system per step and
  OpenSeesPy's transient analysis of the exported model per step (where it installs);
* the coupled crossing: the kernel's microseconds per step at 10, 50, 100 and 200 modes with the
  diagonal and the dense bridge step, one full crossing at 60 km/h and the Figure 6.36 sweep;
* HPC: the speed-up from 1 to 2 jobs on a 100-point sweep and 1000 tower-passage
  realisations by the practical method;
* a site's warning table (part 17): the example site's points and wall time, the table from the
  sweep file, one shard with 1 and 2 processes and the 64-core estimate from that scaling;
* the turbulent wind field: 2.4 km x 150 s by both methods, and the default method's seconds
  and peak traced memory (tracemalloc) at 0.5, 1, 2 and 4 km.
"""

from __future__ import annotations

import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CW = [sys.executable, "-m", "crosswind_cli.cli.app"]


def kernel_us_per_step(rounds: int = 5, n: int = 100_000, road: str = "plane") -> tuple[float, float, float]:
    """Microseconds per RK4 step of the vehicle kernel and of the minimal lorry
    (``benchmarks/minimal_lorry.py``, the floor: a level road) on the same lorry: ``road``
    ('plane': Class A roughness in plane, bilinear look-ups; 'line': in line), driver on,
    dt = 1 ms, ``n`` steps each, warm, alternating ``rounds`` times in this process (the
    order flips each round).

    Returns
    -------
    kernel, minimal : float
        Median microseconds per step.
    ratio : float
        Median over the rounds of kernel / minimal.
    """

    from minimal_lorry import integrate_minimal

    from crosswind_cli.config.models import CaseConfig
    from crosswind_cli.vehicle.kernel import integrate_vehicle
    from crosswind_cli.vehicle.simulate import prepare

    case = CaseConfig.model_validate({"road": {"kind": road}, "driver": {"enabled": True}})
    p, rz, _, wind, s0 = prepare(case, case.seed)

    def kernel():
        integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, n, 0.001)

    def minimal():
        integrate_minimal(s0, p, n, 0.001)

    integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, 1000, 0.001)  # warm
    integrate_minimal(s0, p, 1000, 0.001)
    return alternated(kernel, minimal, rounds, n)


def alternated(first, second, rounds: int, n: int) -> tuple[float, float, float]:
    """Microseconds per step of two runs of ``n`` steps each, timed alternately ``rounds``
    times (the order flipping each round): their medians and the median of their ratios."""
    import statistics

    times: dict = {first: [], second: []}
    for r in range(rounds):
        for f in (first, second) if r % 2 == 0 else (second, first):
            t0 = time.perf_counter()
            f()
            times[f].append((time.perf_counter() - t0) / n * 1e6)
    ratio = statistics.median(a / b for a, b in zip(times[first], times[second], strict=True))
    return statistics.median(times[first]), statistics.median(times[second]), ratio


def articulated_us_per_step(rounds: int = 5, n: int = 100_000, road: str = "plane") -> tuple[float, float, float]:
    """Microseconds per RK4 step of the articulated lorry's kernel (the laden tractor and
    three-axle semi-trailer: 64 states, ten wheel sets, two bodies' aerodynamics and the fifth
    wheel) and of the rigid lorry's, on the same road ('plane': Class A in plane), the same
    run (no gust, the driver off, dt = 1 ms), ``n`` steps each, the whole run, warm,
    alternating ``rounds`` times (the order flips each round).

    Returns
    -------
    combination, lorry : float
        Median microseconds per step.
    ratio : float
        Median over the rounds of combination / lorry (part 18's target: <= 2.5).
    """

    from crosswind_cli.config.models import CaseConfig
    from crosswind_cli.vehicle.articulated.kernel import integrate_combination
    from crosswind_cli.vehicle.articulated.model import (
        articulated_preset,
        pack_combination,
        static_equilibrium,
    )
    from crosswind_cli.vehicle.kernel import integrate_vehicle
    from crosswind_cli.vehicle.simulate import prepare

    # no gust and no driver: the thesis's driver, whose gains are the rigid lorry's, loses the laden
    # combination in 16 s (it weaves it over); its own preview driver is not designed yet
    case = CaseConfig.model_validate({"road": {"kind": road}, "driver": {"enabled": False}, "wind": {"gust": None},
                                      "assessment": {"window": [0.0, 1.0]}})
    p, rz, _, wind, s0 = prepare(case, case.seed)
    params, sets = articulated_preset("articulated_laden")
    pc = pack_combination(params, sets, p)
    sc = static_equilibrium(pc, rz, wind.field_u, wind.field_w)

    def combination():
        integrate_combination(sc, pc, rz, wind.field_u, wind.field_w, n, 0.001)

    def lorry():
        integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, n, 0.001)

    for run, state, params_ in ((integrate_combination, sc, pc), (integrate_vehicle, s0, p)):  # warm; the whole run
        out, _, end = run(state, params_, rz, wind.field_u, wind.field_w, n, 0.001)
        assert end == 0 and out.shape[0] == n + 1, (run.__name__, end, out.shape)
    return alternated(combination, lorry, rounds, n)


INTERPRETED = r"""
import time
from crosswind_cli.config.models import CaseConfig
from crosswind_cli.vehicle.kernel import integrate_vehicle
from crosswind_cli.vehicle.simulate import prepare
case = CaseConfig.model_validate({"road": {"kind": "plane", "length": 128.0}, "driver": {"enabled": True}})
p, rz, rg, wind, s0 = prepare(case, case.seed)
t0 = time.perf_counter()
integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, 400, 0.001)
print((time.perf_counter() - t0) / 400 * 1e6)
"""

REFERENCE_COUNTS = r"""
import re
from crosswind_cli.config.models import CaseConfig
from crosswind_cli.vehicle import kernel as K
from crosswind_cli.vehicle.simulate import prepare
case = CaseConfig.model_validate({"road": {"kind": "plane", "length": 128.0}, "driver": {"enabled": True}})
p, rz, rg, wind, s0 = prepare(case, case.seed)
K.integrate_vehicle(s0, p, rz, wind.field_u, wind.field_w, 10, 0.001)
ir = "".join(K.integrate_vehicle.inspect_llvm().values())
functions = {}
for f in ir.split("\ndefine ")[1:]:
    name = re.search(r"@\"?([\w.$]+)", f).group(1)
    if not name.startswith("_ZN7cpython"):
        functions[name] = f
for name in ("vehicle_rhs", "_steer", "end_state", "rk4_steps"):
    found = [f for n, f in functions.items() if f"kernel{len(name)}{name}B" in n]
    assert found, name
    print(name, sum(f.count("@NRT_incref(") for f in found), sum(f.count("@NRT_decref(") for f in found))
"""


def kernel_reference_counts() -> dict[str, tuple[int, int]]:
    """NRT_incref and NRT_decref calls left in the LLVM IR of the vehicle step's functions,
    compiled afresh (numba shows no IR of cached code): the time loop ``rk4_steps`` counts its
    own arguments once per call; the functions it calls per stage should count none."""
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        out = subprocess.run([sys.executable, "-c", REFERENCE_COUNTS], check=True, capture_output=True, text=True,
                             env=env)
    rows = (line.split() for line in out.stdout.splitlines() if line.strip())
    return {name: (int(inc), int(dec)) for name, inc, dec in rows}


def interpreted_us_per_step() -> float:
    env = dict(os.environ, NUMBA_DISABLE_JIT="1")
    out = subprocess.run([sys.executable, "-c", INTERPRETED], check=True, capture_output=True, text=True, env=env)
    return float(out.stdout.strip())


def wind_field_seconds(method: str = "recursive", length: float = 2400.0) -> float:
    """The line of ``length`` [m] (2.4 km: 481 points) at 5 m spacing over 150 s at 0.05 s, u
    and w, by ``wind.turbulence.method`` (thesis 4.3.1); the best of 3 runs of the recursive
    method, one run of the (slow) double-indexed one."""
    import numpy as np

    from crosswind_cli.config.models import TurbulenceConfig
    from crosswind_cli.wind.turbulence import generate_field

    cfg = TurbulenceConfig(height=10.0, spacing=5.0, time_step=0.05, method=method)
    generate_field(cfg, 10.0, 50.0, 10.0, np.random.default_rng(0), np.random.default_rng(1))  # warm
    best = float("inf")
    for _ in range(3 if method == "recursive" else 1):
        t0 = time.perf_counter()
        generate_field(cfg, 10.0, length, 150.0, np.random.default_rng(0), np.random.default_rng(1))
        best = min(best, time.perf_counter() - t0)
    return best


def wind_field_scaling(lengths_km: tuple[float, ...] = (0.5, 1.0, 2.0, 4.0)) -> list[tuple[float, int, float, float]]:
    """(length [km], points, seconds, peak memory [MB]) of the default (recursive) field at 5 m
    over 150 s at 0.05 s, u and w. Seconds: best of 5 without tracing; peak memory: the peak of
    the allocations tracemalloc sees during one generation (numpy's arrays; not scipy.fft's
    internal scratch)."""
    import tracemalloc

    import numpy as np

    from crosswind_cli.config.models import TurbulenceConfig
    from crosswind_cli.wind.turbulence import generate_field

    cfg = TurbulenceConfig(height=10.0, spacing=5.0, time_step=0.05)
    generate_field(cfg, 10.0, 50.0, 10.0, np.random.default_rng(0), np.random.default_rng(1))  # warm
    rows = []
    for km in lengths_km:
        best = float("inf")
        for _ in range(5):
            t0 = time.perf_counter()
            fld = generate_field(cfg, 10.0, km * 1000.0, 150.0, np.random.default_rng(0), np.random.default_rng(1))
            best = min(best, time.perf_counter() - t0)
        n_points = fld.u.shape[0]
        del fld
        tracemalloc.start()
        fld = generate_field(cfg, 10.0, km * 1000.0, 150.0, np.random.default_rng(0), np.random.default_rng(1))
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        del fld
        rows.append((km, n_points, best, peak / 1e6))
    return rows


def modal_newmark_us_per_step(n_modes: int = 50) -> float:
    import numpy as np

    from crosswind_cli.bridge.modal import modal_newmark

    omega = np.linspace(1.0, 30.0, n_modes)
    xi = np.full(n_modes, 0.01)
    f = np.random.default_rng(0).random((100_000, n_modes))
    z = np.zeros(n_modes)
    modal_newmark(omega, xi, f[:10], 0.001, z, z, 0.25, 0.5)
    t0 = time.perf_counter()
    modal_newmark(omega, xi, f, 0.001, z, z, 0.25, 0.5)
    return (time.perf_counter() - t0) / len(f) * 1e6


def bridge_buffeting_seconds() -> float:
    """100 s of the bridge alone under 10 m/s turbulent wind (buffeting and self-excited
    loads), dt = 1 ms, 50 modes (warm)."""
    from crosswind_cli.case import Case

    case = Case.from_file(ROOT / "configs" / "bridge_buffeting.yaml")
    case.simulate()  # modes, field and kernels warm
    t0 = time.perf_counter()
    case.simulate()
    return time.perf_counter() - t0


def full_fe_newmark_ms_per_step(n_steps: int = 100) -> tuple[float, int]:
    """The full FE system of the default bridge in the dense Newmark kernel, per step."""
    import numpy as np

    from crosswind_cli.bridge import newmark
    from crosswind_cli.bridge.modes import bridge_modes
    from crosswind_cli.config.bridge import BridgeConfig

    m = bridge_modes(BridgeConfig(), 10)
    K, M = m.K, m.M
    C = 0.01 * M + 0.001 * K
    n = K.shape[0]
    P = np.zeros((n_steps, n))
    newmark(M, C, K, P[:3], 0.001, np.zeros(n), np.zeros(n))  # compile
    t0 = time.perf_counter()
    newmark(M, C, K, P, 0.001, np.zeros(n), np.zeros(n))
    return (time.perf_counter() - t0) / n_steps * 1e3, n


OPENSEES_TRANSIENT = """
# transient analysis appended by benchmarks/run.py: Rayleigh damping 1 % at the first two
# modes, a harmonic vertical load at the deck node nearest midspan, Newmark average acceleration
import time as _time
ops.constraints('Transformation')
ops.numberer('RCM')
lam = ops.eigen(2)
w1, w2 = math.sqrt(lam[0]), math.sqrt(lam[1])
a0 = 2 * 0.01 * w1 * w2 / (w1 + w2)
a1 = 2 * 0.01 / (w1 + w2)
ops.rayleigh(a0, 0.0, a1, 0.0)
ops.timeSeries('Trig', 1, 0.0, 1.0e6, 4.0)
ops.pattern('Plain', 1, 1)
ops.load(MID_NODE, 0.0, 0.0, 1.0e5, 0.0, 0.0, 0.0)
ops.system('UmfPack')
ops.test('NormDispIncr', 1.0e-8, 10)
ops.algorithm('Linear')
ops.integrator('Newmark', 0.5, 0.25)
ops.analysis('Transient')
t0 = _time.perf_counter()
ok = ops.analyze(N_STEPS, 0.001)
print('OPENSEES_SECONDS', _time.perf_counter() - t0, ok, flush=True)
"""


def opensees_transient_ms_per_step(n_steps: int = 1000) -> float | None:
    """OpenSeesPy's transient analysis (Newmark, linear algorithm, UmfPack) of the exported
    default bridge, per step; ``None`` where openseespy does not import."""
    try:
        import openseespy.opensees  # noqa: F401
    except Exception:  # noqa: BLE001 - any import failure means "not available here"
        return None
    import numpy as np

    from crosswind_cli.bridge.generator import cable_stayed_layout
    from crosswind_cli.bridge.modes import fe_model
    from crosswind_cli.bridge.opensees import export_opensees
    from crosswind_cli.config.bridge import BridgeConfig

    model = fe_model(cable_stayed_layout(BridgeConfig().model))
    x, y, z = model.nodes.T
    spine = np.flatnonzero(np.abs(y) < 1e-9)
    off = np.abs(x[spine] - 0.5 * (x.min() + x.max()))
    near = spine[off <= off.min() + 1e-6]
    mid = int(near[np.argmax(z[near])])  # the deck spine node at midspan
    with tempfile.TemporaryDirectory() as tmp:
        script = Path(tmp) / "model.py"
        export_opensees(model, script, n_modes=2)
        text = script.read_text().split("# eigen analysis")[0]
        text += f"N_STEPS = {n_steps}\nMID_NODE = {mid + 1}\n" + OPENSEES_TRANSIENT
        script.write_text(text)
        proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, check=False)
    found = [line.split() for line in proc.stdout.splitlines() if line.startswith("OPENSEES_SECONDS")]
    if proc.returncode != 0 or not found or found[0][2] != "0":
        print(f"(OpenSeesPy transient failed: {proc.stderr.strip().splitlines()[-1:]})")
        return None
    return float(found[0][1]) / n_steps * 1e3


def crossing_seconds() -> tuple[float, float]:
    """Warm wall time of one full crossing of configs/bridge_crossing.yaml (60 km/h, 1693.8 m,
    about 102 s at dt = 1 ms, 50 modes) on one core; and the mean iterations per step."""
    from crosswind_cli.case import Case

    case = Case.from_file(ROOT / "configs" / "bridge_crossing.yaml")
    case.simulate()  # modes, field, road and kernels warm
    t0 = time.perf_counter()
    r = case.simulate()
    return time.perf_counter() - t0, float(r.iterations.mean())


def crossing_step_us(modes=(10, 50, 100, 200), n_steps: int = 20_000, rounds: int = 3) -> list[tuple]:
    """Microseconds per step of the whole crossing kernel (vehicle RK4 with the deck under its
    tyres, the vehicle-bridge iteration, the bridge's Newmark step) on
    configs/bridge_crossing.yaml driven onto the deck (the first ``n_steps`` steps from 40 m
    before it), with ``bridge.n_modes`` set: the diagonal step (the default) and the dense one,
    alternating ``rounds`` times (best of each).

    Returns
    -------
    list of (modes, diagonal us, dense us)
    """
    from crosswind_cli.case import Case
    from crosswind_cli.coupling.crossing import pack_crossing

    rows = []
    base = Case.from_file(ROOT / "configs" / "bridge_crossing.yaml")
    for n_modes in modes:
        packed = {}
        for method in ("diagonal", "dense"):
            case = base.with_values({"bridge.n_modes": n_modes, "bridge.crossing.bridge_step": method,
                                     "bridge.crossing.approach_length": 40.0, "comfort.enabled": False,
                                     "simulation.distance": 40.0 + n_steps * 1e-3 * base.config.vehicle.speed})
            packed[method] = pack_crossing(case.config, case.config.seed, case.base_dir)
            packed[method].integrate()  # compiled, warm
        best = {"diagonal": float("inf"), "dense": float("inf")}
        for r in range(rounds):
            for method in (("diagonal", "dense") if r % 2 == 0 else ("dense", "diagonal")):
                t0 = time.perf_counter()
                packed[method].integrate()
                best[method] = min(best[method], (time.perf_counter() - t0) / packed[method].n_steps * 1e6)
        rows.append((n_modes, best["diagonal"], best["dense"]))
    return rows


def traffic_seconds() -> tuple[float, float, float, float, int]:
    """Warm wall time of benchmarks/traffic_20.yaml (20 lorries on the thesis bridge at once,
    100 s at dt = 1 ms, 50 modes) on one core; the same run with one vehicle entering at the
    end (the bridge, the wind and the packing alone); the cost per vehicle and step [us]; the
    mean and most vehicles on the deck."""
    from crosswind_cli.case import Case
    from crosswind_cli.coupling.traffic import simulate_traffic

    case = Case.from_file(ROOT / "benchmarks" / "traffic_20.yaml")
    bare = case.with_values({"traffic.vehicles": [{"type": "two_axle_lorry", "lane": 1, "speed": "60 km/h",
                                                   "start_time": 99.9}]})
    for c in (case, bare):
        simulate_traffic(c.config, c.config.seed)  # modes, field, roads and kernels warm
    t0 = time.perf_counter()
    run = simulate_traffic(case.config, case.config.seed)
    full = time.perf_counter() - t0
    t0 = time.perf_counter()
    simulate_traffic(bare.config, bare.config.seed)
    alone = time.perf_counter() - t0
    steps = sum(v.exit_time - v.plan.entry_time for v in run.vehicles) / case.config.simulation.time_step
    return full, alone, (full - alone) / steps * 1e6, float(run.on_deck.mean()), int(run.on_deck.max())


def vehicle_types_study_seconds() -> float:
    """Wall time of studies/vehicle_types.yaml's analysis (every type's critical sweeps on the
    ground and at the tower), all cores, without writing its note."""
    from crosswind_cli.study.runner import study_result

    t0 = time.perf_counter()
    study_result(ROOT / "studies" / "vehicle_types.yaml", jobs=None)
    return time.perf_counter() - t0


def ground_sweep_speedup(rounds: int = 2) -> tuple[float, float, float]:
    """Warm wall time of the whole command `cw sweep configs/ground.yaml` with -j 1 and -j 2
    (start-up included), alternating ``rounds`` times (best of each), and the speed-up."""
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/ground.yaml", "-o", str(Path(out) / "g.h5"), "--no-progress", "--fresh"]
        timed(cmd + ["-j", "2"])  # warm the numba cache
        times = {1: float("inf"), 2: float("inf")}
        for r in range(rounds):
            for jobs in ((1, 2) if r % 2 == 0 else (2, 1)):
                times[jobs] = min(times[jobs], timed(cmd + ["-j", str(jobs)]))
    return times[1], times[2], times[1] / times[2]


def sweep_speedup(n_points: int = 100, backend: str = "threads") -> tuple[float, float, float]:
    """Warm wall time of a 100-point sweep (tower passages in turbulent wind) with 1 and 2
    jobs, in-process (start-up excluded), and the speed-up (best of two repeats each)."""
    from crosswind_cli.case import Case

    path = ROOT / "configs" / "fragility_tower.yaml"
    overrides = ["sweep.wind.values=[12]", "sweep.vehicle_speeds=[80 km/h]", f"sweep.realisations={n_points}"]
    case = Case.from_file(path, overrides)
    case.sweep(jobs=2, backend=backend)  # warm: kernels, road, workers
    times = {1: [], 2: []}
    for _ in range(2):
        for jobs in (1, 2):
            t0 = time.perf_counter()
            case.sweep(jobs=jobs, backend=backend)
            times[jobs].append(time.perf_counter() - t0)
    t1, t2 = min(times[1]), min(times[2])
    return t1, t2, t1 / t2


SITE = "configs/sites/thesis_bridge.yaml"


def site_table_seconds() -> tuple[int, float, float]:
    """The example site's whole table (part 17): its points, the warm wall time of `cw warnings`
    on all cores (the sweep, then the table) and of the table alone from the sweep file (`--from`)."""
    from crosswind_cli.site import SiteStudy

    points = len(SiteStudy.from_file(ROOT / SITE).sweep.plan())
    with tempfile.TemporaryDirectory() as out:
        sweep = str(Path(out) / "s.h5")
        whole = timed(CW + ["warnings", SITE, "-o", str(Path(out) / "w.h5"), "--sweep-output", sweep, "--no-progress"])
        table = timed(CW + ["warnings", SITE, "-o", str(Path(out) / "w2.h5"), "--from", sweep])
    return points, whole, table


def site_shard_scaling(shard: str = "1/8") -> tuple[int, float, float]:
    """One eighth of the example site's sweep (a shard, as an array task runs it) with -j 1 and
    with -j 2 on the processes backend, warm, the whole command: its points and both wall times."""
    from crosswind_cli.site import SiteStudy

    n = len(SiteStudy.from_file(ROOT / SITE).sweep.plan())
    i, count = (int(x) for x in shard.split("/"))
    points = len(range(i - 1, n, count))
    with tempfile.TemporaryDirectory() as out:
        def run(jobs: int) -> float:
            return timed(CW + ["warnings", SITE, "--shard", shard, "--sweep-output", str(Path(out) / f"s{jobs}.h5"),
                               "-q", "--fresh", "-j", str(jobs), "--backend", "processes"])

        return points, run(1), run(2)


def timed(cmd: list[str], env: dict | None = None) -> float:
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - t0


def cpu_model() -> str:
    """The processor's model name as lscpu reports it (/proc/cpuinfo), else platform's."""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown processor"


def main() -> None:
    print(f"machine: {platform.machine()}, {os.cpu_count()} cores, {cpu_model()}; "
          f"Python {platform.python_version()}")
    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        run_cmd = CW + ["run", "configs/ground.yaml", "-o", str(Path(cache) / "r.h5")]
        cold = timed(run_cmd, env)
        warm = timed(run_cmd, env)
    print(f"first run with an empty numba cache (compile + run): {cold:.1f} s; same run warm: {warm:.2f} s")
    print(f"warm start-up of `cw version`: {timed(CW + ['version']):.2f} s")
    kernel, minimal, ratio = kernel_us_per_step()
    interpreted = interpreted_us_per_step()
    print(f"vehicle kernel: {kernel:.2f} us per RK4 step (plane road, driver on); the minimal lorry "
          f"(benchmarks/minimal_lorry.py) {minimal:.2f} us, kernel/minimal {ratio:.2f} (medians of 5 alternating "
          f"runs of 100 000 steps); the same loop interpreted (NUMBA_DISABLE_JIT=1): {interpreted:.0f} us per step, "
          f"{interpreted / kernel:.0f} x the kernel")
    line, line_minimal, line_ratio = kernel_us_per_step(road="line")
    print(f"vehicle kernel on the road in line (configs/ground.yaml's kind): {line:.2f} us per RK4 step; the minimal "
          f"lorry {line_minimal:.2f} us, kernel/minimal {line_ratio:.2f}")
    combo, rigid, combo_ratio = articulated_us_per_step()
    print(f"articulated lorry's kernel (laden, 2 + 3 axles, plane road, driver off): {combo:.2f} us per RK4 step; the "
          f"rigid lorry {rigid:.2f} us in the same rounds, combination/rigid {combo_ratio:.2f} (medians of 5 "
          f"alternating runs of 100 000 steps; target <= 2.5)")
    counts = kernel_reference_counts()
    print("reference counts left in the compiled step (NRT_incref/NRT_decref calls in the LLVM IR): "
          + ", ".join(f"{name} {inc}/{dec}" for name, (inc, dec) in counts.items())
          + " (rk4_steps: its arguments, once per call of the time loop)")
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/ground.yaml", "-o", str(Path(out) / "g.h5"), "--no-progress"]
        timed(cmd)  # warm the cache
        best = min(timed(cmd) for _ in range(2))
    print(f"`cw sweep configs/ground.yaml` (Figure 4.30, 30 road realisations, all cores), warm wall time: "
          f"{best:.2f} s")
    t1, t2, speedup = ground_sweep_speedup()
    print(f"`cw sweep configs/ground.yaml`, the whole command, warm: -j 1 {t1:.2f} s, -j 2 {t2:.2f} s, "
          f"speed-up {speedup:.2f} (best of 2 alternating)")
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/tower.yaml", "-o", str(Path(out) / "t.h5"), "--no-progress"]
        timed(cmd)  # warm the cache
        demo = timed(cmd)
    print(f"the demo, `cw sweep configs/tower.yaml` (Figure 8.28: tower, no tower and the ground, 10 road "
          f"realisations each and every accident's no-wind baseline, all cores), warm wall time: {demo:.1f} s")
    print(f"modal Newmark-beta, 50 modes: {modal_newmark_us_per_step():.2f} us per step")
    print(f"bridge alone, 100 s of buffeting + self-excited loads at dt = 1 ms, 50 modes (field and modes cached): "
          f"{bridge_buffeting_seconds():.2f} s")
    ms, n_dof = full_fe_newmark_ms_per_step()
    print(f"full FE system ({n_dof} DOFs, dense Newmark kernel, factorisation included): {ms:.1f} ms per step "
          f"(100 s at dt = 1 ms would take about {ms * 100:.0f} s)")
    ops_ms = opensees_transient_ms_per_step()
    if ops_ms is None:
        print("OpenSeesPy transient analysis of the exported model: openseespy not available here")
    else:
        print(f"OpenSeesPy transient analysis of the exported model (Newmark, UmfPack): {ops_ms:.2f} ms per step "
              f"(100 s at dt = 1 ms would take about {ops_ms * 100:.0f} s)")
    rows = crossing_step_us()
    print("crossing kernel per step (configs/bridge_crossing.yaml onto the deck, 20 000 steps, best of 3 "
          "alternating), diagonal bridge step (default) / dense: "
          + ", ".join(f"{m} modes {g:.2f} / {d:.2f} us" for m, g, d in rows))
    sec, its = crossing_seconds()
    print(f"one full crossing at 60 km/h (configs/bridge_crossing.yaml, 101.6 s at dt = 1 ms, 50 modes, "
          f"{its:.2f} iterations per step), warm, one core: {sec:.2f} s")
    full, alone, per_step, on_mean, on_max = traffic_seconds()
    print(f"traffic: 20 lorries on the bridge at once for 100 s at dt = 1 ms (benchmarks/traffic_20.yaml, 50 modes, "
          f"{on_mean:.1f} on the deck on average, {on_max} at most), warm, one core: {full:.2f} s; the bridge, wind "
          f"and packing alone {alone:.2f} s; {per_step:.2f} us per vehicle and step")
    print(f"the vehicle-type study (studies/vehicle_types.yaml, all cores, without writing): "
          f"{vehicle_types_study_seconds():.1f} s")
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/comfort_bridge.yaml", "-o", str(Path(out) / "cb.h5"), "--no-progress"]
        timed(cmd)  # warm the numba cache
        fig636 = timed(cmd)
    print(f"`cw sweep configs/comfort_bridge.yaml` (Figure 6.36 on the bridge, 9 crossings, all cores), warm: "
          f"{fig636:.1f} s")
    for backend in ("threads", "processes"):
        t1, t2, speedup = sweep_speedup(backend=backend)
        print(f"100-point sweep (tower passages, turbulent wind), in-process, {backend}: 1 job {t1:.2f} s, "
              f"2 jobs {t2:.2f} s, speed-up {speedup:.2f}")
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/fragility_tower.yaml", "-o", str(Path(out) / "f.h5"), "--no-progress",
                    "--set", "sweep.wind.values=[8, 10, 12, 14, 16]", "--set", "sweep.vehicle_speeds=[60 km/h, 100 km/h]",
                    "--set", "sweep.realisations=100"]
        frag = timed(cmd)
    print(f"1000 tower-passage realisations by the practical method (`cw sweep` fragility, all cores), warm: "
          f"{frag:.1f} s")
    points, whole, table = site_table_seconds()
    from crosswind_cli.site import SiteStudy

    n_classes = len(SiteStudy.from_file(ROOT / SITE).site.fleet)
    print(f"a site's whole warning table (`cw warnings {SITE}`: {n_classes} classes x 8 sectors x their 2-3 speeds x 7 "
          "winds x "
          f"20 realisations = {points} points, all cores), warm: {whole:.0f} s ({points / whole:.0f} points/s), of "
          f"which the table from the sweep file (`--from`) {table:.1f} s")
    shard_points, t1, t2 = site_shard_scaling()
    per_point = t1 / shard_points
    task = points / 64 * per_point
    print(f"one eighth of it (--shard 1/8, {shard_points} points, processes backend): -j 1 {t1:.1f} s, -j 2 "
          f"{t2:.1f} s, speed-up {t1 / t2:.2f} (each worker designs the preview driver for the points it meets: "
          f"a shard's points are spread over all the classes, speeds and winds); on a 64-core node as 64 array "
          f"tasks of 1/64 at the shard's {per_point * 1e3:.1f} ms per point (its own driver designs included): "
          f"{task:.0f} s each, then `cw merge` and the table from the merged file (`--from`, {table:.0f} s): "
          f"about {task + table:.0f} s")
    print(f"wind field, 2.4 km at 5 m (481 points) x 150 s at 0.05 s, u and w: {wind_field_seconds():.2f} s "
          f"(the thesis's double-indexed method, wind.turbulence.method: double_indexed: "
          f"{wind_field_seconds('double_indexed'):.1f} s)")
    scaling = ", ".join(f"{km:g} km ({n} points) {sec:.3f} s / {mb:.0f} MB" for km, n, sec, mb in wind_field_scaling())
    print(f"wind field (recursive) at 5 m x 150 s at 0.05 s, u and w, seconds / peak traced memory (tracemalloc): "
          f"{scaling}")
    with tempfile.TemporaryDirectory() as out:
        cmd = CW + ["sweep", "configs/comfort_ground.yaml", "-o", str(Path(out) / "c.h5"), "--no-progress"]
        comfort = timed(cmd)
    print(f"`cw sweep configs/comfort_ground.yaml` (Figure 4.40, 9 speeds x 2376 m, all cores), warm: {comfort:.1f} s")


if __name__ == "__main__":
    main()
