"""Surface tension: the curvature of the interface and the CSF force.

References
----------
.. [Brackbill1992] J. U. Brackbill, D. B. Kothe, C. Zemach, "A continuum method for
   modeling surface tension", J. Comput. Phys. 100 (1992) 335.
.. [Adami2010] S. Adami, X. Y. Hu, N. A. Adams, "A new surface-tension formulation for
   multi-phase SPH using a reproducing divergence approximation", J. Comput. Phys.
   229 (2010) 5011.
.. [Pozorski2023] the lecture in ``shared/lecture``: "SPH representation of surface
   tension".

The normals they differentiate are :mod:`mpsph.equations.interface`'s.
"""
from compyle.api import declare
from pysph.sph.equation import Equation

from mpsph.equations.pcg import interface_pair_density


class CurvatureRenormalized(Equation):
    r"""**Curvature κ = −∇·n̂ with a tangentially renormalised divergence**

    Lecture: :math:`\kappa = -\nabla\cdot\hat{\mathbf{n}}` [Pozorski2023]_.
    The divergence is summed over reliable neighbours only (:math:`N_b = 1`),
    which lie in a band about the interface, and renormalised as in
    Eq. (20) of [Adami2010]_ but with the *tangential* part of the moment
    matrix :math:`M = \sum_b N_b (\mathbf{r}_b-\mathbf{r}_a)\otimes
    \nabla_a W_{ab}\,\Omega_b`:

    .. math::

        \kappa_a = -(d-1)\,\frac{\sum_b N_b (\hat{\mathbf{n}}_b -
        \hat{\mathbf{n}}_a)\cdot\nabla_a W_{ab}\,\Omega_b}
        {\operatorname{tr} M - \hat{\mathbf{n}}_a\cdot M\hat{\mathbf{n}}_a}
        \quad (N_a = 1), \qquad \kappa_a = 0 \quad (N_a = 0),

    with :math:`\operatorname{tr}M = \sum_b N_b (\mathbf{r}_b-\mathbf{r}_a)
    \cdot\nabla_a W_{ab}\Omega_b` and :math:`\hat{\mathbf{n}}_a\cdot M
    \hat{\mathbf{n}}_a = \sum_b N_b [(\mathbf{r}_b-\mathbf{r}_a)\cdot
    \hat{\mathbf{n}}_a][\nabla_a W_{ab}\cdot\hat{\mathbf{n}}_a]\Omega_b`.

    Why: the sum equals :math:`\partial_i\hat n_j M_{ij}`, and the gradient of
    a unit normal is purely tangential (:math:`\hat n_j\partial_i\hat n_j = 0`,
    and :math:`\partial_n\hat{\mathbf{n}} = 0` for a distance-like colour),
    so only the tangential block of :math:`M` enters. Along the band the
    kernel support is full (tangential moment ≈ 1 per direction), across it
    it is truncated. Adami's scalar :math:`d/\operatorname{tr}M` therefore
    overestimates κ by the truncated normal moment (measured: +12 % at
    R/Δx = 10); the tangential form removes that bias (tests in
    ``tests/equations/test_interface.py``).

    Parameters
    ----------
    dim : int
        Number of space dimensions (2 or 3).
    min_moment : float
        κ_a = 0 where the tangential moment tr M − n̂·M n̂ is not above it (default
        1e-6: only where it vanishes). The free surface's is 0.1 (the scheme's
        ``FREE_SURFACE_MIN_MOMENT``): measured on the gas-free sessile drop, the
        band's particles have 0.18–0.6, including the contact line's, but in the
        thin film of the 30° drop beside the wall a bulk particle that the surface
        detection flagged had 0.007–0.1 and κ down to −16 (R0/Δx = 10); the drop
        broke up at t = 3.3, and with the floor it holds to t = 40 (32.5°).

    Properties: ``d_kappa``, ``d_kden``, ``d_knn``, ``d_nflag``, ``s_nflag``,
    ``d_nhx, d_nhy, d_nhz``, ``s_nhx, s_nhy, s_nhz``, ``s_m``, ``s_rho``.
    """

    def __init__(self, dest, sources, dim=2, min_moment=1e-6):
        self.dim = dim
        self.min_moment = min_moment
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_kappa, d_kden, d_knn):
        d_kappa[d_idx] = 0.0
        d_kden[d_idx] = 0.0
        d_knn[d_idx] = 0.0

    def loop(self, d_idx, d_kappa, d_kden, d_knn, d_nflag, d_nhx, d_nhy,
             d_nhz, s_idx, s_nflag, s_nhx, s_nhy, s_nhz, s_m, s_rho, DWIJ,
             XIJ):
        if d_nflag[d_idx] > 0.5 and s_nflag[s_idx] > 0.5:
            omb = s_m[s_idx] / s_rho[s_idx]
            dn = ((s_nhx[s_idx] - d_nhx[d_idx]) * DWIJ[0] +
                  (s_nhy[s_idx] - d_nhy[d_idx]) * DWIJ[1] +
                  (s_nhz[s_idx] - d_nhz[d_idx]) * DWIJ[2])
            rdw = -(XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2])
            rn = -(XIJ[0] * d_nhx[d_idx] + XIJ[1] * d_nhy[d_idx] +
                   XIJ[2] * d_nhz[d_idx])
            wn = (DWIJ[0] * d_nhx[d_idx] + DWIJ[1] * d_nhy[d_idx] +
                  DWIJ[2] * d_nhz[d_idx])
            d_kappa[d_idx] += dn * omb
            d_kden[d_idx] += rdw * omb
            d_knn[d_idx] += rn * wn * omb

    def post_loop(self, d_idx, d_kappa, d_kden, d_knn):
        mtt = d_kden[d_idx] - d_knn[d_idx]
        if mtt > self.min_moment:
            d_kappa[d_idx] = -(self.dim - 1.0) * d_kappa[d_idx] / mtt
        else:
            d_kappa[d_idx] = 0.0


class CurvatureSmoothing(Equation):
    r"""**Interface-weighted Shepard average of the curvature** (mpsph's own, after VOF practice)

    .. math::

        \bar\kappa_a = \frac{\sum_b N_b\,|\mathbf{n}_b|\,\kappa_b\,W_{ab}\,
        \Omega_b}{\sum_b N_b\,|\mathbf{n}_b|\,W_{ab}\,\Omega_b}
        \quad (N_a = 1), \qquad \bar\kappa_a = 0 \quad (N_a = 0),

    over the reliable neighbours of both phases, weighted by the interface
    density :math:`\delta_S = |\mathbf{n}|` (particles at the interface's
    centre, whose κ is the most accurate, count most). A curvature smoothing
    in the spirit of the VOF/CSF practice (Williams, Kothe & Puckett 1998;
    Cummins, Francois & Kothe 2005: a convolved curvature reduces spurious
    currents): κ is a second derivative of the colour, so its particle-scale
    noise grows like R/Δx; the average keeps the mean (a constant κ is
    reproduced exactly) and damps that noise.

    Properties: ``d_ksm``, ``d_kw``, ``d_nflag``, ``s_nflag``, ``s_nmag``,
    ``s_kappa``, ``s_m``, ``s_rho``.
    """

    def initialize(self, d_idx, d_ksm, d_kw):
        d_ksm[d_idx] = 0.0
        d_kw[d_idx] = 0.0

    def loop(self, d_idx, d_ksm, d_kw, d_nflag, s_idx, s_nflag, s_nmag, s_kappa,
             s_m, s_rho, WIJ):
        if d_nflag[d_idx] > 0.5 and s_nflag[s_idx] > 0.5:
            w = s_nmag[s_idx] * WIJ * s_m[s_idx] / s_rho[s_idx]
            d_ksm[d_idx] += w * s_kappa[s_idx]
            d_kw[d_idx] += w

    def post_loop(self, d_idx, d_ksm, d_kw):
        if d_kw[d_idx] > 1e-300:
            d_ksm[d_idx] = d_ksm[d_idx] / d_kw[d_idx]
        else:
            d_ksm[d_idx] = 0.0


class SurfaceForceCSF(Equation):
    r"""**Continuum surface force, density-scaled** (Eqs. (13), (19) in [Brackbill1992]_)

    Lecture [Pozorski2023]_: :math:`\mathbf{F}_S = \sigma\kappa\hat{\mathbf{n}}
    \delta_S` with :math:`\delta_S = |\mathbf{n}|`, i.e. a force per unit
    volume :math:`\sigma\kappa\mathbf{n}`. Brackbill's density scaling
    :math:`\rho_a/\langle\rho\rangle` keeps the acceleration of the light
    side bounded at large density ratio while integrating to the same
    Laplace jump across the interface:

    .. math::

        \frac{d\mathbf{u}_a}{dt} \mathrel{+}= N_a\,
        \frac{\sigma}{\langle\rho\rangle}\,\kappa_a\,|\mathbf{n}_a|\,
        \hat{\mathbf{n}}_a,
        \qquad \langle\rho\rangle = \tfrac12(\rho_{0,1} + \rho_{0,2}) .

    Written with :math:`|\mathbf{n}_a|\hat{\mathbf{n}}_a` (equal to
    :math:`\mathbf{n}_a` wherever :math:`N_a = 1`) so that a corrected
    direction :math:`\hat{\mathbf{n}}_a` near a wall
    (:class:`mpsph.equations.wetting.ContactAngleNormal`) turns the force too.

    For equal densities this is :math:`\sigma\kappa_a\mathbf{n}_a/\rho_a`.
    The force is not pairwise antisymmetric, so it conserves total momentum
    only as far as :math:`\sum_a V_a \kappa_a \mathbf{n}_a` vanishes (exactly
    for a closed interface in the continuum, :math:`\oint\kappa\hat{\mathbf{n}}
    ds = 0`). Measured (``tests/schemes/test_invariants.py``): on off-centre
    drops jittered by 0.1Δx the net force is 0.5–1.3 % of
    :math:`\sum_a |\mathbf{F}_a|` at R/Δx = 10–40; on the periodic static drop,
    whose particle set is symmetric, total momentum stays at
    :math:`|\sum m\mathbf{u}|/\sum m|\mathbf{u}| \le 2\cdot10^{-13}` over
    1000 steps; the pressure and viscous terms alone cancel to 2e-17.

    Parameters
    ----------
    sigma : float
        Surface tension coefficient of the interface.
    rho_mean : float
        :math:`\langle\rho\rangle` of the two phases; pass the destination's
        own density to switch the density scaling off.
    smoothed : bool
        Use the smoothed curvature ``d_ksm`` of :class:`CurvatureSmoothing`
        in place of :math:`\kappa_a`.

    Properties: ``d_au, d_av, d_aw``, ``d_kappa``, ``d_ksm``, ``d_nflag``, ``d_nmag``,
    ``d_nhx, d_nhy, d_nhz``.
    """

    def __init__(self, dest, sources, sigma, rho_mean, smoothed=False):
        self.sigma = sigma
        self.rho_mean = rho_mean
        self.coeff = sigma / rho_mean
        self.smoothed = 1.0 if smoothed else 0.0
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_au, d_av, d_aw, d_kappa, d_ksm, d_nflag, d_nmag,
                  d_nhx, d_nhy, d_nhz):
        if d_nflag[d_idx] > 0.5:
            kappa = d_kappa[d_idx]
            if self.smoothed > 0.5:
                kappa = d_ksm[d_idx]
            fac = self.coeff * kappa * d_nmag[d_idx]
            d_au[d_idx] += fac * d_nhx[d_idx]
            d_av[d_idx] += fac * d_nhy[d_idx]
            d_aw[d_idx] += fac * d_nhz[d_idx]


class SurfaceForceProjectionForm(Equation):
    r"""**CSF force in the projection gradient's own form: a balanced force** (mpsph's own)

    The CSF force σκ∇c/ρ [Brackbill1992]_ with ∇c/ρ written as the gradient A of the
    incompressible projection (:class:`mpsph.equations.isph.ProjectionPressureAcceleration`,
    volume form, with the kernel-gradient correction L_a where ``corrected``):

    .. math::

        \frac{d\mathbf{u}_a}{dt} \mathrel{+}= \sigma\kappa_a\,\mathbf{L}_a\sum_b
        \frac{4\,(c_b - c_a)}{(\Theta_a + \Theta_b)\,2\bar\rho_{ab}}\nabla_a W_{ab}
        \quad (N_a = 1),

    c the colour (1 in the first phase), ρ̄_ab the pair's density along its segment
    (:func:`mpsph.equations.pcg.interface_pair_density`). Why: the pressure
    p = p_0 + σκc then balances the force exactly for a uniform κ, the balanced-force
    principle of Francois et al. (2006, J. Comput. Phys. 213:141); with the exact
    projection (:class:`mpsph.equations.pcg.ExactPPEStart`) such a force leaves no
    velocity at all, and only κ's variation along the interface drives a flow. The
    density weighting is that of the pressure term (no Brackbill scaling). κ_a is
    :class:`CurvatureRenormalized`'s (in a group before) or, with ``smoothed``,
    :class:`CurvatureSmoothing`'s ``ksm``.

    Parameters
    ----------
    sigma : float
        Surface tension coefficient.
    corrected : int
        1: the kernel-gradient correction L_a (``lmat``) as the projection's gradient.
    smoothed : bool
        Use the smoothed curvature ``ksm``.

    Properties: ``d_au, d_av, d_aw``, ``d_stx, d_sty, d_stz`` (scratch), ``d_color,
    d_theta, d_rhor, d_dint, d_kappa, d_ksm, d_nflag, d_lmat``, ``s_color, s_theta, s_rhor,
    s_dint``.
    """

    def __init__(self, dest, sources, sigma, corrected=0, smoothed=False):
        self.sigma = sigma
        self.corrected = int(corrected)
        self.smoothed = 1 if smoothed else 0
        super().__init__(dest, sources)

    def _get_helpers_(self):
        return [interface_pair_density]

    def initialize(self, d_idx, d_stx, d_sty, d_stz):
        d_stx[d_idx] = 0.0
        d_sty[d_idx] = 0.0
        d_stz[d_idx] = 0.0

    def loop(self, d_idx, d_stx, d_sty, d_stz, d_color, d_theta, d_rhor, d_dint, s_idx,
             s_color, s_theta, s_rhor, s_dint, DWIJ):
        dc = s_color[s_idx] - d_color[d_idx]
        if dc != 0.0:
            rs = 2.0 * interface_pair_density(d_rhor[d_idx], s_rhor[s_idx], d_rhor[d_idx],
                                              s_rhor[s_idx], d_dint[d_idx], s_dint[s_idx])
            fac = 4.0 * dc / ((d_theta[d_idx] + s_theta[s_idx]) * rs)
            d_stx[d_idx] += fac * DWIJ[0]
            d_sty[d_idx] += fac * DWIJ[1]
            d_stz[d_idx] += fac * DWIJ[2]

    def post_loop(self, d_idx, d_au, d_av, d_aw, d_stx, d_sty, d_stz, d_kappa, d_ksm,
                  d_nflag, d_lmat):
        b = declare('int')
        if d_nflag[d_idx] > 0.5:
            kappa = d_kappa[d_idx]
            if self.smoothed == 1:
                kappa = d_ksm[d_idx]
            x = d_stx[d_idx]
            y = d_sty[d_idx]
            z = d_stz[d_idx]
            if self.corrected == 1:
                b = 9 * d_idx
                x = d_lmat[b + 0] * d_stx[d_idx] + d_lmat[b + 1] * d_sty[d_idx] + \
                    d_lmat[b + 2] * d_stz[d_idx]
                y = d_lmat[b + 3] * d_stx[d_idx] + d_lmat[b + 4] * d_sty[d_idx] + \
                    d_lmat[b + 5] * d_stz[d_idx]
                z = d_lmat[b + 6] * d_stx[d_idx] + d_lmat[b + 7] * d_sty[d_idx] + \
                    d_lmat[b + 8] * d_stz[d_idx]
            fac = self.sigma * kappa
            d_au[d_idx] += fac * x
            d_av[d_idx] += fac * y
            d_aw[d_idx] += fac * z
