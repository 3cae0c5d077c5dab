"""``cw``: the command-line interface (Typer). Thin: parse, call the library, print.

Bad input of any kind exits with code 2 and a one-line-per-problem message naming the
file, the key path and the problem, before any output file is created. A valid run that
cannot be completed (the vehicle-bridge iteration not converging, a numerical failure)
exits with code 3, also without output. An output the file system refuses (a full disk, a
read-only folder) exits with code 4, leaving nothing partial; a sweep then keeps its
journal, so that ``--resume`` completes it once there is room.
"""

from __future__ import annotations

import contextlib
import functools
import os
import sys
from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ..errors import ConfigError, OutputError, SimulationError
from ..version import __version__
from .helpformat import plain_flags

plain_flags()  # a flag's help row shows its name(s), no `<bool>`

app = typer.Typer(
    name="cw",
    help="Crosswind safety and ride comfort of road vehicles on ground and long-span bridges.",
    no_args_is_help=True,
    add_completion=True,
    pretty_exceptions_enable=False,
)
config_app = typer.Typer(help="Inspect configs.", no_args_is_help=True)
study_app = typer.Typer(help="Thesis reproduction studies.", no_args_is_help=True)
app.add_typer(config_app, name="config")
app.add_typer(study_app, name="study")
bridge_app = typer.Typer(help="The long-span bridge.", no_args_is_help=True)
app.add_typer(bridge_app, name="bridge")
aero_app = typer.Typer(help="Aerodynamic coefficient data.", no_args_is_help=True)
app.add_typer(aero_app, name="aero")

SetOption = Annotated[
    list[str] | None,
    typer.Option("--set", help="Override a config key: dotted.path=value (YAML value); repeatable."),
]
ConfigArg = Annotated[Path, typer.Argument(help="Case config (YAML).", show_default=False)]


class _FolderPath(type(Path())):
    """An ``-o`` value that names a folder (``out/``, ``.``): kept apart so that
    :func:`_check_output` refuses it instead of writing a file of the folder's name."""


def output_file(value: str | Path) -> Path:
    """``-o``'s parser for an output *file*: a path ending in a separator names a folder. (Typer
    0.29 passes a command's default, a ``Path``, through the parser too: taken as it is.)"""
    if isinstance(value, Path):
        return value
    if value.endswith(("/", os.sep)) or Path(value).name in ("", ".", ".."):
        return _FolderPath(value)
    return Path(value)


def _output_option(help_: str):
    """The ``-o/--output`` option of a command that writes one file (:func:`output_file`)."""
    return typer.Option("-o", "--output", help=help_, parser=output_file, metavar="<path>")


# the choices of the options that take one, as enums so that help and shell completion list them;
# their values are the library's (tests/cli/test_conventions.py checks them against it)
class Backend(StrEnum):
    """``cw sweep --backend``: crosswind_cli.sweep.execution.BACKENDS."""

    threads = "threads"
    processes = "processes"
    dask = "dask"


class FitModel(StrEnum):
    """``cw aero fit --model``."""

    cubic = "cubic"
    gaussian = "gaussian"


class ExportFormat(StrEnum):
    """``cw bridge export --format``."""

    opensees = "opensees"


class PolarMass(StrEnum):
    """``cw bridge export --polar``: crosswind_cli.bridge.opensees.POLAR_MASS."""

    lumped = "lumped"
    consistent = "consistent"


def _print_version(value: bool) -> None:
    if value:
        typer.echo(__version__)
        raise typer.Exit()


@app.callback()
def _main(
    version: Annotated[bool, typer.Option("--version", callback=_print_version, is_eager=True,
                                          help="Print the version and exit.")] = False,
) -> None:
    pass


def _fail(message: str, code: int = 2) -> None:
    typer.echo(f"error: {message}", err=True)
    raise typer.Exit(code)


def user_errors(func):
    """Turn bad-input exceptions into exit code 2 (a failed run into 3) with a short message,
    no traceback."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        try:
            return func(*args, **kwargs)
        except ConfigError as exc:
            _fail(str(exc))
        except SimulationError as exc:
            _fail(f"the run failed: {exc}", 3)
        except OutputError as exc:
            _fail(str(exc), 4)
        except OSError as exc:  # any other refusal of the file system, named, without a traceback
            where = exc.filename or "output"
            _fail(f"{where}: {exc.strerror or exc}", 4)
        except RecursionError:
            _fail("an input is nested too deeply to read (a --set value or a config file of thousands of levels); "
                  "give a flatter value")
        except KeyboardInterrupt:
            typer.echo("interrupted", err=True)
            raise typer.Exit(130) from None

    return wrapper


def _check_output(path: Path, inputs=()) -> None:
    """Refuse an output path that is a folder, not a regular file (a device, a pipe), or one
    of the command's inputs (the config, a file it names, a shard being merged)."""
    import os
    import stat

    if isinstance(path, _FolderPath):
        raise ConfigError(f"{path}{os.sep if path.name else ''}: output path names a folder, not a file; give the "
                          "path of the file to write")
    if path.exists() and path.is_dir():
        raise ConfigError(f"{path}: output path is a folder")
    if path.exists() and not stat.S_ISREG(os.stat(path).st_mode):
        raise ConfigError(f"{path}: output path is not a regular file (a device, a pipe or a socket); "
                          "give a file path")
    parent = path.parent if str(path.parent) else Path(".")
    if parent.exists() and not parent.is_dir():
        raise ConfigError(f"{path}: output folder {parent} is not a folder")
    if path.exists():
        for source in inputs:
            source = Path(source)
            with contextlib.suppress(OSError):
                if source.exists() and os.path.samefile(source, path):
                    raise ConfigError(f"{path}: the output would overwrite an input of this command ({source}); "
                                      "give another output path")
    _clear_temporaries(path)


def _clear_temporaries(path: Path) -> None:
    """Remove the temporary files a killed earlier write of ``path`` left beside it, saying so;
    name those this host cannot check (another host's, an older cw's) and leave them."""
    from ..atomic import foreign_temporaries, remove_stale_temporaries

    for tmp in remove_stale_temporaries(path):
        typer.echo(f"removed {tmp}: the temporary file of an earlier write of {path} that was interrupted "
                   "(its process no longer runs)", err=True)
    for tmp in foreign_temporaries(path):
        typer.echo(f"note: {tmp} looks like the temporary file of a write of {path} by another host or an older "
                   "cw; left alone (remove it if nothing is writing there)", err=True)


def _output_lock(output: Path):
    """Hold ``OUTPUT.lock`` while this command writes ``output`` (one writer per output; a
    stale lock of a killed writer is replaced, saying so)."""
    from ..atomic import output_lock

    command = " ".join(["cw", *sys.argv[1:]])[:300]
    return output_lock(output, command, say=lambda line: typer.echo(line, err=True))


def _config_inputs(config: Path, raw) -> list[Path]:
    """The config file and every existing file its values name (relative to its folder)."""
    found = [config]

    def walk(node):
        if isinstance(node, dict):
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
        elif isinstance(node, str) and len(node) < 4096 and ("/" in node or "." in node):
            candidate = Path(node) if Path(node).is_absolute() else config.parent / node
            with contextlib.suppress(OSError, ValueError):
                if candidate.is_file():
                    found.append(candidate)

    walk(raw)
    return found


@contextlib.contextmanager
def _naming(config: Path):
    """Prefix the config's path to input errors raised while computing."""
    try:
        yield
    except ConfigError as exc:
        text = str(exc)
        if not text.startswith(str(config)):
            raise ConfigError(f"{config}: {text}") from None
        raise


def _load(config: Path, overrides: list[str] | None):
    """The case of a config file with its ``--set`` overrides."""
    from ..case import Case

    return Case.from_file(config, overrides or [])


@app.command()
@user_errors
def validate(
    configs: Annotated[list[Path], typer.Argument(help="Case configs (YAML), one or more.", show_default=False)],
    set_: SetOption = None,
) -> None:
    """Check configs; print 'ok' for each good one and the problems of each bad one (exit code 2 if any
    is bad). --set applies to every config."""
    bad = 0
    for config in configs:
        try:
            typer.echo(f"{config}: ok ({_load(config, set_).check()})")
        except ConfigError as exc:
            if len(configs) == 1:
                raise
            typer.echo(f"error: {exc}", err=True)
            bad += 1
    if bad:
        typer.echo(f"{bad} of {len(configs)} configs are not valid", err=True)
        raise typer.Exit(2)


@config_app.command("show")
@user_errors
def config_show(config: ConfigArg, set_: SetOption = None) -> None:
    """Print the fully resolved config (defaults filled, presets inlined) as YAML; vehicle speeds in km/h
    where that is exact (docs/config.md)."""
    from ..config.display import shown_yaml

    typer.echo(shown_yaml(_load(config, set_).config), nl=False)


@app.command()
@user_errors
def schema(output: Annotated[Path | None, _output_option("Write to this file.")] = None) -> None:
    """Print the JSON Schema of a config."""
    from ..config.schema import json_schema_text

    text = json_schema_text()
    if output:
        _check_output(output)
        from ..atomic import write_text_atomic

        write_text_atomic(output, text + "\n")
    else:
        typer.echo(text)


@app.command()
@user_errors
def run(
    config: ConfigArg,
    output: Annotated[Path, _output_option("Results file (HDF5).")] = Path("results/run.h5"),
    set_: SetOption = None,
    progress: Annotated[bool, typer.Option("--progress/--no-progress", help="Progress of a traffic run on stderr: "
                                           "time steps done/total, simulated time, rate and ETA; a bar on a "
                                           "terminal, else (a batch log) a timestamped line at the start, every "
                                           "CW_PROGRESS_INTERVAL seconds (30) and at the end. --no-progress keeps "
                                           "the summary line. (Other runs take seconds and show none.)")] = True,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="No progress and no summary line on stderr (the "
                                        "summary and 'wrote' on stdout, warnings and errors stay).")] = False,
) -> None:
    """Run one simulation and write its full time histories."""
    from ..presentation.text import run_summary
    from .progress import RunProgress, choose_mode, progress_interval

    interval = progress_interval()  # a bad CW_PROGRESS_INTERVAL is refused before anything
    case = _load(config, set_)
    _check_output(output, _config_inputs(config, case.raw))
    with _output_lock(output):
        bar = None
        if case.config.traffic is not None:  # (minutes of stepping: shown as a sweep's points are)
            bar = RunProgress(choose_mode(progress, quiet, sys.stderr), case.config.simulation.time_step,
                              summary=not quiet, stream=sys.stderr, interval=interval)
        result = None
        try:
            result = case.simulate(progress=None if bar is None else bar.steps)
        finally:
            if bar is not None:
                bar.close(result)
        if result.vehicle is not None and result.status == "failed_numerics":
            raise SimulationError(
                f"the state became non-finite after t = {result.metrics.end_time:.4g} s (a numerical failure, not an "
                "accident); no verdict; nothing written")
        case.write(result, output)
    typer.echo(f"wrote {output}")
    typer.echo(run_summary(result, case.config))


def check_jobs(jobs: int) -> int:
    """``-j``: joblib's convention, 0 or -1 all cores, -2 all but one, ...; a count below
    that, or no core left, is refused; more workers than cores are run with a warning."""
    import os

    n_cpu = os.cpu_count() or 1
    if jobs < 0 and n_cpu + 1 + jobs < 1:
        raise ConfigError(f"-j/--jobs: {jobs} leaves no core of {n_cpu} (-1 = all cores, -2 = all but one, ...)")
    if jobs > n_cpu:
        typer.echo(f"warning: -j {jobs} runs more workers than the {n_cpu} cores of this machine; they share them",
                   err=True)
    return jobs


def parse_shard(text: str | None, env=None) -> tuple[int, int] | None:
    """``I/N`` (1-based), or ``auto`` / ``auto/N`` from the scheduler's array variables:
    Slurm's SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT, or PBS's
    PBS_ARRAY_INDEX (PBS Pro) / PBS_ARRAYID (Torque), the array running 1..N, with N given
    (PBS exports no count). With N given the task number is the shard number under Slurm too
    (1..N, or 0..N-1 when SLURM_ARRAY_TASK_MIN is 0): a task resubmitted alone runs its shard."""
    import os

    if text is None:
        return None
    env = os.environ if env is None else env
    t = text.strip()
    if t.startswith("auto"):
        count_text = t[5:] if t.startswith("auto/") else None
        def integer(name: str, text: str | None) -> int:
            try:
                return int(str(text).strip())
            except ValueError:
                raise ConfigError(f"--shard {t}: {name} is {text!r}, not a whole number") from None

        if "SLURM_ARRAY_TASK_ID" in env:
            task = integer("SLURM_ARRAY_TASK_ID", env["SLURM_ARRAY_TASK_ID"])
            first = integer("SLURM_ARRAY_TASK_MIN", env.get("SLURM_ARRAY_TASK_MIN", "0" if task == 0 else "1"))
            count = integer("the array size", count_text or env.get("SLURM_ARRAY_TASK_COUNT", 0))
            # with the count given, the task number is the shard's (an array 1..N, or 0..N-1), so a
            # task resubmitted alone (a new array of one) still runs its own shard
            index = task - first + 1 if count_text is None else (task + 1 if first == 0 else task)
        elif "PBS_ARRAY_INDEX" in env or "PBS_ARRAYID" in env:
            name = "PBS_ARRAY_INDEX" if "PBS_ARRAY_INDEX" in env else "PBS_ARRAYID"
            task = integer(name, env[name])
            if count_text is None:
                raise ConfigError("--shard auto: PBS exports no array size; give it as --shard auto/N")
            count = integer("the array size", count_text)
            index = task  # a PBS array for cw runs 1..N (qsub -J 1-N)
        else:
            raise ConfigError("--shard auto: no SLURM_ARRAY_TASK_ID or PBS_ARRAY_INDEX in the environment")
        if count <= 0:
            raise ConfigError("--shard auto: the array size is unknown; give it as --shard auto/N")
    else:
        try:
            index_text, count_text = t.split("/")
            index, count = int(index_text), int(count_text)
        except ValueError:
            raise ConfigError(f"--shard: expected I/N (for example 3/10) or auto, got {text!r}") from None
    if not (count >= 1 and 1 <= index <= count):
        raise ConfigError(f"--shard: shard {index} of {count} does not exist (1 <= I <= N)")
    return index, count


@app.command()
@user_errors
def sweep(
    config: ConfigArg,
    output: Annotated[Path | None, _output_option("Results file; default results/<config name>.h5.")] = None,
    jobs: Annotated[int, typer.Option("-j", "--jobs", help="Parallel workers: N, or 0 / -1 for all cores, -2 for all "
                                      "but one (joblib's convention).")] = 0,
    set_: SetOption = None,
    progress: Annotated[bool, typer.Option("--progress/--no-progress", help="Progress on stderr: points done/total, "
                                           "rate and ETA; a bar on a terminal, else (a batch log) a timestamped "
                                           "line at the start, every CW_PROGRESS_INTERVAL seconds (30) and at the "
                                           "end. --no-progress keeps the summary line.")] = True,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="No progress and no summary line on stderr (the "
                                        "table and 'wrote' on stdout, warnings and errors stay).")] = False,
    backend: Annotated[Backend, typer.Option("--backend", help="joblib backend.")] = Backend.threads,
    shard: Annotated[str | None, typer.Option("--shard", help="Run the I-th of N disjoint slices: I/N, or auto "
                                              "(Slurm or PBS array job; auto/N under PBS).")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue a killed sweep from its journal "
                                         "(OUTPUT.journal), computing only the missing points.")] = False,
    fresh: Annotated[bool, typer.Option("--fresh", help="Discard the journal of an interrupted sweep to this output "
                                        "and start again (without it, cw refuses to overwrite the journal).")] = False,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="dask.distributed scheduler address "
                                                  "(with --backend dask).")] = None,
    scheduler_file: Annotated[Path | None, typer.Option("--scheduler-file", help="dask scheduler file, as "
                                                        "dask-jobqueue and `dask scheduler` write it.")] = None,
) -> None:
    """Run the study the config's `sweep:` section describes (grid, critical or fragility)."""
    from ..presentation.tables import sweep_table
    from .progress import progress_interval

    _sweep_options(backend, scheduler, scheduler_file, shard, jobs, resume, fresh)  # before the config loads
    progress_interval()
    case = _load(config, set_)
    if output is None:
        output = Path("results") / f"{config.stem}.h5"
    _check_output(output, _config_inputs(config, case.raw))
    outcome, shard_ix = _sweep_to_file(case, output, jobs=jobs, backend=backend, shard=shard, resume=resume,
                                       fresh=fresh, progress=progress, quiet=quiet, scheduler=scheduler,
                                       scheduler_file=scheduler_file)
    typer.echo(sweep_table(outcome))
    where = f" (shard {shard_ix[0]} of {shard_ix[1]})" if shard_ix else ""
    n_all = len(outcome.points) + sum(len(c.points) for _, c in outcome.extra.get("comparisons", []))
    total = f"; {n_all} in all with the comparisons" if n_all != len(outcome.points) else ""
    typer.echo(f"wrote {output}{where} ({len(outcome.points)} points{total})")


def _sweep_options(backend, scheduler, scheduler_file, shard, jobs, resume, fresh):
    """The sweep options checked before anything loads: (backend name, shard, jobs)."""
    from ..sweep.execution import BACKENDS

    backend = backend.value if isinstance(backend, Backend) else backend  # the library takes the name
    if backend not in BACKENDS:
        raise ConfigError(f"--backend: must be one of {', '.join(BACKENDS)}, got {backend!r}")
    if (scheduler or scheduler_file) and backend != "dask":
        raise ConfigError("--scheduler / --scheduler-file go with --backend dask")
    if backend == "dask" and not (scheduler or scheduler_file):
        raise ConfigError("--backend dask needs --scheduler ADDRESS or --scheduler-file FILE")
    if resume and fresh:
        raise ConfigError("--resume and --fresh: give one of them")
    return backend, parse_shard(shard), check_jobs(jobs)


def _sweep_to_file(case, output: Path, *, jobs, backend, shard, resume, fresh, progress, quiet, scheduler,
                   scheduler_file):
    """Run a case's sweep into ``output`` with its journal (``cw sweep``, ``cw warnings``):
    the outcome and the shard (I, N) or None."""
    from ..sweep.execution import Journal

    backend, shard_ix, jobs = _sweep_options(backend, scheduler, scheduler_file, shard, jobs, resume, fresh)
    from .progress import SweepProgress, choose_mode, progress_interval

    interval = progress_interval()  # a bad CW_PROGRESS_INTERVAL is refused before anything
    from ..atomic import check_writable

    check_writable(output)  # before hours of computing, not after
    # one writer per output: a second sweep (or --fresh) cannot touch a live sweep's journal
    with _output_lock(output):
        journal = Journal(output.with_name(output.name + ".journal"), case.sha256, resume, fresh=fresh)
        if fresh and (n_old := journal.start_fresh()):
            typer.echo(f"--fresh: discarded the journal {journal.path} ({n_old} points)", err=True)
        if resume and not journal.found:
            typer.echo(f"--resume: no journal at {journal.path}; every point is computed", err=True)
        bar = SweepProgress(choose_mode(progress, quiet, sys.stderr), summary=not quiet, stream=sys.stderr,
                            journal=journal, growing=getattr(case.config.sweep, "kind", None) == "critical",
                            interval=interval)
        outcome = None
        client = None
        # the journal goes only once the output is safely in place: an interruption (Ctrl-C, kill),
        # a failed point or a full disk keep it, so that --resume continues
        written = False
        try:
            if backend == "dask":
                client = _dask_client(scheduler, scheduler_file)
            outcome = case.sweep(jobs=jobs, progress=bar, on_total=bar.set_total, backend=backend, journal=journal,
                                 shard=shard_ix)
            try:
                case.write(outcome, output)
            except OutputError as exc:
                raise OutputError(f"{exc}. The {journal.recorded} computed points are kept in {journal.path}: run the "
                                  "same command with --resume once the output can be written") from None
            written = True
        finally:
            bar.close(outcome)
            journal.close(remove=written)
            if client is not None:
                client.close()
        if resume and journal.found:
            typer.echo(f"resumed {journal.reused} points from {journal.path}")
    return outcome, shard_ix


@app.command("warnings")
@user_errors
def warnings_cmd(
    site_file: Annotated[Path, typer.Argument(metavar="site", help="A site file (docs/config.md \"Site files\").",
                                             show_default=False)],
    output: Annotated[Path | None, _output_option("The warnings file; default results/<site name>_warnings.h5.")] = None,
    sweep_output: Annotated[Path | None, typer.Option("--sweep-output", help="The site's sweep file (its fragility "
                                                      "per class and sector); default results/<site "
                                                      "name>_sweep.h5.", show_default=False)] = None,
    from_file: Annotated[Path | None, typer.Option("--from", help="Take the fragility from this finished sweep file "
                                                   "of the site (the --sweep-output of an earlier run, or cw merge "
                                                   "of its shards) instead of running it.", show_default=False)] = None,
    jobs: Annotated[int, typer.Option("-j", "--jobs", help="Parallel workers (as cw sweep).")] = 0,
    progress: Annotated[bool, typer.Option("--progress/--no-progress", help="Progress on stderr (as cw sweep).")] = True,
    quiet: Annotated[bool, typer.Option("-q", "--quiet", help="No progress and no summary line on stderr.")] = False,
    backend: Annotated[Backend, typer.Option("--backend", help="joblib backend.")] = Backend.threads,
    shard: Annotated[str | None, typer.Option("--shard", help="Run the I-th of N slices of the site's sweep into "
                                              "--sweep-output (as cw sweep; then cw merge and --from).")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue a killed site sweep from its journal.")] = False,
    fresh: Annotated[bool, typer.Option("--fresh", help="Discard an interrupted site sweep's journal.")] = False,
    scheduler: Annotated[str | None, typer.Option("--scheduler", help="dask scheduler address (--backend dask).")] = None,
    scheduler_file: Annotated[Path | None, typer.Option("--scheduler-file", help="dask scheduler file.")] = None,
    export_sweep: Annotated[Path | None, typer.Option("--export-sweep", help="Write the site's sweep as a plain cw "
                                                      "config (for `cw sweep` and the Slurm scripts of docs/hpc.md; "
                                                      "its merged file goes back in with --from) and stop.",
                                                      show_default=False)] = None,
) -> None:
    """A site's wind-warning table: per vehicle class and wind direction sector, the anemometer wind
    from which each action (an advisory speed, closure to the class) is needed, the hours a year
    each costs and the accidents a year of unrestricted traffic."""
    from ..presentation.warnings import table_arrays, warnings_text
    from ..results.warnings import write_warnings
    from ..site import SiteStudy

    _sweep_options(backend, scheduler, scheduler_file, shard, jobs, resume, fresh)
    if from_file is not None and (shard or resume or fresh):
        raise ConfigError("--from takes a finished sweep: --shard, --resume and --fresh go with running it")
    study = SiteStudy.from_file(site_file)
    if export_sweep is not None:
        _check_output(export_sweep, [site_file])
        n = study.export(export_sweep)
        typer.echo(f"wrote {export_sweep} (the site's sweep: {n} points; `cw sweep {export_sweep}`, then "
                   f"`cw warnings {site_file} --from RESULT.h5`)")
        return
    stem = site_file.stem
    if output is None:
        output = Path("results") / f"{stem}_warnings.h5"
    if sweep_output is None:
        sweep_output = Path("results") / f"{stem}_sweep.h5"
    inputs = [site_file, *_config_inputs(site_file, study.sweep.raw)]
    _check_output(output, inputs + ([from_file] if from_file else []))
    if from_file is not None:
        fragility = study.fragility_of(from_file)
    else:
        _check_output(sweep_output, inputs)
        if sweep_output.resolve() == output.resolve():
            raise ConfigError(f"{output}: the warnings file and --sweep-output must differ")
        outcome, shard_ix = _sweep_to_file(study.sweep, sweep_output, jobs=jobs, backend=backend, shard=shard,
                                           resume=resume, fresh=fresh, progress=progress, quiet=quiet,
                                           scheduler=scheduler, scheduler_file=scheduler_file)
        if shard_ix is not None:
            typer.echo(f"wrote {sweep_output} (shard {shard_ix[0]} of {shard_ix[1]}, {len(outcome.points)} points); "
                       f"merge the shards with cw merge, then: cw warnings {site_file} --from MERGED.h5")
            return
        typer.echo(f"wrote {sweep_output} ({len(outcome.points)} points)")
        fragility = outcome.fragility
    table = study.warnings(fragility)
    with _output_lock(output):
        write_warnings(output, table, study.sweep.resolved_yaml, study.sweep.sha256, site_file.read_text())
    typer.echo(warnings_text(*table_arrays(table)))
    typer.echo(f"wrote {output}")


def _dask_client(address: str | None, scheduler_file: Path | None):
    try:
        from dask.distributed import Client
    except ImportError:
        raise ConfigError("--backend dask needs the dask extra: pip install 'crosswind_cli[dask]'") from None
    try:
        if scheduler_file is not None:
            if not scheduler_file.is_file():
                raise ConfigError(f"--scheduler-file: {scheduler_file}: file not found")
            return Client(scheduler_file=str(scheduler_file), timeout="20s")
        return Client(address, timeout="20s")
    except ConfigError:
        raise
    except (OSError, TimeoutError) as exc:
        raise ConfigError(f"--scheduler: cannot reach the dask scheduler: {exc}") from None
    except Exception as exc:  # dask's own checks (e.g. a scheduler file without an address) raise bare errors
        what = f"--scheduler-file {scheduler_file}" if scheduler_file is not None else f"--scheduler {address}"
        detail = str(exc) or "no scheduler address"
        raise ConfigError(f"{what}: not a usable dask scheduler ({type(exc).__name__}: {detail})") from None


@app.command()
@user_errors
def merge(
    parts: Annotated[list[Path], typer.Argument(help="Shard files of one sweep (cw sweep --shard I/N).",
                                               show_default=False)],
    output: Annotated[Path, _output_option("The merged results file.")] = Path("results/merged.h5"),
) -> None:
    """Merge the shard files of one sweep into the file a single run would have written."""
    from ..results.merge import merge_shards_counted

    _check_output(output, parts)
    with _output_lock(output):
        counts = merge_shards_counted(parts, output)
    # counted as cw sweep counts them: the main points, then all with the comparisons' points
    n_points, n_all = counts.get("points", 0), sum(counts.values())
    total = f"; {n_all} in all with the comparisons" if n_all != n_points else ""
    typer.echo(f"wrote {output} ({len(parts)} shards, {n_points} points{total})")


@app.command()
@user_errors
def wind(
    config: ConfigArg,
    output: Annotated[Path, _output_option("Wind-field file (HDF5).")] = Path("results/wind.h5"),
    set_: SetOption = None,
) -> None:
    """Generate the turbulent wind field a run of CONFIG drives through (wind.turbulence)."""
    case = _load(config, set_)
    if case.config.wind.turbulence is None:
        raise ConfigError(f"{config}: wind.turbulence: null; this config has no turbulent wind to generate")
    _check_output(output, _config_inputs(config, case.raw))
    with _naming(config):
        fld = case.wind_field()
    case.write(fld, output)
    typer.echo(f"wrote {output}: {fld.u.shape[0]} points x {fld.u.shape[1]} times, "
               f"u* = {fld.u_star:.3f} m/s, std u = {fld.u.std():.3f} m/s, std w = {fld.w.std():.3f} m/s")


@app.command()
@user_errors
def road(
    config: ConfigArg,
    output: Annotated[Path, _output_option("Road file (HDF5).")] = Path("results/road.h5"),
    set_: SetOption = None,
) -> None:
    """Generate the road roughness a run of CONFIG drives on."""
    case = _load(config, set_)
    _check_output(output, _config_inputs(config, case.raw))
    grid = case.road()
    case.write(grid, output)
    typer.echo(f"wrote {output}: {grid.ny} lines x {grid.nx} points, std z = {1000 * grid.z.std():.2f} mm")


@app.command()
@user_errors
def vehicles(as_json: Annotated[bool, typer.Option("--json", help="Machine-readable JSON, with every parameter.")] = False,
             long: Annotated[bool, typer.Option("--long", help="Also where every preset's and coefficient set's "
                                                "values come from.")] = False,
             ) -> None:
    """List the packaged vehicle presets (vehicle.source) with their dimensions and their own coefficient sets
    (aerodynamics); --long adds the sources of both."""
    import json
    import textwrap

    from ..config.catalogue import vehicle_presets
    from ..presentation.tables import format_table

    presets = vehicle_presets()
    if as_json:
        typer.echo(json.dumps(presets, indent=2))
        return
    rows = [[v["name"], f"{v['total_mass']:.0f}", f"{v['wheelbase']:.2f}", f"{v['track']:.2f}", f"{v['cg_height']:.2f}",
             f"{v['reference_area']:.2f}", f"{v['reference_length']:.2f}",
             " / ".join(v["aerodynamics"][k]["set"] for k in ("vehicle", "vehicle_on_deck"))]
            for v in presets]
    typer.echo(format_table(["preset", "mass [kg]", "wheelbase [m]", "track [m]", "cg height [m]", "area [m^2]",
                             "length [m]", "coefficients (ground/deck)"], rows))
    sets = {}
    for v in presets:
        for entry in v["aerodynamics"].values():
            sets.setdefault(entry["set"], entry["source"])
    if long:
        def sources(title: str, items) -> None:
            typer.echo(f"\n{title}:")
            for name, source in items:
                typer.echo(textwrap.fill(source, width=100, initial_indent=f"  {name}: ", subsequent_indent="    ",
                                         break_on_hyphens=False))

        sources("sources of the presets", [(v["name"], v["source"]) for v in presets])
        sources("coefficient sets (aerodynamics.vehicle / aerodynamics.vehicle_on_deck when a config names none)",
                sets.items())
    else:
        typer.echo("\n" + textwrap.fill(f"coefficient sets (aerodynamics.vehicle / aerodynamics.vehicle_on_deck when a "
                                        f"config names none): {', '.join(sets)}; `cw vehicles --long` gives where "
                                        "every value comes from", width=100, break_on_hyphens=False))
    typer.echo(textwrap.fill("a config takes one as `vehicle: {source: NAME}`, or the path of a vehicle file "
                             "(docs/presets.md); `aerodynamics:` keys in the config win over the vehicle's own sets",
                             width=100, break_on_hyphens=False))
    from ..vehicle.articulated.model import articulated_summary

    typer.echo("\n" + textwrap.fill("articulated lorries (docs/articulated.md; `vehicle: {source: NAME}` as any "
                                    "vehicle, the trailer's sets in aerodynamics.trailer / trailer_on_deck; not yet in "
                                    "traffic): " + "; ".join(articulated_summary()), width=100,
                                    break_on_hyphens=False))


@app.command()
@user_errors
def show(
    file: Annotated[Path, typer.Argument(help="A cw results file (HDF5).", show_default=False)],
    as_json: Annotated[bool, typer.Option("--json", help="Machine-readable JSON.")] = False,
) -> None:
    """Print what a results file holds: provenance and tables."""
    from ..presentation.show import load_for_show, show_json, show_text

    data = load_for_show(file)
    typer.echo(show_json(data) if as_json else show_text(data), nl=not as_json)


@app.command()
@user_errors
def plot(
    file: Annotated[Path, typer.Argument(help="A cw results file (HDF5).", show_default=False)],
    output: Annotated[Path, typer.Option("-o", "--output", help="Folder for the PNG figures.")] = Path("results/figures"),
) -> None:
    """Draw PNG figures of a results file (a run, a sweep, a wind field, a road, bridge modes, a bridge run or a
    traffic run)."""
    from ..plot import plot_file

    if output.exists() and not output.is_dir():
        raise ConfigError(f"{output}: output path is not a folder")
    for path in plot_file(file, output):
        typer.echo(f"wrote {path}")


@bridge_app.command("modes")
@user_errors
def bridge_modes_cmd(
    config: ConfigArg,
    output: Annotated[Path, _output_option("Modes file (HDF5).")] = Path("results/modes.h5"),
    count: Annotated[int | None, typer.Option("-n", "--count", help="Modes to compute; default bridge.n_modes.")] = None,
    as_json: Annotated[bool, typer.Option("--json", help="Print a JSON list of {index, frequency_hz, type}.")] = False,
    set_: SetOption = None,
) -> None:
    """Natural frequencies and mode shapes of the config's bridge."""
    case = _load(config, set_)
    if case.config.bridge is None:
        raise ConfigError(f"{config}: bridge: null; this config has no bridge")
    if count is not None and count < 1:
        raise ConfigError(f"--count: must be at least 1, got {count}")
    _check_output(output, _config_inputs(config, case.raw))
    with _naming(config):
        modes = case.bridge_modes(count)
    case.write(modes, output)
    rows = [{"index": i + 1, "frequency_hz": float(f), "type": t}
            for i, (f, t) in enumerate(zip(modes.frequencies_hz, modes.types, strict=True))]
    if as_json:
        import json

        typer.echo(json.dumps(rows, indent=1))
        return
    from ..presentation.tables import format_table

    typer.echo(format_table(["mode", "frequency [Hz]", "type"], [[r["index"], r["frequency_hz"], r["type"]] for r in rows]))
    typer.echo(f"wrote {output}")


@bridge_app.command("export")
@user_errors
def bridge_export_cmd(
    config: ConfigArg,
    format_: Annotated[ExportFormat, typer.Option("--format", help="Export format: opensees (a standalone OpenSeesPy "
                                                  "script).")] = ExportFormat.opensees,
    output: Annotated[Path, _output_option("Output file.")] = Path("results/model.py"),
    count: Annotated[int, typer.Option("-n", "--count", help="Modes the script's eigen analysis computes.")] = 10,
    polar: Annotated[PolarMass, typer.Option("--polar", help="Beams' polar mass in OpenSees.")] = PolarMass.lumped,
    set_: SetOption = None,
) -> None:
    """Write the config's bridge model for another FE code (opensees: prints 'FREQ <i> <hz>')."""
    from ..bridge.generator import cable_stayed_layout
    from ..bridge.modes import fe_model
    from ..bridge.opensees import POLAR_MASS, export_opensees
    from ..bridge.user_files import read_fe_file

    format_, polar = format_.value, polar.value  # the library takes the names
    if format_ != "opensees":
        raise ConfigError(f"--format: unknown format {format_!r}; known: opensees")
    if polar not in POLAR_MASS:
        raise ConfigError(f"--polar: must be one of {', '.join(POLAR_MASS)}, got {polar!r}")
    spec = _load(config, set_)
    case = spec.config
    if case.bridge is None:
        raise ConfigError(f"{config}: bridge: null; this config has no bridge")
    if case.bridge.model.kind == "modes_file":
        raise ConfigError(f"{config}: bridge.model: a modes_file bridge has no FE model to export")
    _check_output(output, _config_inputs(config, spec.raw))
    with _naming(config):
        if case.bridge.model.kind == "fe_file":
            layout, _ = read_fe_file(case.bridge.model, config.parent)
        else:
            layout = cable_stayed_layout(case.bridge.model)
        model = fe_model(layout)
    try:
        export_opensees(model, output, n_modes=count, polar=polar, title=f"{config} (config sha256 {spec.sha256})")
    except ValueError as exc:
        raise ConfigError(f"--count: {exc}") from None
    if case.bridge.lumped_mass:
        typer.echo("note: bridge.lumped_mass is true; the export uses consistent masses", err=True)
    typer.echo(f"wrote {output}")


@study_app.command("run")
@user_errors
def study_run(
    study: Annotated[Path, typer.Argument(help="A study file studies/NAME.yaml.", show_default=False)],
    jobs: Annotated[int, typer.Option("-j", "--jobs", help="Parallel workers: N, or 0 / -1 for all cores, -2 for all "
                                      "but one (joblib's convention).")] = 0,
) -> None:
    """Run a thesis reproduction study and write its results note studies/NAME.md."""
    from ..study.runner import run_study

    note = run_study(study, jobs=jobs)
    typer.echo(f"wrote {note}")


@study_app.command("check")
@user_errors
def study_check(
    study: Annotated[Path, typer.Argument(help="A study file studies/NAME.yaml.", show_default=False)],
    jobs: Annotated[int, typer.Option("-j", "--jobs", help="Parallel workers: N, or 0 / -1 for all cores, -2 for all "
                                      "but one (joblib's convention).")] = 0,
) -> None:
    """Run a study and compare it with its committed reference summary; exit 1 on a regression."""
    from ..study.runner import check_study

    problems = check_study(study, jobs=jobs)
    if problems:
        typer.echo(f"{study}: {len(problems)} regressions against {study.with_name(study.stem + '.reference.json')}:")
        for p in problems:
            typer.echo(f"  {p}")
        raise typer.Exit(1)
    typer.echo(f"{study}: matches its reference")


@app.command()
def version() -> None:
    """Print the version."""
    typer.echo(__version__)


@aero_app.command("fit")
@user_errors
def aero_fit(
    table: Annotated[Path, typer.Argument(help="CSV table of coefficients (docs/presets.md).", show_default=False)],
    output: Annotated[Path, _output_option("Fitted file (YAML).")] = Path("coefficients.yaml"),
    model: Annotated[FitModel, typer.Option("--model", help="cubic (C_i against yaw, 4.43) or gaussian (shielding "
                                            "ratios against position, 8.8).")] = FitModel.cubic,
    peaks: Annotated[int, typer.Option("--peaks", help="Gaussian peaks per component (gaussian model).")] = 3,
    ratios: Annotated[bool, typer.Option("--ratios/--coefficients", help="The gaussian table holds shielding "
                                         "ratios already (else coefficients, normalised by the end values).")] = False,
    plot: Annotated[bool, typer.Option("--plot", help="Also draw fit against data next to the output (PNG).")] = False,
) -> None:
    """Fit a coefficient set (cubic in yaw) or a tower shielding set (Gaussian multi-peak) to a table."""
    import yaml

    from ..aerodynamics.fitting import TableError, fit_cubic_table, fit_gaussian_table, plot_fit
    from ..atomic import write_text_atomic
    from ..config.models import CoefficientSet
    from ..config.towers import ShieldingSet

    model = model.value
    if model not in ("cubic", "gaussian"):
        raise ConfigError(f"--model: must be cubic or gaussian, got {model!r}")
    if not table.is_file():
        raise ConfigError(f"{table}: file not found")
    _check_output(output, [table])
    try:
        result = fit_cubic_table(table) if model == "cubic" else fit_gaussian_table(table, peaks, ratios)
        schema = CoefficientSet if model == "cubic" else ShieldingSet
        schema.model_validate(result.document)  # the file must plug into a config as it is
    except TableError as exc:
        raise ConfigError(str(exc)) from None
    except ValueError as exc:
        raise ConfigError(f"{table}: the fitted set is not valid: {exc}") from None
    header = (f"# fitted by `cw aero fit {table.name} --model {model}`; r.m.s. and largest residual per component:\n"
              + "".join(f"#   {name}: {rms:.4g}, {mx:.4g}\n" for name, rms, mx in result.residuals))
    write_text_atomic(output, header + yaml.safe_dump(result.document, sort_keys=False, default_flow_style=None,
                                                      width=110))
    typer.echo(f"wrote {output} ({'coefficient set' if model == 'cubic' else 'tower shielding set'})")
    typer.echo("component  rms residual  max |residual|")
    for name, rms, mx in result.residuals:
        typer.echo(f"{name:<9}  {rms:12.4g}  {mx:14.4g}")
    if plot:
        png = output.with_suffix(".png")
        try:
            plot_fit(result, png, f"{table.name}: {model} fit")
        except ImportError:
            raise ConfigError("--plot needs matplotlib: pip install 'crosswind_cli[plot]'") from None
        typer.echo(f"wrote {png}")


def check_environment(env=None) -> str | None:
    """What is wrong with the environment variables cw's libraries read at their first use
    (Numba's thread count and cache folder), as a message; None when nothing is."""
    env = os.environ if env is None else env
    threads = env.get("NUMBA_NUM_THREADS")
    if threads is not None:
        text = threads.strip()
        if not text.isdigit() or int(text) < 1:
            return (f"NUMBA_NUM_THREADS={threads!r}: must be a whole number of 1 or more (the threads Numba may "
                    "use); unset it or give one")
    return None


def main() -> None:
    problem = check_environment()
    if problem is not None:
        typer.echo(f"error: {problem}", err=True)
        raise SystemExit(2)
    app()


if __name__ == "__main__":
    main()
