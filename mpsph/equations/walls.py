"""Dummy wall particles (Adami et al. 2012).

References
----------
.. [Adami2012] S. Adami, X. Y. Hu, N. A. Adams, "A generalized wall boundary
   condition for smoothed particle hydrodynamics", J. Comput. Phys. 231 (2012) 7057.
"""
from math import sqrt

from pysph.sph.equation import Equation


class WallExtrapolationAdami(Equation):
    r"""**Wall pressure and no-slip ghost velocity, Eqs. (22), (23), (27) in [Adami2012]_**

    .. math::

        p_w = \frac{\sum_f p_f W_{wf} + \mathbf{g}\cdot\sum_f \rho_f
              \mathbf{r}_{wf} W_{wf}}{\sum_f W_{wf}}, \qquad
        \tilde{\mathbf{u}}_w = \frac{\sum_f \mathbf{u}_f W_{wf}}{\sum_f W_{wf}},
        \qquad \mathbf{u}^g_w = 2\mathbf{u}_w - \tilde{\mathbf{u}}_w .

    Fixed walls (zero wall acceleration); a wall may slide with a prescribed
    constant velocity ``u, v, w`` (a lid). PySPH's ``SolidWallPressureBC`` and
    ``SetWallVelocity`` compute the same two sums but both accumulate
    ``d_wij`` and so cannot share one neighbour loop; this class does both in
    one pass. The wall's Θ is geometric (number-density summation), so no
    inversion of an equation of state is needed and any number of phases may
    touch the wall.

    Parameters
    ----------
    gx, gy, gz : float
        Body acceleration of the fluid.

    Properties: ``d_p``, ``d_wij``, ``d_uf, d_vf, d_wf``, ``d_ug, d_vg, d_wg``,
    ``d_u, d_v, d_w``, ``s_p``, ``s_rho``, ``s_u, s_v, s_w``.
    """

    def __init__(self, dest, sources, gx=0.0, gy=0.0, gz=0.0):
        self.gx = gx
        self.gy = gy
        self.gz = gz
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_p, d_wij, d_uf, d_vf, d_wf):
        d_p[d_idx] = 0.0
        d_wij[d_idx] = 0.0
        d_uf[d_idx] = 0.0
        d_vf[d_idx] = 0.0
        d_wf[d_idx] = 0.0

    def loop(self, d_idx, d_p, d_wij, d_uf, d_vf, d_wf, s_idx, s_p, s_rho,
             s_u, s_v, s_w, WIJ, XIJ):
        gdotr = self.gx * XIJ[0] + self.gy * XIJ[1] + self.gz * XIJ[2]
        d_p[d_idx] += (s_p[s_idx] + s_rho[s_idx] * gdotr) * WIJ
        d_wij[d_idx] += WIJ
        d_uf[d_idx] += s_u[s_idx] * WIJ
        d_vf[d_idx] += s_v[s_idx] * WIJ
        d_wf[d_idx] += s_w[s_idx] * WIJ

    def post_loop(self, d_idx, d_p, d_wij, d_uf, d_vf, d_wf, d_u, d_v, d_w,
                  d_ug, d_vg, d_wg):
        if d_wij[d_idx] > 1e-12:
            d_p[d_idx] /= d_wij[d_idx]
            d_uf[d_idx] /= d_wij[d_idx]
            d_vf[d_idx] /= d_wij[d_idx]
            d_wf[d_idx] /= d_wij[d_idx]
        d_ug[d_idx] = 2.0 * d_u[d_idx] - d_uf[d_idx]
        d_vg[d_idx] = 2.0 * d_v[d_idx] - d_vf[d_idx]
        d_wg[d_idx] = 2.0 * d_w[d_idx] - d_wf[d_idx]


class WallMirrorVelocity(Equation):
    r"""**The slip mirror image of the fluid's velocity at a fixed or sliding dummy wall**

    .. math::

        \tilde{\mathbf{u}}_w = \frac{\sum_f \mathbf{u}_f W_{wf}}{\sum_f W_{wf}},
        \qquad \hat{\mathbf{n}}_w = \frac{\sum_f \nabla_w W_{wf}}
        {|\sum_f \nabla_w W_{wf}|}, \qquad
        \mathbf{u}^m_w = \tilde{\mathbf{u}}_w
        - 2(\tilde{\mathbf{u}}_w\cdot\hat{\mathbf{n}}_w)\,\hat{\mathbf{n}}_w ,

    the normal n̂_w pointing into the fluid (the direction of the fluid's kernel mass
    seen from the wall particle, exact for a plane wall with a full lattice beside
    it): the Shepard velocity with its normal part reversed. The wall itself does
    not move along its normal (fixed, or sliding like a lid): its own velocity is
    left out, since at a corner the estimated normal is diagonal and a sliding lid's
    velocity would leak into it (measured on the cavity at Re 100, nx 25: centre-line
    r.m.s. error 1.5 % with (ũ − u_w)·n̂ or the no-slip mirror 2u_w − ũ, 0.52 % with
    this). Used by the ISPH projection's Neumann wall
    (:class:`mpsph.equations.isph.WallNeumannDivergenceRHS`); a wall with no fluid
    within its kernel keeps u^m = 0.

    Properties: ``d_umx, d_umy, d_umz``, ``d_wij``, ``d_uf, d_vf, d_wf`` (scratch),
    ``d_gwx, d_gwy, d_gwz`` (scratch), ``s_u, s_v, s_w``.
    """

    def initialize(self, d_idx, d_wij, d_uf, d_vf, d_wf, d_gwx, d_gwy, d_gwz):
        d_wij[d_idx] = 0.0
        d_uf[d_idx] = 0.0
        d_vf[d_idx] = 0.0
        d_wf[d_idx] = 0.0
        d_gwx[d_idx] = 0.0
        d_gwy[d_idx] = 0.0
        d_gwz[d_idx] = 0.0

    def loop(self, d_idx, d_wij, d_uf, d_vf, d_wf, d_gwx, d_gwy, d_gwz, s_idx, s_u, s_v,
             s_w, WIJ, DWIJ):
        d_wij[d_idx] += WIJ
        d_uf[d_idx] += s_u[s_idx] * WIJ
        d_vf[d_idx] += s_v[s_idx] * WIJ
        d_wf[d_idx] += s_w[s_idx] * WIJ
        d_gwx[d_idx] += DWIJ[0]
        d_gwy[d_idx] += DWIJ[1]
        d_gwz[d_idx] += DWIJ[2]

    def post_loop(self, d_idx, d_wij, d_uf, d_vf, d_wf, d_gwx, d_gwy, d_gwz, d_umx, d_umy,
                  d_umz):
        d_umx[d_idx] = 0.0
        d_umy[d_idx] = 0.0
        d_umz[d_idx] = 0.0
        g = (d_gwx[d_idx] * d_gwx[d_idx] + d_gwy[d_idx] * d_gwy[d_idx]
             + d_gwz[d_idx] * d_gwz[d_idx])
        if d_wij[d_idx] > 1e-12 and g > 1e-300:
            g = 1.0 / sqrt(g)
            nx = d_gwx[d_idx] * g
            ny = d_gwy[d_idx] * g
            nz = d_gwz[d_idx] * g
            ux = d_uf[d_idx] / d_wij[d_idx]
            uy = d_vf[d_idx] / d_wij[d_idx]
            uz = d_wf[d_idx] / d_wij[d_idx]
            un = ux * nx + uy * ny + uz * nz
            d_umx[d_idx] = ux - 2.0 * un * nx
            d_umy[d_idx] = uy - 2.0 * un * ny
            d_umz[d_idx] = uz - 2.0 * un * nz
