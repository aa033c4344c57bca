"""Equations of state.

References
----------
.. [Pozorski2023] the lecture in ``shared/lecture``: "weakly-compressible variant
   (WCSPH)", p = c² ρ0/γ [(ρ/ρ0)^γ − 1].
.. [Colagrossi2003] A. Colagrossi, M. Landrini, "Numerical simulation of interfacial
   flows by smoothed particle hydrodynamics", J. Comput. Phys. 191 (2003) 448.
"""
from pysph.sph.equation import Equation


class TaitEOSPhase(Equation):
    r"""**Tait equation of state of one phase, with background pressure**

    Lecture (WCSPH) [Pozorski2023]_, with a uniform background pressure
    :math:`p_b` [Colagrossi2003]_:

    .. math::

        p_a = \frac{c_0^2 \rho_0}{\gamma}
              \left[\left(\frac{\rho_a}{\rho_0}\right)^{\gamma} - 1\right] + p_b .

    No neighbour loop: it is evaluated in ``post_loop`` so that it sees the
    density computed in the same group.

    Parameters
    ----------
    rho0, c0, gamma : float
        Reference density, sound speed and exponent of the destination phase.
    p_b : float
        Background pressure.

    Properties: ``d_rho``, ``d_p``.
    """

    def __init__(self, dest, sources, rho0, c0, gamma=7.0, p_b=0.0):
        self.rho0 = rho0
        self.c0 = c0
        self.gamma = gamma
        self.p_b = p_b
        self.B = c0 * c0 * rho0 / gamma
        self.rho0_inv = 1.0 / rho0
        super().__init__(dest, sources)

    def post_loop(self, d_idx, d_rho, d_p):
        ratio = d_rho[d_idx] * self.rho0_inv
        d_p[d_idx] = self.B * (pow(ratio, self.gamma) - 1.0) + self.p_b
