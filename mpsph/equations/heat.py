"""Heat conduction (for the differentially heated cavity, issue 4)."""
from pysph.sph.equation import Equation


class HeatConductionHarmonicMean(Equation):
    r"""**Heat conduction with the harmonic-mean conductivity**

    The lecture's form ([Pozorski2023]_; Cleary & Monaghan, J. Comput. Phys.
    148 (1999) 227, Eq. (17)) of :math:`\rho c_p\,dT/dt = \nabla\cdot(k\nabla T)`:

    .. math::

        \frac{dT_a}{dt} = \frac{4}{\rho_a c_{p,a}} \sum_b
        \frac{k_a k_b}{k_a + k_b}\,
        \frac{T_{ab}\,\mathbf{r}_{ab}\cdot\nabla_a W_{ab}}{r_{ab}^2+\eta^2}\,\Omega_b,
        \qquad \Omega_b = \frac{m_b}{\rho_b},\quad \eta^2 = 0.01\,h_{ab}^2,

    with :math:`T_{ab} = T_a - T_b`. With :math:`k_a = k_b = k` the factor is
    :math:`2k`, the usual SPH Laplacian; the harmonic mean makes the heat flux
    continuous across a jump of conductivity (a series of resistances), which
    the arithmetic mean does not (tested on a two-material slab).

    Properties: ``d_T``, ``s_T``, ``d_kth``, ``s_kth`` (conductivity k), ``d_cp``, ``d_rho``,
    ``s_rho``, ``s_m``; result ``d_aT`` (K/s), set to zero in ``initialize``.
    """

    def initialize(self, d_idx, d_aT):
        d_aT[d_idx] = 0.0

    def loop(self, d_idx, d_aT, d_T, d_kth, d_cp, d_rho, s_idx, s_T, s_kth, s_rho, s_m,
             DWIJ, XIJ, R2IJ, EPS):
        ka = d_kth[d_idx]
        kb = s_kth[s_idx]
        kbar = 0.0
        if ka + kb > 0.0:
            kbar = ka * kb / (ka + kb)
        rdw = XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2]
        d_aT[d_idx] += (4.0 * kbar * (d_T[d_idx] - s_T[s_idx]) * rdw / (R2IJ + EPS)
                        * s_m[s_idx] / s_rho[s_idx] / (d_rho[d_idx] * d_cp[d_idx]))
