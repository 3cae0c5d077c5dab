"""Export of an :class:`~crosswind_cli.bridge.assembly.FEModel` (the bridge model of thesis
6.3) as a standalone OpenSeesPy script, for an independent check of the bridge's natural
frequencies in OpenSees (McKenna, Scott and Fenves 2010, *J. Comput. Civ. Eng.* 24(1), 95-107).

:func:`export_opensees` writes plain Python (``import openseespy.opensees as ops``) that
rebuilds the model and ends with an eigen analysis printing one ``FREQ <i> <hz>`` line per
mode; :func:`run_opensees` runs such a script in a subprocess and parses the frequencies;
:func:`opensees_equivalent` is the cw model with exactly the mass distribution the script
gives OpenSees, the fair reference for a comparison.

Mapping (cw -> OpenSees), each checked by tests/verification/test_opensees_export.py:

* nodes: cw node ``k`` is OpenSees node ``k + 1``, ``model('basic', '-ndm', 3, '-ndf', 6)``.
* beams: ``elasticBeamColumn`` with ``A, E, G, J, Iy, Iz`` passed unchanged (but see the
  beam mass for ``G, J``), on a
  ``geomTransf('Linear', tag, *vecxz)`` with ``vecxz`` = cw's local z axis (``x cross y``,
  y the reference vector made perpendicular to the element). OpenSees builds its local y
  as ``vecxz cross x`` = cw's y and its z as ``x cross y`` = cw's z, so the two codes' local
  axes coincide and both read ``Iz`` as bending in the local x-y plane, ``Iy`` in x-z. One
  transformation per distinct local z axis.
* beam mass: ``'-mass', rho_A, '-cMass'`` (consistent: the same axial and Hermite bending
  matrices as cw, without the rotary inertia of bending). OpenSees's consistent matrix also
  carries a polar inertia ``rho_A J/A`` per length, consistently distributed (``ElasticBeam3d::
  getMass``, OpenSees 3.x; checked with openseespy 3.7.1), where cw has ``rho_J``. Two ways to
  make up the difference (``polar``):

  - ``"lumped"`` (default): for an element along a global axis, the rest, ``rho_J -
    rho_A J/A``, is lumped onto its nodes, half the element's share ``(rho_J - rho_A J/A)
    L/2`` at each end, on the rotation about that axis (``ops.mass``; the deck along X gets
    its polar mass on ``rx``, cross beams along Y on ``ry``). ``ops.mass`` is diagonal in
    global axes, so it cannot hold the rotary inertia ``e e^T`` of an inclined element (the
    tower legs): those, and sections whose ``rho_J`` is below ``rho_A J/A`` (nothing to
    lump), are written as in ``"consistent"``. (A massless beam, ``rho_A = 0``, gets all its
    ``rho_J`` lumped, as the diagonal of ``e e^T`` if inclined.)
  - ``"consistent"``: ``J' = rho_J A/rho_A`` and ``G' = G J/J'`` are written instead of
    ``J, G``: the torsional stiffness ``G' J' = G J`` is unchanged (so are the element's
    torques), and the element's polar inertia ``rho_A J'/A`` is cw's ``rho_J``: the mass
    matrix is cw's exactly, for any orientation.

* bars (cables): ``truss`` with an ``Elastic`` uniaxial material of the bar section's E
  (one material per distinct E), ``'-rho', rho_A, '-cMass', 1`` (cw's consistent bar mass).
* dead-load geometric stiffness (``FEModel.bar_tension``): ``corotTruss`` with an
  ``InitStressMaterial`` (stress ``N/A`` around an ``Elastic`` material) per bar. The
  corotational truss's tangent at the undeformed, pre-stressed state is ``EA/L e e^T +
  N/L (I - e e^T)``, exactly cw's elastic plus geometric bar stiffness, and the eigen
  analysis runs on that state directly, with **no static dead-load step**: cw's model is
  linearised about the dead-load configuration with the given tensions (beams without
  geometric stiffness; OpenSees's ``Linear`` transformation has none either), while a
  gravity step on this model would move the nodes and redistribute the tensions (the
  generator sizes them by tributary weight, not by form-finding), i.e. linearise about a
  different state. ``geometric_stiffness=False`` (or ``bar_tension=None``) writes plain
  ``truss`` elements: compare then with cw's model with ``bar_tension=None``.
* supports: ``fix`` (several entries of a node combined).
* rigid links: ``rigidLink('beam', master, slave)`` with the master resolved to the root
  of a chain (a rigid chain is rigid to its root, which is how cw resolves it), and
  ``constraints('Transformation')``, cw's exact transformation method.
* point masses: ``ops.mass`` with the translational mass and, of a rotary-inertia
  tensor, its diagonal (a full tensor with off-diagonal terms is refused).
* eigen: ``constraints('Transformation')``, ``numberer('RCM')``, ``eigen(n_modes)`` with
  the default (ARPACK) solver, frequencies ``sqrt(lambda)/(2 pi)`` (negative eigenvalues reported as
  ``-sqrt(|lambda|)/(2 pi)``, as cw does).

What makes the comparison fair: the stiffness matrices are the same (same elements, same
geometric stiffness, same constraints); with ``polar="lumped"`` the mass matrices differ
only in the beams' polar inertia, partly lumped in the script, consistent in cw.
:func:`opensees_equivalent` returns the cw model with that same lumping (sections with
``rho_J = rho_A J/A`` plus the nodal rotary masses the script writes), which OpenSees must
reproduce to round-off; against cw's own model the lumping moves only torsion-dominated
frequencies, by about ``(h/lambda)^2`` (element length over wavelength): 0.012 % at most
on the first ten modes of the default bridge. With ``polar="consistent"`` the reference is cw's
model itself.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

from .assembly import BeamSection, FEModel, _roots
from .elements import beam_local_axes_batch

__all__ = [
    "POLAR_MASS",
    "export_opensees",
    "opensees_equivalent",
    "parse_frequencies",
    "run_opensees",
]

POLAR_MASS = ("lumped", "consistent")
_FREQ_LINE = re.compile(r"^FREQ\s+(\d+)\s+(\S+)\s*$", re.MULTILINE)


def _f(x: float) -> str:
    """Round-trip float literal (no negative zero)."""
    return repr(float(x) + 0.0)


_J_FLOOR = 1e-12  # smallest rescaled torsion constant, relative to J (rho_J = 0)
_AXIS_TOL = 1e-9  # |e_a e_b| below which an element counts as along a global axis


def _beam_plan(model: FEModel, polar: str):
    """How each beam's torsion and polar mass go to OpenSees.

    Returns ``G, J, carried, lumps``: per beam the shear modulus and torsion constant written
    to ``elasticBeamColumn`` (their product always cw's ``G J``) and the polar mass moment
    per length the element's consistent mass then carries (``rho_A J/A``) [kg m^2/m]; and
    per node the diagonal rotary inertia (n_nodes, 3) [kg m^2] about global X, Y, Z that
    stands in for the rest of cw's ``rho_J``.
    """
    nb = len(model.beams)
    lumps = np.zeros((model.n_nodes, 3))
    if not nb:
        return np.zeros(0), np.zeros(0), np.zeros(0), lumps
    props = np.array([[s.G, s.J, s.A, s.rho_A, s.rho_J]
                      for s in model.beam_sections])[model.beam_section]
    G, J, A, rho_A, rho_J = props.T
    i, j = model.beams[:, 0], model.beams[:, 1]
    R, L = beam_local_axes_batch(model.nodes[i], model.nodes[j], model.beam_ref)
    e = R[:, 0, :]
    off = np.abs(e[:, [0, 0, 1]] * e[:, [1, 2, 2]]).max(axis=1)
    massive = (rho_A > 0) & (A > 0)
    carried = np.where(massive, rho_A * J / np.where(A > 0, A, 1.0), 0.0)
    lump = ~massive | ((polar == "lumped") & (off < _AXIS_TOL) & (rho_J >= carried))
    # elsewhere rescale J so that rho_A J'/A = rho_J, and G so that G' J' = G J
    j_new = np.where(lump, J, np.maximum(rho_J * A / np.where(massive, rho_A, 1.0), _J_FLOOR * J))
    ok = j_new > 0  # J = 0 and rho_J = 0: nothing to rescale
    g_new = np.where(lump | ~ok, G, G * J / np.where(ok, j_new, 1.0))
    j_new = np.where(ok, j_new, J)
    carried = np.where(massive, rho_A * j_new / np.where(A > 0, A, 1.0), 0.0)
    rem = np.where(lump, np.maximum(rho_J - carried, 0.0), 0.0)
    diag = (0.5 * rem * L)[:, None] * e**2  # diagonal of (rho L / 2) e e^T
    np.add.at(lumps, i, diag)
    np.add.at(lumps, j, diag)
    return g_new, j_new, carried, lumps


def _point_masses(model: FEModel) -> tuple[np.ndarray, np.ndarray]:
    """Translational mass (n_nodes,) [kg] and diagonal rotary inertia (n_nodes, 3) [kg m^2]
    of the model's point masses."""
    mass = np.zeros(model.n_nodes)
    rot = np.zeros((model.n_nodes, 3))
    for pm in model.point_masses:
        node = int(pm[0])
        mass[node] += float(pm[1])
        if len(pm) > 2 and pm[2] is not None:
            inertia = np.asarray(pm[2], dtype=float)
            if inertia.shape == (3,):
                rot[node] += inertia
            else:
                t = inertia.reshape(3, 3)
                off = t - np.diag(np.diag(t))
                if np.abs(off).max() > 1e-12 * max(np.abs(t).max(), 1e-300):
                    raise ValueError(f"point mass on node {node}: OpenSees's nodal mass is "
                                     "diagonal; a rotary inertia with off-diagonal terms "
                                     "cannot be exported")
                rot[node] += np.diag(t)
    return mass, rot


def opensees_equivalent(model: FEModel, geometric_stiffness: bool = True,
                        polar: str = "lumped") -> FEModel:
    """The cw model with the mass distribution the exported script gives OpenSees.

    Beam sections keep everything but ``rho_J``, which becomes the polar inertia OpenSees's
    consistent element carries (``rho_A J/A``, with the script's ``J``), and the remainder of
    each beam's polar mass moment sits as nodal rotary inertia (the diagonal the script
    writes with ``ops.mass``). With ``polar="consistent"`` this is cw's model itself. With
    ``geometric_stiffness=False`` the bar tensions are dropped, as in the export.

    Parameters
    ----------
    model : FEModel
        The cw model (SI).
    geometric_stiffness : bool
        Keep the bars' dead-load tensions [N] (their geometric stiffness).
    polar : {"lumped", "consistent"}
        How the beams' polar mass moment reaches OpenSees (see :func:`export_opensees`).

    Returns
    -------
    FEModel
        A new model, one beam section per beam, whose mass matrix is the script's.

    Raises
    ------
    ValueError
        If ``polar`` is not one of :data:`POLAR_MASS`.

    References
    ----------
    McKenna, F., Scott, M. H. and Fenves, G. L. (2010). Nonlinear finite-element analysis
    software architecture using object composition. *J. Comput. Civ. Eng.* 24(1), 95-107.
    """
    _check_polar(polar)
    _, _, carried, lumps = _beam_plan(model, polar)
    sections = [BeamSection(s.E, s.G, s.A, s.Iy, s.Iz, s.J, s.rho_A, float(c))
                for s, c in zip((model.beam_sections[k] for k in model.beam_section), carried,
                                strict=True)]
    extra = [(int(k), 0.0, tuple(float(v) for v in lumps[k]))
             for k in np.flatnonzero(np.any(lumps != 0, axis=1))]
    return FEModel(
        nodes=model.nodes.copy(),
        beams=model.beams.copy(),
        beam_section=np.arange(len(model.beams)),
        beam_ref=None if model.beam_ref is None else model.beam_ref.copy(),
        bars=model.bars.copy(),
        bar_section=model.bar_section.copy(),
        bar_tension=(None if model.bar_tension is None or not geometric_stiffness
                     else model.bar_tension.copy()),
        beam_sections=sections,
        bar_sections=list(model.bar_sections),
        supports=list(model.supports),
        rigid_links=list(model.rigid_links),
        point_masses=list(model.point_masses) + extra,
    )


def _check_polar(polar: str) -> None:
    if polar not in POLAR_MASS:
        raise ValueError(f"polar must be one of {POLAR_MASS}, got {polar!r}")


def export_opensees(model: FEModel, path, n_modes: int = 10, title: str = "",
                    geometric_stiffness: bool = True, polar: str = "lumped") -> None:
    """Write a standalone OpenSeesPy script that rebuilds ``model`` and prints its lowest
    ``n_modes`` natural frequencies as lines ``FREQ <i> <hz>``.

    Parameters
    ----------
    model : FEModel
        The cw model (SI units; the script keeps them).
    path : str or Path
        Output file (Python).
    n_modes : int
        Modes the script's ``eigen`` computes.
    title : str
        A line for the script's header comment.
    geometric_stiffness : bool
        Carry ``model.bar_tension`` into OpenSees as the initial stress of ``corotTruss``
        elements (see the module docstring); ``False`` writes plain ``truss`` elements.
    polar : {"lumped", "consistent"}
        How the beams' polar mass moment ``rho_J`` reaches OpenSees: ``"lumped"`` (default)
        the part beyond the element's own ``rho_A J/A`` as nodal rotary inertia, for
        elements along a global axis; ``"consistent"`` all of it in the element, by writing
        ``J' = rho_J A/rho_A`` and ``G' = G J/J'`` (same ``G J``), which reproduces cw's mass
        matrix exactly (see the module docstring).

    Raises
    ------
    ValueError
        On an invalid model (:meth:`FEModel.validate`), an unknown ``polar``, ``n_modes``
        not in ``1..`` the number of unconstrained DOFs, or a point mass with a non-diagonal
        rotary inertia.
    OutputError
        If the script cannot be written.

    References
    ----------
    Thesis 6.3 (the model checked); McKenna, Scott and Fenves (2010) (OpenSees).
    """
    model.validate()
    _check_polar(polar)
    n_modes = int(n_modes)
    root, is_slave = _roots(model)
    fixed = np.zeros((model.n_nodes, 6), dtype=bool)
    for node, flags in model.supports:
        fixed[int(node)] |= np.asarray(flags, dtype=bool)
    n_free = int((~fixed[~is_slave]).sum())
    if not 1 <= n_modes < n_free:
        raise ValueError(f"n_modes must be in 1..{n_free - 1} (OpenSees's eigen needs fewer "
                         f"modes than the {n_free} independent DOFs)")
    pm_mass, pm_rot = _point_masses(model)
    g_ops, j_ops, _, lumps = _beam_plan(model, polar)
    rot = pm_rot + lumps
    use_kg = geometric_stiffness and model.bar_tension is not None and len(model.bars) > 0

    out: list[str] = []
    w = out.append
    w('"""OpenSees model exported by crosswind_cli (cw bridge export --format opensees).')
    if title:
        w("")
        w(title.replace("\\", "\\\\").replace('"""', "'''"))
    w("")
    w(f"{model.n_nodes} nodes, {len(model.beams)} beams, {len(model.bars)} bars, "
      f"{len(model.rigid_links)} rigid links; SI units (m, kg, s, N, Pa).")
    w("cw node k is OpenSees node k + 1; beams are elements 1.., bars follow.")
    if polar == "lumped":
        w("Beam polar mass: rho_A J/A in the consistent element mass, the rest of cw's rho_J")
        w("lumped as nodal rotary inertia (rho L/2 per element end) for elements along a")
        w("global axis; inclined elements carry all of it (J, G rescaled, G J kept).")
    else:
        w("Beam polar mass: all of cw's rho_J in the consistent element mass (J rescaled).")
    if use_kg:
        w("Stays: corotTruss with InitStressMaterial (dead-load tension); the eigen analysis")
        w("runs on this pre-stressed reference state, no static step.")
    w("Prints one line 'FREQ <mode> <frequency in Hz>' per mode.")
    w('"""')
    w("")
    w("import math")
    w("")
    w("import openseespy.opensees as ops")
    w("")
    w(f"N_MODES = {n_modes}")
    w("")
    w("ops.wipe()")
    w("ops.model('basic', '-ndm', 3, '-ndf', 6)")
    w("")
    w("# nodes")
    for k, (x, y, z) in enumerate(model.nodes):
        w(f"ops.node({k + 1}, {_f(x)}, {_f(y)}, {_f(z)})")

    if len(model.beams):
        i, j = model.beams[:, 0], model.beams[:, 1]
        R, _ = beam_local_axes_batch(model.nodes[i], model.nodes[j], model.beam_ref)
        transf: dict[tuple, int] = {}
        beam_transf = np.zeros(len(model.beams), dtype=np.int64)
        w("")
        w("# beam orientations: vecxz = cw's local z axis (x cross y, y = reference vector")
        w("# made perpendicular to the element), so OpenSees's local y, z are cw's")
        lines = []
        for e, ez in enumerate(R[:, 2, :]):
            key = tuple(np.round(ez, 12) + 0.0)
            if key not in transf:
                transf[key] = len(transf) + 1
                lines.append(f"ops.geomTransf('Linear', {transf[key]}, "
                             f"{_f(ez[0])}, {_f(ez[1])}, {_f(ez[2])})")
            beam_transf[e] = transf[key]
        out.extend(lines)
        w("")
        w("# beams: elasticBeamColumn(tag, i, j, A, E, G, J, Iy, Iz, transf, '-mass', rho_A, '-cMass')")
        if np.any(j_ops != np.array([model.beam_sections[k].J for k in model.beam_section])):
            w("# (where G, J differ from cw's section they are rescaled, G J kept, so that the")
            w("# element's consistent polar inertia rho_A J / A equals cw's rho_J)")
        for e, (a, b) in enumerate(model.beams):
            s = model.beam_sections[int(model.beam_section[e])]
            g, jt = g_ops[e], j_ops[e]
            mass = f", '-mass', {_f(s.rho_A)}, '-cMass'" if s.rho_A > 0 else ""
            w(f"ops.element('elasticBeamColumn', {e + 1}, {a + 1}, {b + 1}, {_f(s.A)}, {_f(s.E)}, "
              f"{_f(g)}, {_f(jt)}, {_f(s.Iy)}, {_f(s.Iz)}, {beam_transf[e]}{mass})")

    if len(model.bars):
        w("")
        first = len(model.beams) + 1
        if use_kg:
            w("# bars: Elastic material wrapped in InitStressMaterial (stress = tension / A),")
            w("# corotTruss(tag, i, j, A, mat, '-rho', rho_A, '-cMass', 1)")
            for c, (a, b) in enumerate(model.bars):
                s = model.bar_sections[int(model.bar_section[c])]
                sigma = float(model.bar_tension[c]) / s.A
                w(f"ops.uniaxialMaterial('Elastic', {2 * c + 1}, {_f(s.E)})")
                w(f"ops.uniaxialMaterial('InitStressMaterial', {2 * c + 2}, {2 * c + 1}, {_f(sigma)})")
                w(f"ops.element('corotTruss', {first + c}, {a + 1}, {b + 1}, {_f(s.A)}, {2 * c + 2}, "
                  f"'-rho', {_f(s.rho_A)}, '-cMass', 1)")
        else:
            mats: dict[float, int] = {}
            w("# bars: truss(tag, i, j, A, mat, '-rho', rho_A, '-cMass', 1), Elastic materials")
            for c, (a, b) in enumerate(model.bars):
                s = model.bar_sections[int(model.bar_section[c])]
                if s.E not in mats:
                    mats[s.E] = len(mats) + 1
                    w(f"ops.uniaxialMaterial('Elastic', {mats[s.E]}, {_f(s.E)})")
                w(f"ops.element('truss', {first + c}, {a + 1}, {b + 1}, {_f(s.A)}, {mats[s.E]}, "
                  f"'-rho', {_f(s.rho_A)}, '-cMass', 1)")

    w("")
    w("# supports (ux, uy, uz, rx, ry, rz; 1 = fixed)")
    for k in np.flatnonzero(fixed.any(axis=1)):
        w(f"ops.fix({k + 1}, {', '.join(str(int(v)) for v in fixed[k])})")

    slaves = np.flatnonzero(is_slave)
    if slaves.size:
        w("")
        w("# rigid links (master resolved to the root of a chain)")
        for s in slaves:
            w(f"ops.rigidLink('beam', {int(root[s]) + 1}, {int(s) + 1})")

    nodes_with_mass = np.flatnonzero((pm_mass != 0) | np.any(rot != 0, axis=1))
    if nodes_with_mass.size:
        w("")
        w("# nodal masses: point masses and the lumped polar mass moment of the beams")
        w("# (mx, my, mz, Ixx, Iyy, Izz about the global axes)")
        for k in nodes_with_mass:
            m = pm_mass[k]
            w(f"ops.mass({k + 1}, {_f(m)}, {_f(m)}, {_f(m)}, {_f(rot[k, 0])}, {_f(rot[k, 1])}, "
              f"{_f(rot[k, 2])})")

    w("")
    w("# eigen analysis")
    w("ops.constraints('Transformation')")
    w("ops.numberer('RCM')")
    w("eigenvalues = ops.eigen(N_MODES)")
    w("for k, lam in enumerate(eigenvalues, start=1):")
    w("    f = math.copysign(math.sqrt(abs(lam)), lam) / (2.0 * math.pi)")
    w("    print(f'FREQ {k} {f!r}', flush=True)")
    w("ops.wipe()")
    from ..atomic import write_text_atomic

    write_text_atomic(Path(path), "\n".join(out) + "\n")


def parse_frequencies(text: str) -> np.ndarray:
    """Frequencies from the ``FREQ <i> <hz>`` lines of an exported script's output.

    Parameters
    ----------
    text : str
        The script's standard output; other lines are ignored.

    Returns
    -------
    ndarray
        Frequencies [Hz] in mode order (empty when there are none).
    """
    rows = sorted((int(i), float(f)) for i, f in _FREQ_LINE.findall(text))
    return np.array([f for _, f in rows], dtype=float)


def run_opensees(script, python: str | None = None, timeout: float = 600.0) -> np.ndarray:
    """Run an exported script in a subprocess and return its frequencies.

    Parameters
    ----------
    script : str or Path
        The script written by :func:`export_opensees`.
    python : str, optional
        Interpreter that runs it (with openseespy installed); default the current one.
    timeout : float
        Time limit [s].

    Returns
    -------
    ndarray
        Natural frequencies [Hz] in mode order.

    Raises
    ------
    RuntimeError
        If the script fails or prints no frequencies (the message carries its stderr tail),
        or prints non-finite ones.
    subprocess.TimeoutExpired
        If the script runs longer than ``timeout``.
    """
    proc = subprocess.run([python or sys.executable, str(script)], capture_output=True,
                          text=True, timeout=timeout, check=False)
    freqs = parse_frequencies(proc.stdout)
    if proc.returncode != 0 or freqs.size == 0:
        tail = "\n".join((proc.stderr or proc.stdout).strip().splitlines()[-20:])
        raise RuntimeError(f"OpenSees script {script} failed (exit {proc.returncode}):\n{tail}")
    if not np.all(np.isfinite(freqs)) or math.isnan(float(freqs.sum())):
        raise RuntimeError(f"OpenSees script {script} printed non-finite frequencies")
    return freqs
