"""Finite-element model of the bridge (thesis 6.3): container, assembly, constraints, eigen-solution.

Thesis 6.3: spatial beams (6 DOFs per node) for deck, towers and piers, bars (3 DOFs per
node) for the stay cables, lumped or consistent mass, assembled in the global system into
``K_b`` and ``M_b`` of equation (6.11). Every node carries six global DOFs
``ux, uy, uz, rx, ry, rz`` (global DOF ``6 node + k``); the bar elements only add to the
translations, so a node that only bars reach must have its rotations supported or be a
rigid-link slave (a cable anchor linked to the deck's shear-centre node, for instance).

Constraints are applied exactly by a transformation ``u_full = T q`` (the transformation
method of multipoint constraints, Cook, Malkus, Plesha and Witt 2002, *Concepts and
Applications of Finite Element Analysis*, 4th ed., ch. 9): supported DOFs are dropped, and a
rigid-link slave follows its master's rigid-body motion ``u_s = u_m + theta_m x r_ms``, ``theta_s = theta_m``
(``r_ms = x_s - x_m``), so the reduced matrices are ``K_r = T^T K T``, ``M_r = T^T M T`` and
a load ``F`` on the full DOFs reduces to ``T^T F`` (a force on a slave arrives at its master
as the same force plus its moment ``r_ms x F``). No penalty springs are used.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from .elements import (
    DOF_NAMES,
    beam_local_axes_batch,
    beam_mass_local_batch,
    beam_stiffness_local_batch,
)

__all__ = [
    "BarSection",
    "BeamSection",
    "DofMap",
    "FEModel",
    "assemble",
    "assemble_global",
    "solve_modes",
]


@dataclass(frozen=True)
class BeamSection:
    """Beam cross-section (SI).

    Attributes
    ----------
    E, G : float
        Young's and shear moduli [Pa].
    A : float
        Area [m^2].
    Iy, Iz : float
        Second moments about local y and z [m^4] (``Iz``: bending in the local x-y plane;
        with the default reference vector global Z, local y is vertical for a horizontal
        element, so ``Iz`` is a deck's vertical-bending inertia and ``Iy`` its lateral one).
    J : float
        St Venant torsion constant [m^4].
    rho_A : float
        Mass per length [kg/m], non-structural mass included.
    rho_J : float
        Polar mass moment of inertia per length about the element axis [kg m^2/m].

    References
    ----------
    Thesis 6.3 (spatial beam elements of the deck, towers and piers).
    """

    E: float
    G: float
    A: float
    Iy: float
    Iz: float
    J: float
    rho_A: float
    rho_J: float


@dataclass(frozen=True)
class BarSection:
    """Bar (cable) section (SI).

    Attributes
    ----------
    E : float
        Modulus [Pa], e.g. the Ernst equivalent modulus of a stay
        (:func:`~crosswind_cli.bridge.elements.ernst_modulus`).
    A : float
        Area [m^2].
    rho_A : float
        Mass per length [kg/m].

    References
    ----------
    Thesis 6.3 (bar elements with three translational DOFs per node for the cables).
    """

    E: float
    A: float
    rho_A: float


def _section(obj, cls):
    if isinstance(obj, cls):
        return obj
    if isinstance(obj, Mapping):
        return cls(**obj)
    return cls(*obj)


@dataclass
class FEModel:
    """Geometry, elements, sections and constraints of a frame-and-cable model (SI).

    Attributes
    ----------
    nodes : ndarray (n_nodes, 3)
        Global coordinates [m]. Node ``k`` owns global DOFs ``6k .. 6k+5``.
    beams : ndarray (n_beams, 2) of int
        Node pairs (i, j) of the beam elements; local x runs from i to j.
    beam_section : ndarray (n_beams,) of int
        Index into ``beam_sections`` per beam (default: all 0).
    beam_ref : ndarray (n_beams, 3), optional
        Reference vector per beam (global; local y lies in the plane of the element and the
        reference). A zero row, or ``None`` for all, selects the default (global Z, global X
        for vertical elements).
    bars : ndarray (n_bars, 2) of int
        Node pairs of the bar (truss, cable) elements.
    bar_section : ndarray (n_bars,) of int
        Index into ``bar_sections`` per bar (default: all 0).
    bar_tension : ndarray (n_bars,), optional
        Axial force per bar [N] (tension > 0) whose geometric stiffness is added to K
        (e.g. the dead-load tension of the stays). ``None``: no geometric stiffness.
    beam_sections : list of BeamSection
        (or mappings / tuples in the field order E, G, A, Iy, Iz, J, rho_A, rho_J).
    bar_sections : list of BarSection
        (or mappings / tuples E, A, rho_A).
    supports : list of (node, 6 bools)
        Fixed DOFs (ux, uy, uz, rx, ry, rz) per node; several entries for one node combine.
    rigid_links : list of (master, slave)
        The slave's six DOFs follow the master's rigid-body motion. A master may itself be a
        slave (chains resolve to the root master); a slave must not be supported.
    point_masses : list of (node, mass) or (node, mass, inertia)
        Mass [kg] on the node's translations; optional rotary inertia [kg m^2] about the
        global axes through the node, as (Jx, Jy, Jz) or a full 3 x 3 tensor.

    References
    ----------
    Thesis 6.3 (spatial beams for deck, towers and piers; bars for the cables).
    """

    nodes: np.ndarray
    beams: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    beam_section: np.ndarray | None = None
    beam_ref: np.ndarray | None = None
    bars: np.ndarray = field(default_factory=lambda: np.zeros((0, 2), dtype=np.int64))
    bar_section: np.ndarray | None = None
    bar_tension: np.ndarray | None = None
    beam_sections: Sequence[BeamSection] = field(default_factory=list)
    bar_sections: Sequence[BarSection] = field(default_factory=list)
    supports: Sequence[tuple[int, Sequence[bool]]] = field(default_factory=list)
    rigid_links: Sequence[tuple[int, int]] = field(default_factory=list)
    point_masses: Sequence[tuple] = field(default_factory=list)

    def __post_init__(self):
        self.nodes = np.asarray(self.nodes, dtype=float).reshape(-1, 3)
        self.beams = np.asarray(self.beams, dtype=np.int64).reshape(-1, 2)
        self.bars = np.asarray(self.bars, dtype=np.int64).reshape(-1, 2)
        nb, nc = len(self.beams), len(self.bars)
        self.beam_section = (np.zeros(nb, dtype=np.int64) if self.beam_section is None
                             else np.asarray(self.beam_section, dtype=np.int64).reshape(nb))
        self.bar_section = (np.zeros(nc, dtype=np.int64) if self.bar_section is None
                            else np.asarray(self.bar_section, dtype=np.int64).reshape(nc))
        if self.beam_ref is not None:
            self.beam_ref = np.broadcast_to(np.asarray(self.beam_ref, dtype=float), (nb, 3)).copy()
        if self.bar_tension is not None:
            self.bar_tension = np.broadcast_to(np.asarray(self.bar_tension, dtype=float), (nc,)).copy()
        self.beam_sections = [_section(s, BeamSection) for s in self.beam_sections]
        self.bar_sections = [_section(s, BarSection) for s in self.bar_sections]

    @property
    def n_nodes(self) -> int:
        """Number of nodes [-]."""
        return len(self.nodes)

    @property
    def n_dofs(self) -> int:
        """Number of full (unconstrained) DOFs, six per node [-]."""
        return 6 * len(self.nodes)

    def validate(self) -> None:
        """Check the model's indices, elements and sections.

        Raises
        ------
        ValueError
            On a node index out of range, an element joining a node to itself, a section
            index out of range, a support that is not a node and six booleans, or a point
            mass on an unknown node.
        """
        n = self.n_nodes
        for name, conn, sec, secs in (("beam", self.beams, self.beam_section, self.beam_sections),
                                      ("bar", self.bars, self.bar_section, self.bar_sections)):
            if len(conn) == 0:
                continue
            if conn.min() < 0 or conn.max() >= n:
                raise ValueError(f"{name} node index out of range 0..{n - 1}")
            same = np.flatnonzero(conn[:, 0] == conn[:, 1])
            if same.size:
                raise ValueError(f"{name}s {same.tolist()} join a node to itself")
            if sec.min() < 0 or sec.max() >= len(secs):
                raise ValueError(f"{name} section index out of range (have {len(secs)} sections)")
        for node, fixed in self.supports:
            if not 0 <= node < n or len(fixed) != 6:
                raise ValueError(f"support {node, fixed}: need a node index and 6 booleans")
        for pm in self.point_masses:
            if not 0 <= int(pm[0]) < n:
                raise ValueError(f"point mass on unknown node {pm[0]}")


@dataclass
class DofMap:
    """Map between the full DOFs (6 per node) and the reduced (independent, free) DOFs.

    Attributes
    ----------
    n_nodes : int
        Number of nodes [-].
    T : scipy.sparse.csr_matrix (6 n_nodes, n_reduced)
        ``u_full = T @ q``; supported DOFs are zero rows, slave DOFs rows of the rigid-body
        map, independent free DOFs unit rows.
    free : ndarray (n_reduced,) of int
        Global DOF index (``6 node + k``) of each reduced DOF, ascending.
    K_full, M_full : scipy.sparse.csr_matrix (6 n_nodes, 6 n_nodes)
        The unconstrained global matrices.
    """

    n_nodes: int
    T: scipy.sparse.csr_matrix
    free: np.ndarray
    K_full: scipy.sparse.csr_matrix
    M_full: scipy.sparse.csr_matrix

    @property
    def n_reduced(self) -> int:
        """Number of reduced (independent, free) DOFs [-]."""
        return len(self.free)

    def index(self, node: int, dof) -> int:
        """Reduced index of one DOF of a node.

        Parameters
        ----------
        node : int
            Node index.
        dof : int or str
            DOF 0..5 or its name 'ux', 'uy', 'uz', 'rx', 'ry', 'rz'.

        Returns
        -------
        int
            Position of the DOF in the reduced vectors and matrices.

        Raises
        ------
        KeyError
            If the DOF is supported or belongs to a rigid-link slave.
        """
        k = DOF_NAMES.index(dof) if isinstance(dof, str) else int(dof)
        g = 6 * int(node) + k
        pos = np.searchsorted(self.free, g)
        if pos < len(self.free) and self.free[pos] == g:
            return int(pos)
        raise KeyError(f"node {node} {DOF_NAMES[k]} is not an independent free DOF")

    def expand(self, q) -> np.ndarray:
        """Full DOF vector(s) ``T @ q`` from reduced ones.

        Parameters
        ----------
        q : array_like, shape (n_reduced,) or (n_reduced, m)
            Reduced displacements [m, rad] (or any quantity per DOF, e.g. mode shapes).

        Returns
        -------
        ndarray, shape (6 n_nodes,) or (6 n_nodes, m)
            Full DOF values, in the unit of ``q``; supported DOFs are zero.
        """
        return self.T @ np.asarray(q)

    def reduce(self, f_full) -> np.ndarray:
        """Reduced load ``T^T f`` from a full nodal load vector.

        Parameters
        ----------
        f_full : array_like, shape (6 n_nodes,) or (6 n_nodes, m)
            Nodal forces [N] and moments [N m] on the full DOFs.

        Returns
        -------
        ndarray, shape (n_reduced,) or (n_reduced, m)
            Loads on the reduced DOFs [N, N m]; a force on a slave arrives at its master with
            its moment ``r_ms x F``.
        """
        return self.T.T @ np.asarray(f_full)

    def nodal(self, q) -> np.ndarray:
        """Full displacements per node from reduced ones.

        Parameters
        ----------
        q : array_like, shape (n_reduced,) or (n_reduced, m)
            Reduced displacements [m, rad].

        Returns
        -------
        ndarray, shape (n_nodes, 6) or (n_nodes, 6, m)
            ux, uy, uz [m] and rx, ry, rz [rad] of every node.
        """
        u = self.expand(q)
        return u.reshape((self.n_nodes, 6) + u.shape[1:])


def _coo(blocks, dofs, n):
    """Sparse (n, n) CSR from element blocks (ne, d, d) and their DOF indices (ne, d)."""
    d = dofs.shape[1]
    rows = np.broadcast_to(dofs[:, :, None], (len(dofs), d, d)).ravel()
    cols = np.broadcast_to(dofs[:, None, :], (len(dofs), d, d)).ravel()
    return scipy.sparse.coo_matrix((blocks.ravel(), (rows, cols)), shape=(n, n)).tocsr()


def _rotate12(R, Kl):
    """T Kl T^T for T = blockdiag(R^T x 4): (ne, 12, 12)."""
    ne = len(R)
    K5 = Kl.reshape(ne, 4, 3, 4, 3)
    return np.einsum("nki,nakbl,nlj->naibj", R, K5, R, optimize=True).reshape(ne, 12, 12)


def assemble_global(model: FEModel, lumped: bool = False):
    """Global stiffness and mass (6 DOFs per node, no constraints), CSR.

    Parameters
    ----------
    model : FEModel
        Nodes [m], elements and sections (SI); validated first.
    lumped : bool
        Lumped (HRZ beams, half-and-half bars) instead of consistent mass.

    Returns
    -------
    K, M : scipy.sparse.csr_matrix (6 n_nodes, 6 n_nodes)
        Stiffness [N/m, N, N m] and mass [kg, kg m, kg m^2]; bars add the geometric
        stiffness of ``model.bar_tension`` when given.

    Raises
    ------
    ValueError
        On an invalid model (:meth:`FEModel.validate`) or an element of zero length.

    References
    ----------
    Thesis 6.3 (K_b and M_b of equation 6.11, consistent or lumped mass); element matrices
    after Przemieniecki (1968) and McGuire, Gallagher and Ziemian (2000), see
    :mod:`crosswind_cli.bridge.elements`.
    """
    model.validate()
    n = model.n_dofs
    nodes = model.nodes
    k_parts, m_parts = [], []

    if len(model.beams):
        i, j = model.beams[:, 0], model.beams[:, 1]
        R, L = beam_local_axes_batch(nodes[i], nodes[j], model.beam_ref)
        props = np.array([[s.E, s.G, s.A, s.Iy, s.Iz, s.J, s.rho_A, s.rho_J]
                          for s in model.beam_sections])[model.beam_section]
        Kl = beam_stiffness_local_batch(*props[:, :6].T, L)
        Ml = beam_mass_local_batch(props[:, 6], props[:, 7], L, lumped)
        dofs = np.concatenate([6 * i[:, None] + np.arange(6), 6 * j[:, None] + np.arange(6)], axis=1)
        k_parts.append(_coo(_rotate12(R, Kl), dofs, n))
        m_parts.append(_coo(_rotate12(R, Ml), dofs, n))

    if len(model.bars):
        i, j = model.bars[:, 0], model.bars[:, 1]
        d = nodes[j] - nodes[i]
        L = np.linalg.norm(d, axis=1)
        if np.any(L <= 0):
            raise ValueError(f"bars of zero length: {np.flatnonzero(L <= 0).tolist()}")
        e = d / L[:, None]
        props = np.array([[s.E, s.A, s.rho_A] for s in model.bar_sections])[model.bar_section]
        ee = e[:, :, None] * e[:, None, :]
        k3 = (props[:, 0] * props[:, 1] / L)[:, None, None] * ee
        if model.bar_tension is not None:
            k3 = k3 + (model.bar_tension / L)[:, None, None] * (np.eye(3) - ee)
        sign = np.array([[1.0, -1.0], [-1.0, 1.0]])
        ke = (sign[None, :, None, :, None] * k3[:, None, :, None, :]).reshape(-1, 6, 6)
        mass = props[:, 2] * L
        if lumped:
            me = 0.5 * mass[:, None, None] * np.eye(6)
        else:
            me = mass[:, None, None] / 6.0 * np.kron([[2.0, 1.0], [1.0, 2.0]], np.eye(3))
        dofs = np.concatenate([6 * i[:, None] + np.arange(3), 6 * j[:, None] + np.arange(3)], axis=1)
        k_parts.append(_coo(ke, dofs, n))
        m_parts.append(_coo(me, dofs, n))

    if model.point_masses:
        blocks, dofs = [], []
        for pm in model.point_masses:
            node, mass = int(pm[0]), float(pm[1])
            b = np.zeros((6, 6))
            b[:3, :3] = mass * np.eye(3)
            if len(pm) > 2 and pm[2] is not None:
                inertia = np.asarray(pm[2], dtype=float)
                b[3:, 3:] = np.diag(inertia) if inertia.shape == (3,) else inertia.reshape(3, 3)
            blocks.append(b)
            dofs.append(6 * node + np.arange(6))
        m_parts.append(_coo(np.array(blocks), np.array(dofs), n))

    K = sum(k_parts, scipy.sparse.csr_matrix((n, n)))
    M = sum(m_parts, scipy.sparse.csr_matrix((n, n)))
    return K.tocsr(), M.tocsr()


def _roots(model: FEModel):
    """Root master and slave flag per node from the rigid links (chains resolved)."""
    n = model.n_nodes
    parent = np.arange(n)
    for master, slave in model.rigid_links:
        master, slave = int(master), int(slave)
        if not (0 <= master < n and 0 <= slave < n) or master == slave:
            raise ValueError(f"rigid link ({master}, {slave}): need two distinct existing nodes")
        if parent[slave] != slave:
            raise ValueError(f"node {slave} is the slave of two rigid links")
        parent[slave] = master
    root = parent.copy()
    for _ in range(n):
        nxt = parent[root]
        if np.array_equal(nxt, root):
            break
        root = nxt
    else:
        raise ValueError("rigid links form a cycle")
    if not np.array_equal(parent[root], root):
        raise ValueError("rigid links form a cycle")
    return root, root != np.arange(n)


def _constraint_transformation(model: FEModel):
    """T (6n, n_red) and the free global DOFs, from supports and rigid links."""
    n = model.n_nodes
    root, is_slave = _roots(model)
    fixed = np.zeros((n, 6), dtype=bool)
    for node, flags in model.supports:
        fixed[int(node)] |= np.asarray(flags, dtype=bool)
    bad = np.flatnonzero(is_slave & fixed.any(axis=1))
    if bad.size:
        raise ValueError(f"rigid-link slave nodes {bad.tolist()} are supported; support their master")
    independent = (~is_slave[:, None]) & (~fixed)
    free = np.flatnonzero(independent.ravel())
    col = -np.ones(6 * n, dtype=np.int64)
    col[free] = np.arange(len(free))

    rows = [free]
    cols = [np.arange(len(free))]
    vals = [np.ones(len(free))]
    slaves = np.flatnonzero(is_slave)
    if slaves.size:
        masters = root[slaves]
        r = model.nodes[slaves] - model.nodes[masters]
        B = np.zeros((len(slaves), 6, 6))
        B[:, np.arange(6), np.arange(6)] = 1.0
        # theta x r = -skew(r) theta
        B[:, 0, 4], B[:, 0, 5] = r[:, 2], -r[:, 1]
        B[:, 1, 3], B[:, 1, 5] = -r[:, 2], r[:, 0]
        B[:, 2, 3], B[:, 2, 4] = r[:, 1], -r[:, 0]
        rr = np.broadcast_to((6 * slaves[:, None] + np.arange(6))[:, :, None], B.shape)
        cc = np.broadcast_to(col[6 * masters[:, None] + np.arange(6)][:, None, :], B.shape)
        keep = (cc >= 0) & (B != 0)
        rows.append(rr[keep])
        cols.append(cc[keep])
        vals.append(B[keep])
    T = scipy.sparse.coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(6 * n, len(free))).tocsr()
    return T, free


def _describe(free, mask, has_mass):
    by_node: dict[int, list[str]] = {}
    for g, m in zip(free[mask], has_mass[mask], strict=True):
        by_node.setdefault(int(g) // 6, []).append(DOF_NAMES[int(g) % 6] + ("" if m else " (no mass)"))
    return "; ".join(f"node {k}: {', '.join(v)}" for k, v in sorted(by_node.items()))


def _check_stiffness(K_r, M_r, free):
    """Raise ValueError naming the nodes whose DOFs get no stiffness (a local mechanism).

    Two tests on the reduced matrices: a zero (or negative) diagonal; then, per node, the
    node's diagonal block scaled to unit diagonal must be positive definite (a principal
    submatrix of a positive-definite matrix always is), which catches e.g. a node held by
    a single bar. Rigid-body modes of an unsupported structure are not local and pass.
    """
    diag = K_r.diagonal()
    mdiag = M_r.diagonal()
    has_mass = mdiag > 0
    dead = diag <= 0
    if np.any(dead):
        raise ValueError("DOFs with no stiffness (support them, link the node rigidly to a beam "
                         "node, or connect an element): " + _describe(free, dead, has_mass))
    node = free // 6
    starts = np.flatnonzero(np.r_[True, node[1:] != node[:-1]])
    group = np.cumsum(np.r_[False, node[1:] != node[:-1]])  # node-group of each reduced DOF
    local = np.arange(len(free)) - starts[group]  # position inside its group (0..5)
    coo = K_r.tocoo()
    same = group[coo.row] == group[coo.col]
    r, c = coo.row[same], coo.col[same]
    s = 1.0 / np.sqrt(diag)
    blocks = np.zeros((len(starts), 6, 6))
    np.add.at(blocks, (group[r], local[r], local[c]), coo.data[same] * s[r] * s[c])
    sizes = np.diff(np.r_[starts, len(free)])
    pad = np.arange(6)[None, :] >= sizes[:, None]  # unused slots of nodes with fixed DOFs
    blocks[:, np.arange(6), np.arange(6)] += pad
    w, v = np.linalg.eigh(blocks)
    weak = np.zeros(len(free), dtype=bool)
    for b in np.flatnonzero(w[:, 0] < 1e-9):
        null = v[b, : sizes[b]][:, w[b] < 1e-9]  # the node's local null space
        part = (null**2).sum(axis=1)
        weak[starts[b] + np.flatnonzero(part > 0.01)] = True
    if np.any(weak):
        raise ValueError("DOFs forming a mechanism at their node (no stiffness in some direction: "
                         "support them, link the node rigidly, or add elements): "
                         + _describe(free, weak, has_mass))


def assemble(model: FEModel, lumped: bool = False):
    """Assemble the global matrices and reduce them by the supports and rigid links.

    Parameters
    ----------
    model : FEModel
    lumped : bool
        Lumped instead of consistent mass (beams: HRZ lumping; bars: half to each node).

    Returns
    -------
    K_r, M_r : scipy.sparse.csr_matrix (n_reduced, n_reduced)
        Reduced stiffness and mass, ``T^T K T`` and ``T^T M T`` (symmetrised).
    dof_map : DofMap
        ``T`` (``u_full = T q``), the free global DOFs and the full matrices.

    Raises
    ------
    ValueError
        If a reduced DOF has no stiffness, or a node's DOFs form a local mechanism (the
        message names the nodes and DOFs, and flags those without mass), or on inconsistent
        constraints (supported slave, slave of two links, cyclic links).

    References
    ----------
    Thesis 6.3. Cook, R. D., Malkus, D. S., Plesha, M. E. and Witt, R. J. (2002). *Concepts
    and Applications of Finite Element Analysis*, 4th ed., ch. 9 (multipoint constraints by
    transformation).
    """
    K, M = assemble_global(model, lumped)
    T, free = _constraint_transformation(model)
    Tt = T.T.tocsr()
    K_r = (Tt @ K @ T).tocsr()
    M_r = (Tt @ M @ T).tocsr()
    K_r = ((K_r + K_r.T) * 0.5).tocsr()
    M_r = ((M_r + M_r.T) * 0.5).tocsr()
    _check_stiffness(K_r, M_r, free)
    return K_r, M_r, DofMap(model.n_nodes, T, free, K, M)


def _factor(A, definite: bool):
    """Sparse LU of A. For a positive-definite A symmetric-mode SuperLU (diagonal pivots, AMD
    ordering of A + A^T) is stable like Cholesky: backward error ~1e-17, where the default
    partial pivoting gave ~1e-13 and visibly wrong modes on a finely meshed deck."""
    A = scipy.sparse.csc_matrix(A)
    if definite:
        return scipy.sparse.linalg.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
                                        options={"SymmetricMode": True})
    return scipy.sparse.linalg.splu(A)


def _rayleigh_ritz(K, M, X):
    """Ritz values and M-orthonormal Ritz vectors of (K, M) on the subspace spanned by X."""
    kq = X.T @ (K @ X)
    mq = X.T @ (M @ X)
    lam, y = scipy.linalg.eigh(0.5 * (kq + kq.T), 0.5 * (mq + mq.T))
    return lam, X @ y


def _relative_residuals(K, M, lam, phi, knorm):
    Kphi = K @ phi
    res = np.linalg.norm(Kphi - (M @ phi) * lam, axis=0)
    den = np.maximum(np.linalg.norm(Kphi, axis=0), 1e-8 * knorm * np.linalg.norm(phi, axis=0))
    return res / den


def solve_modes(K, M, n_modes: int, sigma: float | None = None):
    """Lowest natural frequencies and mass-normalised mode shapes of ``K phi = w^2 M phi``.

    Shift-invert Lanczos (``scipy.sparse.linalg.eigsh``, ARPACK mode 3, factorising
    ``K - sigma M``) around ``sigma`` slightly below zero, so that the lowest modes,
    near-rigid ones included, are found; then a Rayleigh-Ritz step on the converged
    subspace makes the shapes exactly M-orthonormal (``Phi^T M Phi = I``), also within
    clusters of repeated frequencies. If the residual check fails (typically: rigid-body
    modes make ``K - sigma M`` nearly singular, and the elastic modes come out polluted by
    round-off in the stiff directions), one step of subspace iteration with the well-
    conditioned shift ``-max(w^2)`` plus Rayleigh-Ritz cleans them, and the check is
    repeated. If ``n_modes >= n - 1`` the dense solver (``scipy.linalg.eigh``) is used.

    Parameters
    ----------
    K, M : sparse or dense (n, n)
        Symmetric stiffness (positive semi-definite) and mass (positive semi-definite,
        positive on the modes sought), e.g. the reduced matrices from :func:`assemble`.
    n_modes : int
        Number of modes.
    sigma : float, optional
        Shift [rad^2/s^2]; default ``-1e-3`` ((0.005 Hz x 2 pi)^2 below zero, well below the
        0.05-0.2 Hz first modes of a long-span bridge). A positive shift finds the modes
        nearest to it (indefinite factorisation with partial pivoting).

    Returns
    -------
    frequencies_hz : ndarray (n_modes,)
        Ascending natural frequencies [Hz]; a negative eigenvalue ``w^2`` (indefinite K,
        e.g. a compressive geometric stiffness) is reported as ``-sqrt(|w^2|)/(2 pi)``.
    shapes : ndarray (n, n_modes)
        Mass-normalised mode shapes (columns).

    Raises
    ------
    ValueError
        If ``n_modes`` is not in 1..n.
    RuntimeError
        If a residual ``||K phi - w^2 M phi|| / ||K phi||`` exceeds 1e-6. The residual
        cannot be evaluated more accurately than about ``eps ||K|| ||phi||``, so for modes
        with ``||K phi|| < 1e-8 ||K||_1 ||phi||`` (rigid-body modes, or modes many orders
        of magnitude softer than the stiffest DOFs, e.g. a fine mesh of a stiff tower) that
        floor replaces the denominator.

    References
    ----------
    Thesis 6.3 and 6.8 (natural frequencies and mode shapes of the bridge, Figures 6.10 to
    6.12); shift-invert Lanczos of ARPACK (Lehoucq, Sorensen and Yang 1998, *ARPACK Users'
    Guide*, SIAM) with a Rayleigh-Ritz step.
    """
    n = K.shape[0]
    if not 0 < n_modes <= n:
        raise ValueError(f"n_modes must be in 1..{n}")
    if sigma is None:
        sigma = -1e-3
    knorm = (scipy.sparse.linalg.norm(K, 1) if scipy.sparse.issparse(K)
             else np.linalg.norm(np.asarray(K), 1))
    if n_modes >= n - 1:
        Kd = K.toarray() if scipy.sparse.issparse(K) else np.asarray(K, dtype=float)
        Md = M.toarray() if scipy.sparse.issparse(M) else np.asarray(M, dtype=float)
        lam, phi = scipy.linalg.eigh(Kd, Md, subset_by_index=[0, n_modes - 1])
        rel = _relative_residuals(K, M, lam, phi, knorm)
    else:
        Ks = scipy.sparse.csc_matrix(K)
        Ms = scipy.sparse.csc_matrix(M)
        lu = _factor(Ks - sigma * Ms, definite=sigma <= 0)
        op = scipy.sparse.linalg.LinearOperator((n, n), matvec=lu.solve, dtype=float)
        v0 = np.random.default_rng(0).standard_normal(n)
        _, phi = scipy.sparse.linalg.eigsh(Ks, k=n_modes, M=Ms, sigma=sigma, which="LM", v0=v0,
                                           OPinv=op)
        lam, phi = _rayleigh_ritz(Ks, Ms, phi)
        rel = _relative_residuals(Ks, Ms, lam, phi, knorm)
        shift = -max(np.abs(lam).max(), abs(sigma))
        if np.any(rel > 1e-6) and shift < sigma:
            lu = _factor(Ks - shift * Ms, definite=True)
            lam, phi = _rayleigh_ritz(Ks, Ms, lu.solve(np.asarray(Ms @ phi)))
            rel = _relative_residuals(Ks, Ms, lam, phi, knorm)
    order = np.argsort(lam)
    lam, phi, rel = lam[order], phi[:, order], rel[order]
    if np.any(rel > 1e-6):
        bad = np.flatnonzero(rel > 1e-6)
        raise RuntimeError(f"eigen residuals too large for modes {bad.tolist()}: {rel[bad]}")
    freq = np.sign(lam) * np.sqrt(np.abs(lam)) / (2.0 * np.pi)
    return freq, phi
