"""The pressure Poisson equations of ISPH, solved by Jacobi-preconditioned CG as PySPH groups.

References
----------
.. [CumminsRudman1999] S. J. Cummins, M. Rudman, "An SPH projection method",
   J. Comput. Phys. 152 (1999) 584: the SPH Laplacian of the PPE, Eq. (27).
.. [Saad2003] Y. Saad, "Iterative methods for sparse linear systems", 2nd ed., SIAM
   (2003), Algorithm 9.1: the preconditioned conjugate gradient.

What is PySPH's and what is new. PySPH's ``isph.isph`` assembles the same
Cummins–Rudman matrix but solves it with SciPy's BiCGSTAB in a Python
``py_initialize`` (CPU only, global ``gid`` indices, fluids only), and
``isph.sisph`` iterates Jacobi sweeps until the pressure stops changing. Here
the PPE is solved by the Jacobi-preconditioned conjugate gradient method written
as PySPH groups (one neighbour pass per iteration, the scalar products in
``reduce``, the stopping test in ``converged``), so it runs on every backend
and stops on the true relative residual ‖b − Kp‖/‖b‖. The operator is the
Cummins–Rudman Laplacian with a coefficient density ``rhop`` (ρ for the
projection, ρ0 for the density correction, where the symmetrised
(ρⁿ/ρ0)Ω_b = m_b/ρ0 makes it exactly the same form):

.. math::

    (K p)_a = \\sum_b c_{ab}\\,(p_a - p_b), \\qquad
    c_{ab} = -\\frac{8 m_b}{(\\rho^p_a + \\rho^p_b)^2}
    \\frac{\\mathbf{r}_{ab}\\cdot\\nabla_a W_{ab}}{r_{ab}^2 + \\eta^2} \\ge 0,

i.e. K ≈ −∇·(∇p/ρ): symmetric (equal masses) and positive semi-definite, which
is what CG needs. Walls enter as zero pressure flux (homogeneous Neumann):
dummy-wall particles are not in K, and mirror ghosts (PySPH's mirror domain)
carry their original's value, which is the discrete ∂p/∂n = 0 of a mirror.
The constant null space of the Neumann problem is removed by making the
right-hand side mean-free. One fluid array per scheme (the scalar products run
over one array, its real particles on every backend: :mod:`mpsph.equations.reduction`).

Per-particle properties used by the solver: ``ps`` (the solution, warm-started
from ``p`` for the projection and from ``pc`` = p* for the density correction),
``rhs, rhop, pk`` (the CG search direction), ``rr`` (residual), ``zz``
(preconditioned residual), ``qq`` (K·pk), ``diagk, dq, rz, r2``; constants ``cg``
(r·z, α, β or the mean of b, ‖b‖, residual, iterations, 2 spare) and ``ppe``
(iterations and residual of the last projection and density solves).
"""
from math import sqrt

import numpy
from compyle.api import declare
from pysph.sph.equation import Equation

def interface_pair_density(rpa=1.0, rpb=1.0, rra=1.0, rrb=1.0, da=-1.0, db=-1.0):
    r"""The mean density along the segment from a to b (the volume form's pair density).

    .. math::

        \bar\rho_{ab} = f\rho^p_a + (1 - f)\rho^p_b, \qquad
        f = \frac{d_a}{d_a + d_b},

    f being the fraction of the segment on a's side of a plane interface that lies
    d_a and d_b from the two particles (``dint``,
    :class:`mpsph.equations.isph.PhaseInterfaceDistance`). Then p_b − p_a =
    ρ̄_ab g·r_ba for a layered hydrostatic field, so the pair weight 1/ρ̄_ab makes
    −∇p/ρ = −g on both sides (the ghost-fluid method's effective coefficient for a
    jump in 1/ρ: Liu, Fedkiw & Kang 2000, J. Comput. Phys. 160:151). The same phase
    (ρ^r_a = ρ^r_b), or a distance not found (d < 0): f = 1/2, the mean of the two.
    Symmetric in a and b (f_ba = 1 − f_ab).

    Parameters: ``rpa, rpb`` ρ^p, ``rra, rrb`` ρ^r, ``da, db`` the distances of a and
    b to the interface.
    """
    f = 0.5
    if rra != rrb and da >= 0.0 and db >= 0.0 and da + db > 0.0:
        f = da / (da + db)
    return f * rpa + (1.0 - f) * rpb


def cg_start_reduce(dst, stride, bnorm_floor):
    """The CG start's reductions: r·z to ``cg[0]``, max(‖b‖, ``bnorm_floor``) to
    ``cg[3]`` (the residual's norm), the iteration count reset; a particle with more PPE
    neighbours than the ``stride`` stored slots is an error."""
    from mpsph.equations.reduction import real_max, real_sum
    nmax = real_max(dst, 'nnz')
    if nmax > stride:
        raise RuntimeError(
            f"mpsph: a particle has {nmax} PPE neighbours, more than the "
            f"stored {stride} (raise the scheme's ppe_stride)")
    dst.cg[0] = real_sum(dst, 'rz')
    dst.cg[3] = max(numpy.sqrt(real_sum(dst, 'r2')), bnorm_floor)
    dst.cg[5] = 0.0
    if dst.gpu is not None:
        dst.gpu.push('cg')


def cg_step_length(dst):
    """The CG step length α = r·z / d·q into ``cg[1]`` (0 where d·q is not positive)."""
    from mpsph.equations.reduction import real_sum
    dq = real_sum(dst, 'dq')
    dst.cg[1] = dst.cg[0] / dq if dq > 0.0 else 0.0
    if dst.gpu is not None:
        dst.gpu.push('cg')


# length of the 'cg' constant of the fluid array: r·z, α, β (or the mean of b), ‖b‖,
# residual, iterations, 2 spare
CG_SIZE = 8


class PPEStart(Equation):
    r"""**CG start: residual r = b − K p of the warm-start guess, Jacobi preconditioner**

    Makes b mean-free first (the Neumann problem's compatibility condition:
    Σ_a (Kp)_a = 0 for any p), then

    .. math::

        r_a = b_a - \sum_b c_{ab}(p_a - p_b),\quad
        D_a = \sum_b c_{ab},\quad z_a = r_a/D_a,\quad d_a = z_a .

    ``reduce`` stores r·z and ‖b‖ in the ``cg`` constant. The mean of b is
    taken in the ``reduce`` of the right-hand-side group (``PPEMeanFreeRHS``).

    Stores the coefficients c_ab and the neighbour indices for the iteration
    (``kcoef``, ``kcol``: ``stride`` slots per particle, ``nnz`` used; more
    neighbours than slots is an error naming the scheme's ``ppe_stride``).

    With ``volume_form`` (several phases in the array, of unequal masses) the pair
    coefficient takes the particles' volumes instead of their masses,

    .. math::

        c_{ab} = -\frac{8}{(\Theta_a + \Theta_b)\,2\bar\rho_{ab}}
        \frac{\mathbf{r}_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2 + \eta^2},

    symmetric for any masses and equal to the mass form for equal ones
    (ρ = mΘ); ρ̄_ab is the pair's density along its segment
    (:func:`interface_pair_density`: the mean of the two within a phase, the
    interface placed from the particles' distances to it across one), which keeps
    the normal flux ∇p/ρ of a layered fluid continuous (mpsph's form of the
    multiphase projection, not the lecture's).

    Properties: ``d_rhs, d_rhop, d_ps, d_rr, d_zz, d_pk, d_diagk, d_rz, d_r2, d_nnz,
    d_kcoef, d_kcol, d_theta, d_rhor, d_dint``, ``s_ps, s_rhop, s_m, s_theta, s_rhor,
    s_dint``; constant ``d_cg``.
    """

    def __init__(self, dest, sources, stride, volume_form=0):
        self.stride = stride
        self.volume_form = int(volume_form)
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [interface_pair_density]

    def initialize(self, d_idx, d_rr, d_diagk, d_nnz):
        d_rr[d_idx] = 0.0
        d_diagk[d_idx] = 0.0
        d_nnz[d_idx] = 0

    def loop(self, d_idx, d_rr, d_diagk, d_ps, d_rhop, d_nnz, d_kcoef, d_kcol, d_theta,
             d_rhor, d_dint, s_idx, s_ps, s_rhop, s_m, s_theta, s_rhor, s_dint, XIJ, DWIJ,
             R2IJ, EPS):
        k = declare('int')
        rs = d_rhop[d_idx] + s_rhop[s_idx]
        rdw = XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2]
        if self.volume_form == 1:
            rs = 2.0 * interface_pair_density(d_rhop[d_idx], s_rhop[s_idx], d_rhor[d_idx],
                                              s_rhor[s_idx], d_dint[d_idx], s_dint[s_idx])
            c = -8.0 * rdw / ((d_theta[d_idx] + s_theta[s_idx]) * rs * (R2IJ + EPS))
        else:
            c = -8.0 * s_m[s_idx] * rdw / (rs * rs * (R2IJ + EPS))
        d_diagk[d_idx] += c
        d_rr[d_idx] += c * (d_ps[d_idx] - s_ps[s_idx])
        k = d_nnz[d_idx]
        if k < self.stride:
            d_kcoef[d_idx * self.stride + k] = c
            d_kcol[d_idx * self.stride + k] = s_idx
        d_nnz[d_idx] += 1

    def post_loop(self, d_idx, d_rr, d_zz, d_pk, d_diagk, d_rhs, d_rz, d_r2, d_cg):
        # rhs is made mean-free by PPEMeanFreeRHS.reduce: cg[2] holds its mean
        r = d_rhs[d_idx] - d_cg[2] - d_rr[d_idx]
        d_rhs[d_idx] = d_rhs[d_idx] - d_cg[2]
        d_rr[d_idx] = r
        z = 0.0
        if d_diagk[d_idx] > 1e-300:
            z = r / d_diagk[d_idx]
        d_zz[d_idx] = z
        d_pk[d_idx] = z
        d_rz[d_idx] = r * z
        d_r2[d_idx] = d_rhs[d_idx] * d_rhs[d_idx]

    def reduce(self, dst, t, dt):
        # imported here: the generated Cython module holds this method, not this module
        from mpsph.equations.pcg import cg_start_reduce
        cg_start_reduce(dst, self.stride, 0.0)


class PPEMeanFreeRHS(Equation):
    """**Mean of the PPE right-hand side** (stored in ``cg[2]`` for ``PPEStart``).

    No particle loop; put it alone in the group after the right-hand side.
    Properties: ``d_rhs``, ``d_r2`` (scratch); constant ``d_cg``.
    """

    def post_loop(self, d_idx, d_rhs, d_r2):
        d_r2[d_idx] = d_rhs[d_idx]

    def reduce(self, dst, t, dt):
        n = declare('object')
        s = declare('object')
        from mpsph.equations.reduction import real_count, real_sum
        s = real_sum(dst, 'r2')
        n = real_count(dst)
        dst.cg[2] = s / max(n, 1)
        if dst.gpu is not None:
            dst.gpu.push('cg')


class PPEOperatorProduct(Equation):
    r"""**CG step 1: q = K d and the step length α = r·z / d·q**

    .. math:: q_a = \sum_b c_{ab}(d_a - d_b)

    with the coefficients ``c_ab`` and neighbour indices stored by
    :class:`PPEStart` (``kcoef``, ``kcol``, ``nnz`` per particle, ``stride``
    slots): a sparse product, no kernel evaluations and no neighbour search
    inside the iteration (measured: the neighbour-loop form took 0.5 ms of an
    0.6 ms iteration on the 900-particle cavity). Sources: None.

    Properties: ``d_pk, d_qq, d_dq, d_nnz, d_kcoef, d_kcol``; constant ``d_cg``.
    """

    def __init__(self, dest, sources, stride):
        self.stride = stride
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_qq, d_pk, d_dq, d_nnz, d_kcoef, d_kcol):
        k, n, j, base = declare('int', 4)
        n = d_nnz[d_idx]
        if n > self.stride:
            n = self.stride
        base = d_idx * self.stride
        q = 0.0
        da = d_pk[d_idx]
        for k in range(n):
            j = d_kcol[base + k]
            q += d_kcoef[base + k] * (da - d_pk[j])
        d_qq[d_idx] = q
        d_dq[d_idx] = da * q

    def reduce(self, dst, t, dt):
        from mpsph.equations.pcg import cg_step_length
        cg_step_length(dst)


class PPEUpdateSolution(Equation):
    r"""**CG step 2: p += α d, r −= α q, z = r/D; β = (r·z)_new/(r·z)_old; stopping test**

    Stops (``converged``) when ‖r‖/‖b‖ < ``tolerance`` (or ‖b‖ = 0); the
    iteration count and residual go to ``cg[5]``, ``cg[4]``.

    Parameters
    ----------
    tolerance : float
        Relative residual at which the iteration stops.

    Properties: ``d_ps, d_pk, d_rr, d_qq, d_zz, d_diagk, d_rz, d_r2``; constant ``d_cg``.
    """

    def __init__(self, dest, sources, tolerance=1e-4):
        self.tolerance = tolerance
        self.res = 1.0
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_ps, d_pk, d_rr, d_qq, d_zz, d_diagk, d_rz, d_r2,
                  d_cg):
        alpha = d_cg[1]
        d_ps[d_idx] += alpha * d_pk[d_idx]
        r = d_rr[d_idx] - alpha * d_qq[d_idx]
        d_rr[d_idx] = r
        z = 0.0
        if d_diagk[d_idx] > 1e-300:
            z = r / d_diagk[d_idx]
        d_zz[d_idx] = z
        d_rz[d_idx] = r * z
        d_r2[d_idx] = r * r

    def reduce(self, dst, t, dt):
        rz = declare('object')
        r2 = declare('object')
        from mpsph.equations.reduction import real_sum
        rz = real_sum(dst, 'rz')
        r2 = real_sum(dst, 'r2')
        dst.cg[2] = 0.0
        if dst.cg[0] > 0.0:
            dst.cg[2] = rz / dst.cg[0]
        dst.cg[0] = rz
        self.res = 0.0
        if dst.cg[3] > 0.0:
            self.res = numpy.sqrt(r2) / dst.cg[3]
        dst.cg[4] = self.res
        dst.cg[5] += 1.0
        if dst.gpu is not None:
            dst.gpu.push('cg')

    def converged(self):
        return 1.0 if self.res < self.tolerance else -1.0


class PPEUpdateDirection(Equation):
    r"""**CG step 3: d = z + β d**

    Properties: ``d_pk, d_zz``; constant ``d_cg``.
    """

    def post_loop(self, d_idx, d_pk, d_zz, d_cg):
        d_pk[d_idx] = d_zz[d_idx] + d_cg[2] * d_pk[d_idx]


class MirrorGhostCopy(Equation):
    r"""**Mirror ghosts take their original's pressure, CG direction and ρ^p (∂p/∂n = 0)**

    For a ghost (tag ≠ 0) made by :class:`mpsph.domain.NoSlipMirrorDomainManager`,
    ``d_orig`` is the index of the real particle it mirrors. Put it in a group
    with ``real=False``. Properties: ``d_tag, d_orig, d_ps, d_pk, d_rhop``.
    """

    def initialize(self, d_idx, d_tag, d_orig, d_ps, d_pk, d_rhop):
        i = declare('int')
        if d_tag[d_idx] != 0:
            i = d_orig[d_idx]
            d_ps[d_idx] = d_ps[i]
            d_pk[d_idx] = d_pk[i]
            d_rhop[d_idx] = d_rhop[i]



class ExactProjectionVelocity(Equation):
    r"""**Exact projection, right-hand side part 1: U_a = m_a L_aᵀ u*_a / δt** (no loop)

    The exact projection's divergence is the adjoint of its gradient
    (:class:`ExactPPEStart`); this is the mass-weighted velocity it takes. Starts the
    solution at 0 and sets ρ^p = ρ^r. Properties: ``d_gpx, d_gpy, d_gpz, d_m, d_u, d_v,
    d_w, d_lmat, d_ps, d_rhop, d_rhor``.
    """

    def __init__(self, dest, sources, corrected=0):
        self.corrected = int(corrected)
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_gpx, d_gpy, d_gpz, d_m, d_u, d_v, d_w, d_lmat, d_ps,
                   d_rhop, d_rhor, dt):
        b = declare('int')
        f = d_m[d_idx] / dt
        x = f * d_u[d_idx]
        y = f * d_v[d_idx]
        z = f * d_w[d_idx]
        o0 = x
        o1 = y
        o2 = z
        if self.corrected == 1:
            b = 9 * d_idx
            o0 = d_lmat[b + 0] * x + d_lmat[b + 3] * y + d_lmat[b + 6] * z
            o1 = d_lmat[b + 1] * x + d_lmat[b + 4] * y + d_lmat[b + 7] * z
            o2 = d_lmat[b + 2] * x + d_lmat[b + 5] * y + d_lmat[b + 8] * z
        d_gpx[d_idx] = o0
        d_gpy[d_idx] = o1
        d_gpz[d_idx] = o2
        d_ps[d_idx] = 0.0
        d_rhop[d_idx] = d_rhor[d_idx]


class MirrorGhostVectorCopy(Equation):
    """**Ghosts take their original's U** (``gpx, gpy, gpz``) between the two halves of
    the exact operator. ``real=False`` group. Properties: ``d_tag, d_orig, d_gpx, d_gpy,
    d_gpz``."""

    def initialize(self, d_idx, d_tag, d_orig, d_gpx, d_gpy, d_gpz):
        i = declare('int')
        if d_tag[d_idx] != 0:
            i = d_orig[d_idx]
            d_gpx[d_idx] = d_gpx[i]
            d_gpy[d_idx] = d_gpy[i]
            d_gpz[d_idx] = d_gpz[i]


class ExactPPEStart(Equation):
    r"""**Exact projection: the PPE K = A*A, its right-hand side and CG start**

    The projection's gradient (:class:`mpsph.equations.isph.ProjectionPressureAcceleration`
    in its volume form, with the kernel-gradient correction L_a where ``corrected``)

    .. math::

        A_a(p) = \mathbf{L}_a\sum_b \mathbf{e}_{ab}(p_b - p_a), \qquad
        \mathbf{e}_{ab} = \frac{4\,\nabla_a W_{ab}}{(\Theta_a + \Theta_b)\,2\bar\rho_{ab}},

    and its adjoint in the kinetic-energy product ⟨u, v⟩ = Σ m_a u_a·v_a,

    .. math::

        (A^*\mathbf{u})_a = -\sum_b \mathbf{e}_{ab}\cdot(\mathbf{U}_b + \mathbf{U}_a),
        \qquad \mathbf{U}_a = m_a \mathbf{L}_a^T\mathbf{u}_a,

    make the projection K p = A*(u*)/δt, uⁿ⁺¹ = u* − δt A(p) exact: A*(uⁿ⁺¹) = 0 to the
    solver's tolerance, uⁿ⁺¹ the m-orthogonal projection of u* (its kinetic energy never
    grows, on any arrangement and at any density ratio), and a force that is A of a
    scalar leaves no velocity (the balanced-force property, Francois et al. 2006, J.
    Comput. Phys. 213:141). The approximate projection's K (:class:`PPEStart`, the
    Laplacian of Cummins & Rudman) is not A*A off the lattice: measured, repeated
    steps of a two-layer 1000:1 set jittered by 0.1Δx at fixed positions grow
    without bound. Cost: two sparse products per CG iteration instead of one.

    Stores e_ab (``kvec``, 3 per slot) and the neighbour indices (``kcol``, ``nnz``),
    the right-hand side b_a = A*(u*/δt) from ``gpx, gpy, gpz`` (set by
    :class:`ExactProjectionVelocity` and copied to ghosts), and the Jacobi
    preconditioner D_a = Σ_b m_b |L_b e_ab|² + m_a |L_a Σ_b e_ab|² (K's diagonal).
    Starts CG from p = 0. The solve stops at ‖r‖ < ``tolerance``·‖b‖ or at round-off,
    ‖r‖ < 1e-12 ‖b̂‖ with b̂_a = Σ_b |e_ab|(|U_b| + |U_a|), the size of b's terms: a u*
    that is already divergence-free has a b of round-off, whose near-null modes CG
    would otherwise amplify (measured: repeated projections at fixed positions
    diverged on the third). Properties as :class:`PPEStart` and ``d_kvec, d_gpx,
    d_gpy, d_gpz, d_esx, d_esy, d_esz, d_bsc, d_lmat, d_m``, ``s_gpx, s_gpy, s_gpz,
    s_lmat, s_m``.

    Parameters
    ----------
    stride : int
        Stored neighbours per particle.
    corrected : int
        1: the gradient takes the kernel-gradient correction L_a (``lmat``).
    tolerance : float
        The solve's relative residual (that of :class:`PPEUpdateSolution`).
    """

    def __init__(self, dest, sources, stride, corrected=0, tolerance=1e-4):
        self.stride = stride
        self.corrected = int(corrected)
        self.tolerance = tolerance
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [interface_pair_density]

    def initialize(self, d_idx, d_rhs, d_diagk, d_nnz, d_esx, d_esy, d_esz, d_bsc):
        d_rhs[d_idx] = 0.0
        d_bsc[d_idx] = 0.0
        d_diagk[d_idx] = 0.0
        d_nnz[d_idx] = 0
        d_esx[d_idx] = 0.0
        d_esy[d_idx] = 0.0
        d_esz[d_idx] = 0.0

    def loop(self, d_idx, d_rhs, d_diagk, d_nnz, d_kvec, d_kcol, d_theta, d_rhor, d_dint,
             d_gpx, d_gpy, d_gpz, d_esx, d_esy, d_esz, d_bsc, s_idx, s_theta, s_rhor,
             s_dint, s_gpx, s_gpy, s_gpz, s_lmat, s_m, DWIJ):
        k, b = declare('int', 2)
        rs = 2.0 * interface_pair_density(d_rhor[d_idx], s_rhor[s_idx], d_rhor[d_idx],
                                          s_rhor[s_idx], d_dint[d_idx], s_dint[s_idx])
        w = 4.0 / ((d_theta[d_idx] + s_theta[s_idx]) * rs)
        ex = w * DWIJ[0]
        ey = w * DWIJ[1]
        ez = w * DWIJ[2]
        d_rhs[d_idx] -= (ex * (s_gpx[s_idx] + d_gpx[d_idx]) + ey * (s_gpy[s_idx] + d_gpy[d_idx])
                         + ez * (s_gpz[s_idx] + d_gpz[d_idx]))
        d_bsc[d_idx] += sqrt(ex * ex + ey * ey + ez * ez) * (
            sqrt(s_gpx[s_idx] * s_gpx[s_idx] + s_gpy[s_idx] * s_gpy[s_idx]
                 + s_gpz[s_idx] * s_gpz[s_idx])
            + sqrt(d_gpx[d_idx] * d_gpx[d_idx] + d_gpy[d_idx] * d_gpy[d_idx]
                   + d_gpz[d_idx] * d_gpz[d_idx]))
        o0 = ex
        o1 = ey
        o2 = ez
        if self.corrected == 1:
            b = 9 * s_idx
            o0 = s_lmat[b + 0] * ex + s_lmat[b + 1] * ey + s_lmat[b + 2] * ez
            o1 = s_lmat[b + 3] * ex + s_lmat[b + 4] * ey + s_lmat[b + 5] * ez
            o2 = s_lmat[b + 6] * ex + s_lmat[b + 7] * ey + s_lmat[b + 8] * ez
        d_diagk[d_idx] += s_m[s_idx] * (o0 * o0 + o1 * o1 + o2 * o2)
        d_esx[d_idx] += ex
        d_esy[d_idx] += ey
        d_esz[d_idx] += ez
        k = d_nnz[d_idx]
        if k < self.stride:
            d_kvec[3 * (d_idx * self.stride + k)] = ex
            d_kvec[3 * (d_idx * self.stride + k) + 1] = ey
            d_kvec[3 * (d_idx * self.stride + k) + 2] = ez
            d_kcol[d_idx * self.stride + k] = s_idx
        d_nnz[d_idx] += 1

    def post_loop(self, d_idx, d_rhs, d_diagk, d_esx, d_esy, d_esz, d_lmat, d_m, d_rr,
                  d_zz, d_pk, d_rz, d_r2, d_bsc):
        b = declare('int')
        x = d_esx[d_idx]
        y = d_esy[d_idx]
        z = d_esz[d_idx]
        o0 = x
        o1 = y
        o2 = z
        if self.corrected == 1:
            b = 9 * d_idx
            o0 = d_lmat[b + 0] * x + d_lmat[b + 1] * y + d_lmat[b + 2] * z
            o1 = d_lmat[b + 3] * x + d_lmat[b + 4] * y + d_lmat[b + 5] * z
            o2 = d_lmat[b + 6] * x + d_lmat[b + 7] * y + d_lmat[b + 8] * z
        d_diagk[d_idx] += d_m[d_idx] * (o0 * o0 + o1 * o1 + o2 * o2)
        r = d_rhs[d_idx]
        d_rr[d_idx] = r
        z = 0.0
        if d_diagk[d_idx] > 1e-300:
            z = r / d_diagk[d_idx]
        d_zz[d_idx] = z
        d_pk[d_idx] = z
        d_rz[d_idx] = r * z
        d_r2[d_idx] = r * r
        d_bsc[d_idx] = d_bsc[d_idx] * d_bsc[d_idx]

    def reduce(self, dst, t, dt):
        b2 = declare('object')
        from mpsph.equations.pcg import cg_start_reduce
        from mpsph.equations.reduction import real_sum
        b2 = real_sum(dst, 'bsc')
        # the residual's norm: ‖b‖, or the round-off of b's terms where that is larger
        cg_start_reduce(dst, self.stride, 1e-12 * numpy.sqrt(b2) / self.tolerance)


class ExactGradientProduct(Equation):
    r"""**Exact PPE product, half 1: U_a = m_a L_aᵀ A_a(d)** (the stored e_ab of
    :class:`ExactPPEStart`; no neighbour search). Sources: None. Properties: ``d_pk,
    d_gpx, d_gpy, d_gpz, d_nnz, d_kvec, d_kcol, d_lmat, d_m``."""

    def __init__(self, dest, sources, stride, corrected=0):
        self.stride = stride
        self.corrected = int(corrected)
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_pk, d_gpx, d_gpy, d_gpz, d_nnz, d_kvec, d_kcol, d_lmat,
                  d_m):
        k, n, j, base, b = declare('int', 5)
        n = d_nnz[d_idx]
        if n > self.stride:
            n = self.stride
        base = d_idx * self.stride
        da = d_pk[d_idx]
        gx = 0.0
        gy = 0.0
        gz = 0.0
        for k in range(n):
            j = d_kcol[base + k]
            dd = d_pk[j] - da
            gx += d_kvec[3 * (base + k)] * dd
            gy += d_kvec[3 * (base + k) + 1] * dd
            gz += d_kvec[3 * (base + k) + 2] * dd
        ma = d_m[d_idx]
        x = ma * gx
        y = ma * gy
        z = ma * gz
        o0 = x
        o1 = y
        o2 = z
        if self.corrected == 1:
            b = 9 * d_idx
            x = d_lmat[b + 0] * gx + d_lmat[b + 1] * gy + d_lmat[b + 2] * gz
            y = d_lmat[b + 3] * gx + d_lmat[b + 4] * gy + d_lmat[b + 5] * gz
            z = d_lmat[b + 6] * gx + d_lmat[b + 7] * gy + d_lmat[b + 8] * gz
            x *= ma
            y *= ma
            z *= ma
            o0 = d_lmat[b + 0] * x + d_lmat[b + 3] * y + d_lmat[b + 6] * z
            o1 = d_lmat[b + 1] * x + d_lmat[b + 4] * y + d_lmat[b + 7] * z
            o2 = d_lmat[b + 2] * x + d_lmat[b + 5] * y + d_lmat[b + 8] * z
        d_gpx[d_idx] = o0
        d_gpy[d_idx] = o1
        d_gpz[d_idx] = o2


class ExactDivergenceProduct(Equation):
    r"""**Exact PPE product, half 2: q_a = −Σ_b e_ab·(U_b + U_a) = (A*A d)_a and the step
    length α = r·z / d·q.** Sources: None. Properties: ``d_pk, d_qq, d_dq, d_gpx, d_gpy,
    d_gpz, d_nnz, d_kvec, d_kcol``; constant ``d_cg``."""

    def __init__(self, dest, sources, stride):
        self.stride = stride
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_pk, d_qq, d_dq, d_gpx, d_gpy, d_gpz, d_nnz, d_kvec, d_kcol):
        k, n, j, base = declare('int', 4)
        n = d_nnz[d_idx]
        if n > self.stride:
            n = self.stride
        base = d_idx * self.stride
        q = 0.0
        for k in range(n):
            j = d_kcol[base + k]
            q -= (d_kvec[3 * (base + k)] * (d_gpx[j] + d_gpx[d_idx])
                  + d_kvec[3 * (base + k) + 1] * (d_gpy[j] + d_gpy[d_idx])
                  + d_kvec[3 * (base + k) + 2] * (d_gpz[j] + d_gpz[d_idx]))
        d_qq[d_idx] = q
        d_dq[d_idx] = d_pk[d_idx] * q

    def reduce(self, dst, t, dt):
        from mpsph.equations.pcg import cg_step_length
        cg_step_length(dst)
