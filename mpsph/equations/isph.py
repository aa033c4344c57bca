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

The right-hand sides and the accelerations and displacements of the two solves; the
solver itself (the operator K, CG) is :mod:`mpsph.equations.pcg`.
"""
from math import sqrt

from compyle.api import declare
from pysph.sph.equation import Equation

from mpsph.equations.pcg import interface_pair_density


class VelocityDivergenceRHS(Equation):
    r"""**Right-hand side of the projection: the divergence of the predicted velocity**

    Eq. (18) of [CumminsRudman1999]_ (lecture: ∇·(∇p/ρ) = ∇·u*/δt), for
    K ≈ −∇·(∇/ρ):

    .. math::

        b_a = -\frac{1}{\delta t}\sum_b \frac{m_b}{\rho_b}
        (\mathbf{u}^*_b - \mathbf{u}^*_a)\cdot\nabla_a W_{ab},
        \qquad \rho^p_a = \rho_a
        \quad (\text{with } ``volume\_form``: \rho^p_a = \rho^r_a) .

    Sources: the fluid (with its mirror ghosts) and dummy walls, whose
    velocity is the prescribed wall velocity.

    Parameters
    ----------
    incremental : int
        1: the unknown is the pressure increment φ = pⁿ⁺¹ − pⁿ of the incremental
        projection (u* then carries −∇pⁿ/ρ; :class:`PredictorPressureSolution`),
        started from 0; 0: the pressure itself, warm-started from pⁿ.
    volume_form : int
        1 (several phases): ρ^p = ρ^r, the phase's reference density.

    Properties: ``d_rhs``,
    ``d_rhop``, ``d_rho``, ``d_rhor``, ``d_ps``, ``d_p``, ``d_u, d_v, d_w``, ``s_u, s_v, s_w``, ``s_m``,
    ``s_rho``.
    """

    def __init__(self, dest, sources, incremental=0, volume_form=0):
        self.incremental = int(incremental)
        self.volume_form = int(volume_form)
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_rhs, d_rhop, d_rho, d_rhor, d_ps, d_p):
        d_rhs[d_idx] = 0.0
        if self.volume_form == 1:
            d_rhop[d_idx] = d_rhor[d_idx]
        else:
            d_rhop[d_idx] = d_rho[d_idx]
        if self.incremental == 1:
            d_ps[d_idx] = 0.0           # the increment φ: no warm start
        else:
            d_ps[d_idx] = d_p[d_idx]    # warm start: the last step's pressure

    def loop(self, d_idx, d_rhs, s_idx, s_m, s_rho, VIJ, DWIJ, dt):
        vdw = VIJ[0] * DWIJ[0] + VIJ[1] * DWIJ[1] + VIJ[2] * DWIJ[2]
        # VIJ = u_a - u_b, so -(u_b - u_a)·∇W = +VIJ·∇W
        d_rhs[d_idx] += s_m[s_idx] / s_rho[s_idx] * vdw / dt


class WallNeumannDivergenceRHS(Equation):
    r"""**Dummy walls in the projection's right-hand side: a Neumann wall**

    A wall particle w seen from fluid particle a stands for the mirror image of a,
    with a's density, the slip mirror velocity u^m_w (normal part reversed,
    :class:`mpsph.equations.walls.WallMirrorVelocity`) and, under the body force g,
    the hydrostatic wall pressure p_w^{(a)} = p_a + ρ_a g·(r_w − r_a) (the wall's
    n·∇p = ρ g·n). That pressure's pair term in K, c_aw (p_a − p_w), is known and
    moves to the right-hand side; the velocity source drops the g δt that it carries:

    .. math::

        b_a \mathrel{+}= \sum_w \Big[\frac{m_w}{\rho_w}
        \frac{(\mathbf{u}^*_a - \mathbf{g}\,\delta t - \mathbf{u}^m_w)\cdot
        \nabla_a W_{aw}}{\delta t}
        + \frac{4\,(\mathbf{r}_{aw}\cdot\nabla_a W_{aw})\,
        (\mathbf{g}\cdot\mathbf{r}_{aw})}{(\Theta_a + \Theta_w)(r_{aw}^2 + \eta^2)}\Big],

    the last term being −c_aw ρ_a g·r_aw with the volume-form coefficient of
    :class:`mpsph.equations.pcg.PPEStart` at ρ_w = ρ_a (the density cancels: any
    number of phases may touch the wall). K keeps its zero-flux form (walls not in
    it, symmetric). The gradient takes the same walls
    (:class:`WallNeumannPressureGradient`). Why, measured on the tank's channel
    (``tests/equations/test_isph.py``): the walls' own velocity in the divergence
    carries half the flux of a normal velocity (the SPH derivative of the jump
    falls half on each side) and one projection of a uniform velocity into the
    walls left 55 % of it in the bulk; the mirror velocity leaves 1 % (half of it
    on the first row beside the wall, removed over the next steps). The layered
    tank at rest kept a steady sink of ~0.8 g δt without the hydrostatic wall.
    Putting the normal velocity's flux in K's form instead of the mirror source
    made repeated projections amplify a random field near the walls (4 % a step,
    measured). mpsph's form (the mirror walls of Adami et al. 2012 applied to the
    PPE).

    Parameters
    ----------
    gx, gy, gz : float
        Body acceleration of the fluid (zero where it is folded into the pressure).

    Properties: ``d_rhs``, ``d_theta``, ``d_u, d_v, d_w``, ``s_m``, ``s_rho``,
    ``s_theta``, ``s_umx, s_umy, s_umz``.
    """

    def __init__(self, dest, sources, gx=0.0, gy=0.0, gz=0.0):
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def loop(self, d_idx, d_rhs, d_theta, d_u, d_v, d_w, s_idx, s_m, s_rho, s_theta, s_umx,
             s_umy, s_umz, XIJ, DWIJ, R2IJ, EPS, dt):
        vdw = ((d_u[d_idx] - s_umx[s_idx]) * DWIJ[0] + (d_v[d_idx] - s_umy[s_idx]) * DWIJ[1]
               + (d_w[d_idx] - s_umz[s_idx]) * DWIJ[2])
        gdw = self.gx * DWIJ[0] + self.gy * DWIJ[1] + self.gz * DWIJ[2]
        gdr = self.gx * XIJ[0] + self.gy * XIJ[1] + self.gz * XIJ[2]
        rdw = XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2]
        d_rhs[d_idx] += (s_m[s_idx] / s_rho[s_idx] * (vdw / dt - gdw)
                         + 4.0 * rdw * gdr / ((d_theta[d_idx] + s_theta[s_idx])
                                              * (R2IJ + EPS)))


class WallNeumannPressureGradient(Equation):
    r"""**Dummy walls in the projection's pressure gradient: the hydrostatic wall**

    The wall pressure of :class:`WallNeumannDivergenceRHS`, p_w − p_a = −ρ_a g·r_aw,
    in the volume-form pair of :class:`ProjectionPressureAcceleration` at ρ_w = ρ_a:

    .. math::

        \mathbf{a}_a \mathrel{+}= \sum_w \frac{2\,\mathbf{g}\cdot\mathbf{r}_{aw}}
        {\Theta_a + \Theta_w}\nabla_a W_{aw},

    a particle's hydrostatic support from the wall, whatever its density (without a
    wall term the heavy layer's column beside a side wall sank at 0.025 √(gH),
    measured). The fluid's normal velocity is left to the divergence's mirror
    source: a push ρ u^n/δt here as well removed a uniform flow into the walls
    from the first rows too, but made repeated projections of an inviscid random
    field grow (0.3 % a step on the tank's channel, measured). Put it in the group of
    :class:`ProjectionPressureAcceleration` (which zeroes the accelerations), wall
    sources.

    Parameters
    ----------
    gx, gy, gz : float
        Body acceleration of the fluid (as for the right-hand side).

    Properties: ``d_au, d_av, d_aw``, ``d_theta``, ``s_theta``.
    """

    def __init__(self, dest, sources, gx=0.0, gy=0.0, gz=0.0):
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def loop(self, d_idx, d_au, d_av, d_aw, d_theta, s_idx, s_theta, XIJ, DWIJ):
        gdr = self.gx * XIJ[0] + self.gy * XIJ[1] + self.gz * XIJ[2]
        fac = 2.0 * gdr / (d_theta[d_idx] + s_theta[s_idx])
        d_au[d_idx] += fac * DWIJ[0]
        d_av[d_idx] += fac * DWIJ[1]
        d_aw[d_idx] += fac * DWIJ[2]


class DensityDeficitRHS(Equation):
    r"""**Right-hand side of the density correction (the second PPE)**

    [PozorskiWawrenczuk2002]_ (lecture: (1/ρ0)∇·((ρⁿ/ρ0)∇p*) = 1 − ρ̃ⁿ⁺¹/ρ0),
    for K ≈ −(1/ρ0)∇·((ρⁿ/ρ0)∇):

    .. math:: b_a = \tilde\rho_a/\rho^r_a - 1, \qquad \rho^p_a = \rho^r_a,

    with ρ̃ the summation density at the positions after the projection step
    (group before) and ρ^r the particle's reference density (``rhor``: ρ0,
    or ρ0(1 − β(T − T0)) beyond the Boussinesq approximation). No neighbour loop.

    With ``volume_form`` (several phases) ρ^p = 1: the correction is a displacement
    of the particles, geometric, and a density jump must not weight it (ρ̃/ρ^r
    is then the number density over its reference, the same in every phase).

    Properties: ``d_rhs``, ``d_rhop``, ``d_rho``, ``d_rhor``, ``d_ps``, ``d_pc``.
    """

    def __init__(self, dest, sources, volume_form=0):
        self.volume_form = int(volume_form)
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_rhs, d_rhop, d_rho, d_rhor, d_ps, d_pc):
        d_rhs[d_idx] = d_rho[d_idx] / d_rhor[d_idx] - 1.0
        if self.volume_form == 1:
            d_rhop[d_idx] = 1.0
        else:
            d_rhop[d_idx] = d_rhor[d_idx]
        d_ps[d_idx] = d_pc[d_idx]       # warm start: the last step's p*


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


class MirrorGhostInterfaceDistance(Equation):
    r"""**Ghosts take their original's distance to the interface** (``dint``)

    For the pairs of the incremental projection's predictor, which runs before the
    domain update that would copy it (:class:`PhaseInterfaceDistance` computes it on
    real particles). ``real=False`` group. Properties: ``d_tag, d_orig, d_dint``.
    """

    def initialize(self, d_idx, d_tag, d_orig, d_dint):
        i = declare('int')
        if d_tag[d_idx] != 0:
            i = d_orig[d_idx]
            d_dint[d_idx] = d_dint[i]


class MirrorGhostNormalCopy(Equation):
    r"""**Ghosts take their original's unit normal** (``nhx, nhy, nhz, nflag``) for the
    curvature sum of the predictor, which runs before the domain update that would copy
    them. ``real=False`` group. Properties: ``d_tag, d_orig, d_nhx, d_nhy, d_nhz,
    d_nflag``.
    """

    def initialize(self, d_idx, d_tag, d_orig, d_nhx, d_nhy, d_nhz, d_nflag):
        i = declare('int')
        if d_tag[d_idx] != 0:
            i = d_orig[d_idx]
            d_nhx[d_idx] = d_nhx[i]
            d_nhy[d_idx] = d_nhy[i]
            d_nhz[d_idx] = d_nhz[i]
            d_nflag[d_idx] = d_nflag[i]


class PhaseInterfaceNormal(Equation):
    r"""**Normal towards the other phases, for particles beside an interface**

    .. math::

        \mathbf{n}_a = \sum_{b:\,\rho^r_b \ne \rho^r_a} \frac{\nabla_a W_{ab}}{\Theta_b},
        \qquad \hat{\mathbf{n}}_a = \mathbf{n}_a/|\mathbf{n}_a|,

    the gradient of the other phases' volume fraction, pointing from the particle's
    phase into the others (zero where no neighbour is of another phase). Fluid
    sources. Read by :class:`PhaseInterfaceDistance`.

    Properties: ``d_nix, d_niy, d_niz``, ``d_rhor``, ``s_rhor``, ``s_theta``.
    """

    def initialize(self, d_idx, d_nix, d_niy, d_niz):
        d_nix[d_idx] = 0.0
        d_niy[d_idx] = 0.0
        d_niz[d_idx] = 0.0

    def loop(self, d_idx, d_nix, d_niy, d_niz, d_rhor, s_idx, s_rhor, s_theta, DWIJ):
        if s_rhor[s_idx] != d_rhor[d_idx]:
            v = 1.0 / s_theta[s_idx]
            d_nix[d_idx] += v * DWIJ[0]
            d_niy[d_idx] += v * DWIJ[1]
            d_niz[d_idx] += v * DWIJ[2]

    def post_loop(self, d_idx, d_nix, d_niy, d_niz):
        mag = sqrt(d_nix[d_idx] * d_nix[d_idx] + d_niy[d_idx] * d_niy[d_idx]
                   + d_niz[d_idx] * d_niz[d_idx])
        if mag > 1e-300:
            d_nix[d_idx] /= mag
            d_niy[d_idx] /= mag
            d_niz[d_idx] /= mag


class PhaseInterfaceDistance(Equation):
    r"""**Distance from a particle to the interface with the other phases** (mpsph's own)

    With the neighbours' positions projected on the particle's normal n̂_a
    (:class:`PhaseInterfaceNormal`), p_b = n̂_a·(r_b − r_a), the interface lies
    half-way between the particle's own phase's front and the other phases' front,

    .. math::

        d_a = \tfrac12\Big(\max_{b:\,\rho^r_b = \rho^r_a} p_b +
        \min_{b:\,\rho^r_b \ne \rho^r_a} p_b\Big) \ge 0,

    over the neighbours within ``lateral`` of the normal line through the particle
    (the particle itself, p = 0, is one of its phase). Exact for a plane interface
    on a lattice (Δx/2 for the first row, 3Δx/2 for the second); d = −1 where either
    front is missing (no interface within the kernel). The pair weights place the
    interface along a pair from these distances
    (:func:`mpsph.equations.pcg.interface_pair_density`). The same construction as
    :class:`mpsph.equations.wetting.InterfaceDistance`, on the phases' reference
    densities instead of a colour.

    Parameters
    ----------
    lateral : float
        Largest distance of a neighbour from the normal line, > 0 (the scheme's:
        1.5 Δx).

    Properties: ``d_dint``, ``d_fsame``, ``d_fother`` (scratch), ``d_nix, d_niy, d_niz``,
    ``d_rhor``, ``s_rhor``.
    """

    def __init__(self, dest, sources, lateral):
        self.lat2 = lateral * lateral
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_fsame, d_fother):
        d_fsame[d_idx] = -1e10
        d_fother[d_idx] = 1e10

    def loop(self, d_idx, d_fsame, d_fother, d_nix, d_niy, d_niz, d_rhor, s_idx, s_rhor,
             XIJ, R2IJ):
        p = -(d_nix[d_idx] * XIJ[0] + d_niy[d_idx] * XIJ[1] + d_niz[d_idx] * XIJ[2])
        if R2IJ - p * p < self.lat2:
            if s_rhor[s_idx] == d_rhor[d_idx]:
                if p > d_fsame[d_idx]:
                    d_fsame[d_idx] = p
            else:
                if p < d_fother[d_idx]:
                    d_fother[d_idx] = p

    def post_loop(self, d_idx, d_dint, d_fsame, d_fother):
        d_dint[d_idx] = -1.0
        if d_fsame[d_idx] > -1e9 and d_fother[d_idx] < 1e9:
            d = 0.5 * (d_fsame[d_idx] + d_fother[d_idx])
            if d < 0.0:
                d = 0.0
            d_dint[d_idx] = d


class GradientCorrectionMatrix(Equation):
    r"""**The kernel-gradient correction: the inverse of the gradient's first moment**

    .. math::

        \mathbf{M}_a = \sum_b V_b\,\nabla_a W_{ab}\otimes(\mathbf{r}_b - \mathbf{r}_a),
        \qquad \mathbf{L}_a = \mathbf{M}_a^{-1}, \qquad V_b = 1/\Theta_b,

    over the fluid and the dummy walls: L_a Σ_b V_b (f_b − f_a) ∇_a W_ab is the
    gradient of any linear field f exactly, on any particle arrangement (Randles &
    Libersky 1996, Comput. Methods Appl. Mech. Eng. 139:375; Bonet & Lok 1999,
    Comput. Methods Appl. Mech. Eng. 180:97). Stored in ``lmat`` (9 per particle,
    row-major; a singular M, |det| ≤ 1e-6, keeps L = I). Why: under gravity the
    projection's −∇p/ρ of the hydrostatic field then stays g when the particles move
    off the lattice, instead of a force ∝ ρ g ξ/Δx on a particle displaced by ξ; measured
    on the tank at rest with a light layer of ν = 1e-4 (1:1, μ ratio 100, H/Δx 20):
    max|u| 4.2e-5 √(gH) to t = 20 with it, exponential growth to 0.59 by t ≈ 10 without.

    With ``volume_form`` the volume is the pair's, V_ab = 2/(Θ_a + Θ_b), the one of
    the volume-form gradient (:class:`ProjectionPressureAcceleration`), so that the
    corrected sum of that gradient is exact for a linear field (with V_b the
    hydrostatic field off the lattice is not a fixed point: measured 5e-4 √(gH) in
    one step of the jittered 1:1 tank).

    Parameters
    ----------
    dim : int
        2 (the z row and column are the identity) or 3.
    volume_form : int
        1: the pair volume 2/(Θ_a + Θ_b); 0: V_b = 1/Θ_b.

    Properties: ``d_lmat``, ``d_theta``, ``s_theta``.
    """

    def __init__(self, dest, sources, dim=2, volume_form=0):
        self.dim = dim
        self.volume_form = int(volume_form)
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_lmat):
        i = declare('int')
        for i in range(9):
            d_lmat[9 * d_idx + i] = 0.0

    def loop(self, d_idx, d_lmat, d_theta, s_idx, s_theta, XIJ, DWIJ):
        i, j = declare('int', 2)
        v = 1.0 / s_theta[s_idx]
        if self.volume_form == 1:
            v = 2.0 / (d_theta[d_idx] + s_theta[s_idx])
        for i in range(3):
            for j in range(3):
                # r_b − r_a = −XIJ
                d_lmat[9 * d_idx + 3 * i + j] -= v * DWIJ[i] * XIJ[j]

    def post_loop(self, d_idx, d_lmat):
        b = declare('int')
        b = 9 * d_idx
        if self.dim == 2:
            d_lmat[b + 2] = 0.0
            d_lmat[b + 5] = 0.0
            d_lmat[b + 6] = 0.0
            d_lmat[b + 7] = 0.0
            d_lmat[b + 8] = 1.0
        m00 = d_lmat[b + 0]
        m01 = d_lmat[b + 1]
        m02 = d_lmat[b + 2]
        m10 = d_lmat[b + 3]
        m11 = d_lmat[b + 4]
        m12 = d_lmat[b + 5]
        m20 = d_lmat[b + 6]
        m21 = d_lmat[b + 7]
        m22 = d_lmat[b + 8]
        c00 = m11 * m22 - m12 * m21
        c01 = m02 * m21 - m01 * m22
        c02 = m01 * m12 - m02 * m11
        det = m00 * c00 + m10 * c01 + m20 * c02
        if abs(det) > 1e-6:
            d_lmat[b + 0] = c00 / det
            d_lmat[b + 1] = c01 / det
            d_lmat[b + 2] = c02 / det
            d_lmat[b + 3] = (m12 * m20 - m10 * m22) / det
            d_lmat[b + 4] = (m00 * m22 - m02 * m20) / det
            d_lmat[b + 5] = (m02 * m10 - m00 * m12) / det
            d_lmat[b + 6] = (m10 * m21 - m11 * m20) / det
            d_lmat[b + 7] = (m01 * m20 - m00 * m21) / det
            d_lmat[b + 8] = (m00 * m11 - m01 * m10) / det
        else:
            d_lmat[b + 0] = 1.0
            d_lmat[b + 1] = 0.0
            d_lmat[b + 2] = 0.0
            d_lmat[b + 3] = 0.0
            d_lmat[b + 4] = 1.0
            d_lmat[b + 5] = 0.0
            d_lmat[b + 6] = 0.0
            d_lmat[b + 7] = 0.0
            d_lmat[b + 8] = 1.0


class PredictorPressureSolution(Equation):
    r"""**The incremental projection's predictor takes the last pressure: ps = pⁿ** (no loop)

    So that :class:`ProjectionPressureAcceleration` in the predictor puts −∇pⁿ/ρ into
    u* (Goda 1979, J. Comput. Phys. 30:76; Guermond, Minev & Shen 2006, Comput.
    Methods Appl. Mech. Eng. 195:6011, the standard incremental scheme). Why: a
    state whose forces the discrete gradient of some pressure balances exactly (a
    layered hydrostatic field with the corrected gradient on any arrangement, a
    Laplace jump against a force in the gradient's own form) is then a fixed point of
    the step, whatever the PPE's Laplacian: u* = uⁿ = 0, φ = 0. The non-incremental
    step rebuilds p from the PPE each step, and its Laplacian is not the divergence
    of its gradient on disordered particles. Put it in a group with ``real=False``
    (periodic and mirror ghosts hold their original's p). Properties: ``d_ps, d_p``.
    """

    def initialize(self, d_idx, d_ps, d_p):
        d_ps[d_idx] = d_p[d_idx]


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

    With ``volume_form`` (several phases) the pair takes the operator's own weights,

    .. math::

        \mathbf{a}_a = -\sum_b \frac{4\,(p_b - p_a)}{(\Theta_a + \Theta_b)\,
        2\bar\rho_{ab}}\nabla_a W_{ab},

    with the operator's pair density ρ̄_ab (:func:`mpsph.equations.pcg.
    interface_pair_density`) of the phases' reference densities ρ^r (the summation
    density varies on a disordered arrangement, and a hydrostatic field is then no
    equilibrium: ∇×(ρg) ≠ 0): the same as above for one density; across an
    interface the density along the pair's segment, so that a light particle is
    not driven by the heavy side's pressure gradient over its own density (1000 g
    at 1000:1 with the mass form).

    With ``corrected`` the sum (and the walls' terms of its group, whose post_loop
    comes after every loop) is multiplied by the kernel-gradient correction L_a of
    :class:`GradientCorrectionMatrix`, exact for a linear pressure field on any
    particle arrangement.

    With ``incremental`` the solution ``ps`` is the increment φ of the incremental
    projection and the pressure becomes pⁿ⁺¹ = pⁿ + φ; in the predictor (after
    :class:`PredictorPressureSolution`) the same equation gives −∇pⁿ/ρ.

    Properties: ``d_au, d_av, d_aw, d_p, d_ps, d_rho, d_theta, d_rhor, d_dint, d_lmat``,
    ``s_ps, s_m, s_rho, s_theta, s_rhor, s_dint``; stores the pressure in ``p``.
    """

    def __init__(self, dest, sources, volume_form=0, corrected=0, incremental=0):
        self.volume_form = int(volume_form)
        self.corrected = int(corrected)
        self.incremental = int(incremental)
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_au, d_av, d_aw, d_p, d_ps):
        d_au[d_idx] = 0.0
        d_av[d_idx] = 0.0
        d_aw[d_idx] = 0.0
        if self.incremental == 1:
            d_p[d_idx] += d_ps[d_idx]
        else:
            d_p[d_idx] = d_ps[d_idx]

    def _get_helpers_(self):
        return [interface_pair_density]

    def loop(self, d_idx, d_au, d_av, d_aw, d_ps, d_rho, d_theta, d_rhor, d_dint, s_idx,
             s_ps, s_m, s_rho, s_theta, s_rhor, s_dint, DWIJ):
        if self.volume_form == 1:
            rs = 2.0 * interface_pair_density(d_rhor[d_idx], s_rhor[s_idx], d_rhor[d_idx],
                                              s_rhor[s_idx], d_dint[d_idx], s_dint[s_idx])
            fac = -4.0 * (s_ps[s_idx] - d_ps[d_idx]) / (
                (d_theta[d_idx] + s_theta[s_idx]) * rs)
        else:
            fac = -s_m[s_idx] / s_rho[s_idx] * (s_ps[s_idx] - d_ps[d_idx]) / d_rho[d_idx]
        d_au[d_idx] += fac * DWIJ[0]
        d_av[d_idx] += fac * DWIJ[1]
        d_aw[d_idx] += fac * DWIJ[2]

    def post_loop(self, d_idx, d_au, d_av, d_aw, d_lmat):
        b = declare('int')
        if self.corrected == 1:
            b = 9 * d_idx
            ax = d_au[d_idx]
            ay = d_av[d_idx]
            az = d_aw[d_idx]
            d_au[d_idx] = d_lmat[b + 0] * ax + d_lmat[b + 1] * ay + d_lmat[b + 2] * az
            d_av[d_idx] = d_lmat[b + 3] * ax + d_lmat[b + 4] * ay + d_lmat[b + 5] * az
            d_aw[d_idx] = d_lmat[b + 6] * ax + d_lmat[b + 7] * ay + d_lmat[b + 8] * az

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

    With ``volume_form`` (several phases, ρ^p = 1) the pair takes volumes,
    :math:`-4 (p^*_b - p^*_a)/((\Theta_a + \Theta_b)(\rho^p_a + \rho^p_b))\nabla_a W_{ab}`,
    as the operator does.

    Properties: ``d_ax, d_ay, d_az, d_pc, d_ps, d_rhop, d_theta``, ``s_ps, s_m, s_rhop,
    s_theta``; stores p* in ``pc``.
    """

    def __init__(self, dest, sources, volume_form=0):
        self.volume_form = int(volume_form)
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_ax, d_ay, d_az, d_pc, d_ps):
        d_ax[d_idx] = 0.0
        d_ay[d_idx] = 0.0
        d_az[d_idx] = 0.0
        d_pc[d_idx] = d_ps[d_idx]

    def loop(self, d_idx, d_ax, d_ay, d_az, d_ps, d_rhop, d_theta, s_idx, s_ps, s_m,
             s_rhop, s_theta, DWIJ):
        rs = d_rhop[d_idx] + s_rhop[s_idx]
        if self.volume_form == 1:
            fac = -4.0 * (s_ps[s_idx] - d_ps[d_idx]) / ((d_theta[d_idx] + s_theta[s_idx])
                                                        * rs)
        else:
            fac = -4.0 * s_m[s_idx] * (s_ps[s_idx] - d_ps[d_idx]) / (rs * rs)
        d_ax[d_idx] += fac * DWIJ[0]
        d_ay[d_idx] += fac * DWIJ[1]
        d_az[d_idx] += fac * DWIJ[2]

    def reduce(self, dst, t, dt):
        # the density solve's iterations and residual, for the case's history
        dst.ppe[2] = dst.cg[5]
        dst.ppe[3] = dst.cg[4]
