"""Incompressible SPH: the projection and the density correction, solved by PCG.

References
----------
.. [CumminsRudman1999] S. J. Cummins, M. Rudman, "An SPH projection method",
   J. Comput. Phys. 152 (1999) 584: the pressure Poisson equation (PPE)
   ∇·(∇p/ρ) = ∇·u*/δt and its SPH Laplacian, Eq. (27).
.. [PozorskiWawrenczuk2002] J. Pozorski, A. Wawreńczuk, "SPH computation of
   incompressible viscous flows", J. Theor. Appl. Mech. 40 (2002) 917: the
   second ("double") correction (1/ρ0)∇·((ρⁿ/ρ0)∇p*) = 1 − ρ̃ⁿ⁺¹/ρ0.
.. [Pozorski2023] the lecture in ``shared/lecture`` ("truly-incompressible
   variant (ISPH)").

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
over one array).

Per-particle properties used by the solver: ``ps`` (the solution, warm-started
from ``p`` for the projection and from ``pc`` = p* for the density correction),
``rhs, rhop, pk`` (the CG search direction), ``rr`` (residual), ``zz``
(preconditioned residual), ``qq`` (K·pk), ``diagk, dq, rz, r2``; constants ``cg`` (r·z, α, β or the mean of b, ‖b‖, residual,
iterations, 2 spare) and ``ppe`` (iterations and residual of the last
projection and density solves).
"""
from math import sqrt

import numpy
from compyle.api import declare
from pysph.sph.equation import Equation

# length of the 'cg' constant of the fluid array: r·z, α, β (or the mean of b), ‖b‖,
# residual, iterations, 2 spare
CG_SIZE = 8


class VelocityDivergenceRHS(Equation):
    r"""**Right-hand side of the projection: the divergence of the predicted velocity**

    Eq. (18) of [CumminsRudman1999]_ (lecture: ∇·(∇p/ρ) = ∇·u*/δt), for
    K ≈ −∇·(∇/ρ):

    .. math::

        b_a = -\frac{1}{\delta t}\sum_b \frac{m_b}{\rho_b}
        (\mathbf{u}^*_b - \mathbf{u}^*_a)\cdot\nabla_a W_{ab},
        \qquad \rho^p_a = \rho_a .

    Sources: the fluid (with its mirror ghosts) and dummy walls, whose
    velocity is the prescribed wall velocity. Properties: ``d_rhs``,
    ``d_rhop``, ``d_rho``, ``d_ps``, ``d_p``, ``d_u, d_v, d_w``, ``s_u, s_v, s_w``, ``s_m``,
    ``s_rho``.
    """

    def initialize(self, d_idx, d_rhs, d_rhop, d_rho, d_ps, d_p):
        d_rhs[d_idx] = 0.0
        d_rhop[d_idx] = d_rho[d_idx]
        d_ps[d_idx] = d_p[d_idx]        # warm start: the last step's pressure

    def loop(self, d_idx, d_rhs, s_idx, s_m, s_rho, VIJ, DWIJ, dt):
        vdw = VIJ[0] * DWIJ[0] + VIJ[1] * DWIJ[1] + VIJ[2] * DWIJ[2]
        # VIJ = u_a - u_b, so -(u_b - u_a)·∇W = +VIJ·∇W
        d_rhs[d_idx] += s_m[s_idx] / s_rho[s_idx] * vdw / dt


class DensityDeficitRHS(Equation):
    r"""**Right-hand side of the density correction (the second PPE)**

    [PozorskiWawrenczuk2002]_ (lecture: (1/ρ0)∇·((ρⁿ/ρ0)∇p*) = 1 − ρ̃ⁿ⁺¹/ρ0),
    for K ≈ −(1/ρ0)∇·((ρⁿ/ρ0)∇):

    .. math:: b_a = \tilde\rho_a/\rho^r_a - 1, \qquad \rho^p_a = \rho^r_a,

    with ρ̃ the summation density at the positions after the projection step
    (group before) and ρ^r the particle's reference density (``rhor``: ρ0,
    or ρ0(1 − β(T − T0)) beyond the Boussinesq approximation). No neighbour loop.

    Properties: ``d_rhs``, ``d_rhop``, ``d_rho``, ``d_rhor``, ``d_ps``, ``d_pc``.
    """

    def post_loop(self, d_idx, d_rhs, d_rhop, d_rho, d_rhor, d_ps, d_pc):
        d_rhs[d_idx] = d_rho[d_idx] / d_rhor[d_idx] - 1.0
        d_rhop[d_idx] = d_rhor[d_idx]
        d_ps[d_idx] = d_pc[d_idx]       # warm start: the last step's p*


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

    Properties: ``d_rhs, d_rhop, d_ps, d_rr, d_zz, d_pk, d_diagk, d_rz, d_r2, d_nnz,
    d_kcoef, d_kcol``, ``s_ps, s_rhop, s_m``; constant ``d_cg``.
    """

    def __init__(self, dest, sources, stride):
        self.stride = stride
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_rr, d_diagk, d_nnz):
        d_rr[d_idx] = 0.0
        d_diagk[d_idx] = 0.0
        d_nnz[d_idx] = 0

    def loop(self, d_idx, d_rr, d_diagk, d_ps, d_rhop, d_nnz, d_kcoef, d_kcol, s_idx,
             s_ps, s_rhop, s_m, XIJ, DWIJ, R2IJ, EPS):
        k = declare('int')
        rs = d_rhop[d_idx] + s_rhop[s_idx]
        rdw = XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2]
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
        rz = declare('object')
        r2 = declare('object')
        nmax = declare('object')
        if dst.gpu is not None:
            from compyle.array import maximum as device_max
            nmax = float(device_max(dst.gpu.nnz, dst.backend))
        else:
            nmax = float(numpy.max(dst.nnz)) if len(dst.nnz) else 0.0
        if nmax > self.stride:
            raise RuntimeError(
                f"mpsph: a particle has {int(nmax)} PPE neighbours, more than the "
                f"stored {self.stride} (raise the scheme's ppe_stride)")
        rz = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            rz = float(device_sum(dst.gpu.rz, dst.backend))
        else:
            rz = float(numpy.sum(numpy.where(dst.tag == 0, dst.rz, 0.0)))
        r2 = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            r2 = float(device_sum(dst.gpu.r2, dst.backend))
        else:
            r2 = float(numpy.sum(numpy.where(dst.tag == 0, dst.r2, 0.0)))
        dst.cg[0] = rz
        dst.cg[3] = numpy.sqrt(r2)
        dst.cg[5] = 0.0
        if dst.gpu is not None:
            dst.gpu.push('cg')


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
        s = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            s = float(device_sum(dst.gpu.r2, dst.backend))
        else:
            s = float(numpy.sum(numpy.where(dst.tag == 0, dst.r2, 0.0)))
        if dst.gpu is not None:
            n = dst.gpu.r2.length
        else:
            n = numpy.count_nonzero(dst.tag == 0)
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
        dq = declare('object')
        dq = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            dq = float(device_sum(dst.gpu.dq, dst.backend))
        else:
            dq = float(numpy.sum(numpy.where(dst.tag == 0, dst.dq, 0.0)))
        dst.cg[1] = 0.0
        if dq > 0.0:
            dst.cg[1] = dst.cg[0] / dq
        if dst.gpu is not None:
            dst.gpu.push('cg')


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
        rz = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            rz = float(device_sum(dst.gpu.rz, dst.backend))
        else:
            rz = float(numpy.sum(numpy.where(dst.tag == 0, dst.rz, 0.0)))
        r2 = 0.0
        if dst.gpu is not None:
            from compyle.array import sum as device_sum
            r2 = float(device_sum(dst.gpu.r2, dst.backend))
        else:
            r2 = float(numpy.sum(numpy.where(dst.tag == 0, dst.r2, 0.0)))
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


class MirrorGhostDensity(Equation):
    r"""**Mirror ghosts take their original's density and number density**

    A ghost near the outer edge of the mirror layer has no full kernel support
    of its own; its mirror image's ρ, Θ are the right values. ``real=False``
    group. Properties: ``d_tag, d_orig, d_rho, d_theta``.
    """

    def initialize(self, d_idx, d_tag, d_orig, d_rho, d_theta):
        i = declare('int')
        if d_tag[d_idx] != 0:
            i = d_orig[d_idx]
            d_rho[d_idx] = d_rho[i]
            d_theta[d_idx] = d_theta[i]


class PredictorAccelerationReset(Equation):
    """**Zero the accelerations before the predictor's force terms** (no loop).

    Properties: ``d_au, d_av, d_aw``.
    """

    def initialize(self, d_idx, d_au, d_av, d_aw):
        d_au[d_idx] = 0.0
        d_av[d_idx] = 0.0
        d_aw[d_idx] = 0.0


class ProjectionPressureAcceleration(Equation):
    r"""**Velocity correction of the projection, −∇p/ρ in the difference form**

    .. math::

        \mathbf{a}_a = -\frac{1}{\rho_a}\sum_b \frac{m_b}{\rho_b}
        (p_b - p_a)\nabla_a W_{ab},
        \qquad \mathbf{u}^{n+1} = \mathbf{u}^* + \delta t\,\mathbf{a},

    the gradient that matches the divergence of :class:`VelocityDivergenceRHS`
    (the zero-order-consistent pair of [CumminsRudman1999]_). Fluid (and mirror
    ghost) sources only: a zero-flux wall adds nothing. Zeroes ``au, av, aw``.

    Properties: ``d_au, d_av, d_aw, d_p, d_ps, d_rho``, ``s_ps, s_m, s_rho``; stores
    the solution in ``p``.
    """

    def initialize(self, d_idx, d_au, d_av, d_aw, d_p, d_ps):
        d_au[d_idx] = 0.0
        d_av[d_idx] = 0.0
        d_aw[d_idx] = 0.0
        d_p[d_idx] = d_ps[d_idx]

    def loop(self, d_idx, d_au, d_av, d_aw, d_ps, d_rho, s_idx, s_ps, s_m, s_rho,
             DWIJ):
        fac = -s_m[s_idx] / s_rho[s_idx] * (s_ps[s_idx] - d_ps[d_idx]) / d_rho[d_idx]
        d_au[d_idx] += fac * DWIJ[0]
        d_av[d_idx] += fac * DWIJ[1]
        d_aw[d_idx] += fac * DWIJ[2]

    def reduce(self, dst, t, dt):
        # the projection solve's iterations and residual, for the case's history
        dst.ppe[0] = dst.cg[5]
        dst.ppe[1] = dst.cg[4]


class DensityCorrectionDisplacement(Equation):
    r"""**Particle displacement of the density correction**

    With p* from the second PPE ([PozorskiWawrenczuk2002]_), the displacement
    whose divergence cancels the density error, ∇·δr = ρ̃/ρ^r − 1 (so that
    ρ̃(1 − ∇·δr) = ρ^r to first order):

    .. math::

        \delta\mathbf{r}_a = -\frac{\rho^n_a}{\rho_0^2}\nabla p^*_a
        \approx -\sum_b \frac{4 m_b}{(\rho^r_a + \rho^r_b)^2}
        (p^*_b - p^*_a)\nabla_a W_{ab},

    symmetrised as the operator (ρⁿ_a Ω_b → m_b; with ρ^r = ρ0 the factor is
    m_b/ρ0²). Stored in ``d_ax, d_ay, d_az``; the integrator's stage 3 adds it
    to the positions (velocities are not changed). Fluid (and ghost) sources.

    Properties: ``d_ax, d_ay, d_az, d_pc, d_ps, d_rhop``, ``s_ps, s_m, s_rhop``;
    stores p* in ``pc``.
    """

    def initialize(self, d_idx, d_ax, d_ay, d_az, d_pc, d_ps):
        d_ax[d_idx] = 0.0
        d_ay[d_idx] = 0.0
        d_az[d_idx] = 0.0
        d_pc[d_idx] = d_ps[d_idx]

    def loop(self, d_idx, d_ax, d_ay, d_az, d_ps, d_rhop, s_idx, s_ps, s_m, s_rhop, DWIJ):
        rs = d_rhop[d_idx] + s_rhop[s_idx]
        fac = -4.0 * s_m[s_idx] * (s_ps[s_idx] - d_ps[d_idx]) / (rs * rs)
        d_ax[d_idx] += fac * DWIJ[0]
        d_ay[d_idx] += fac * DWIJ[1]
        d_az[d_idx] += fac * DWIJ[2]

    def reduce(self, dst, t, dt):
        # the density solve's iterations and residual, for the case's history
        dst.ppe[2] = dst.cg[5]
        dst.ppe[3] = dst.cg[4]


class FickianShiftDisplacement(Equation):
    r"""**Fickian particle shifting (Lind et al. 2012), added to the step's displacement**

    S. J. Lind, R. Xu, P. K. Stansby, B. D. Rogers, J. Comput. Phys. 231 (2012)
    1499, Eqs. (21)–(24), with the tensile term of Monaghan (2000):

    .. math::

        \delta\mathbf{r}_a = -D_a \nabla C_a,\qquad D_a = A\,h\,|\mathbf{u}_a|\,\delta t,
        \qquad
        \nabla C_a = \sum_b \frac{m_b}{\rho_b}
        \Big[1 + R\Big(\frac{W_{ab}}{W(\Delta x)}\Big)^{n}\Big]\nabla_a W_{ab},

    R = ``tensile`` = 0.2, n = 4: particles move down the gradient of their own
    concentration, which breaks the pairs and clumps a difference-form
    pressure gradient does not resist (without it the ISPH summation density
    of the heated cavity at Ra 1e5 settles 2.8 % above ρ0 *uniformly*, which
    the mean-free density correction cannot see). Not part of the lecture's
    scheme; this is mpsph's stabiliser, off unless ``shift > 0``. Sources: the
    fluid and the dummy walls (a particle is pushed off a wall it comes too
    close to).

    Adds δr to ``d_ax, d_ay, d_az``: after :class:`DensityCorrectionDisplacement`
    (``accumulate=True``, the two displacements add) or alone (``accumulate=False``:
    it sets them). ``wdx`` is W(Δx, h), given by the scheme.

    Properties: ``d_ax, d_ay, d_az, d_gcx, d_gcy, d_gcz, d_u, d_v, d_w, d_h``, ``s_m, s_rho``.
    """

    def __init__(self, dest, sources, coefficient, wdx, tensile=0.2, accumulate=True):
        self.coefficient = coefficient
        self.wdx = wdx
        self.tensile = tensile
        self.accumulate = 1 if accumulate else 0
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_gcx, d_gcy, d_gcz):
        d_gcx[d_idx] = 0.0
        d_gcy[d_idx] = 0.0
        d_gcz[d_idx] = 0.0

    def loop(self, d_idx, d_gcx, d_gcy, d_gcz, s_idx, s_m, s_rho, WIJ, DWIJ):
        q = WIJ / self.wdx
        q2 = q * q
        fac = s_m[s_idx] / s_rho[s_idx] * (1.0 + self.tensile * q2 * q2)
        d_gcx[d_idx] += fac * DWIJ[0]
        d_gcy[d_idx] += fac * DWIJ[1]
        d_gcz[d_idx] += fac * DWIJ[2]

    def post_loop(self, d_idx, d_ax, d_ay, d_az, d_gcx, d_gcy, d_gcz, d_u, d_v, d_w,
                  d_h, dt):
        umag = sqrt(d_u[d_idx] * d_u[d_idx] + d_v[d_idx] * d_v[d_idx] +
                    d_w[d_idx] * d_w[d_idx])
        dcoef = self.coefficient * d_h[d_idx] * umag * dt
        if self.accumulate == 0:
            d_ax[d_idx] = 0.0
            d_ay[d_idx] = 0.0
            d_az[d_idx] = 0.0
        d_ax[d_idx] -= dcoef * d_gcx[d_idx]
        d_ay[d_idx] -= dcoef * d_gcy[d_idx]
        d_az[d_idx] -= dcoef * d_gcz[d_idx]


class ShiftTaylorCorrection(Equation):
    r"""**Values at the shifted position: φ(x + δr) ≈ φ + δr·∇φ**

    Xu, Stansby & Laurence, J. Comput. Phys. 228 (2009) 6703, Eq. (34): a
    particle displaced by δr (``ax, ay, az``: the density correction's and the
    shift's) carries the field's value at its new position, not its old one,
    for u, v, w and (``temperature=True``) T, with the difference-form gradient

    .. math:: \nabla\phi_a = \sum_b \frac{m_b}{\rho_b}(\phi_b - \phi_a)\nabla_a W_{ab}

    over the fluid (zero-order consistent; near a wall the truncated kernel
    underestimates it, which only weakens the correction there). Run after
    :class:`FickianShiftDisplacement` in the same group (its ``post_loop`` has
    set δr); the integrator then moves the particle by δr.

    Properties: ``d_gradv`` (stride 9, ∂u_i/∂x_j at 3i + j), ``d_gradt`` (stride 3),
    ``d_u, d_v, d_w, d_T, d_ax, d_ay, d_az``, ``s_u, s_v, s_w, s_T, s_m, s_rho``.
    """

    def __init__(self, dest, sources, temperature=False):
        self.temperature = 1 if temperature else 0
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_gradv, d_gradt):
        i = declare('int')
        for i in range(9):
            d_gradv[9 * d_idx + i] = 0.0
        for i in range(3):
            d_gradt[3 * d_idx + i] = 0.0

    def loop(self, d_idx, d_gradv, d_gradt, d_T, s_idx, s_m, s_rho, s_T, VIJ, DWIJ):
        i, j = declare('int', 2)
        vb = s_m[s_idx] / s_rho[s_idx]
        # VIJ = u_a - u_b: (u_b - u_a) = -VIJ
        for i in range(3):
            for j in range(3):
                d_gradv[9 * d_idx + 3 * i + j] -= vb * VIJ[i] * DWIJ[j]
        if self.temperature == 1:
            dt_ba = s_T[s_idx] - d_T[d_idx]
            for j in range(3):
                d_gradt[3 * d_idx + j] += vb * dt_ba * DWIJ[j]

    def post_loop(self, d_idx, d_gradv, d_gradt, d_u, d_v, d_w, d_T, d_ax, d_ay, d_az):
        i = declare('int')
        dr = declare('matrix(3)')
        du = declare('matrix(3)')
        dr[0] = d_ax[d_idx]
        dr[1] = d_ay[d_idx]
        dr[2] = d_az[d_idx]
        for i in range(3):
            du[i] = (d_gradv[9 * d_idx + 3 * i] * dr[0] + d_gradv[9 * d_idx + 3 * i + 1] * dr[1]
                     + d_gradv[9 * d_idx + 3 * i + 2] * dr[2])
        d_u[d_idx] += du[0]
        d_v[d_idx] += du[1]
        d_w[d_idx] += du[2]
        if self.temperature == 1:
            d_T[d_idx] += (d_gradt[3 * d_idx] * dr[0] + d_gradt[3 * d_idx + 1] * dr[1] +
                           d_gradt[3 * d_idx + 2] * dr[2])
