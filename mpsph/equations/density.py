"""Density: number-density summation and the zero-order-consistent continuity form.

References
----------
.. [Pozorski2023] J. Pozorski, M. Olejnik, "Smoothed Particle Hydrodynamics modelling
   of multiphase flows: an overview", Acta Mech. (2023); the lecture in
   ``shared/lecture`` ("Multiphase flow modeling using SPH"), slides on mass
   conservation.
.. [Szewc2012] K. Szewc, J. Pozorski, J.-P. Minier, "Analysis of the incompressibility
   constraint in the SPH method", IJNME 92 (2012) 343.
.. [Molteni2009] D. Molteni, A. Colagrossi, "A simple procedure to improve the pressure
   evaluation in hydrodynamic context using the SPH", Comput. Phys. Commun. 180
   (2009) 861.
"""
from pysph.sph.equation import Equation


class NumberDensitySummation(Equation):
    r"""**Particle number density Θ and density ρ = m Θ by summation**

    Lecture, "a direct summation ... another form (suitable for interfacial
    flows)" [Pozorski2023]_:

    .. math::

        \Theta_a = \sum_b W_{ab}, \qquad \rho_a = m_a \Theta_a .

    Θ depends on the particle positions only, so a density jump of any ratio
    across an interface does not smear into the neighbouring phase (the
    plain :math:`\sum_b m_b W_{ab}` does). Used for walls as well: their Θ is
    geometric and phase independent.

    Properties: ``d_theta``, ``d_rho``, ``d_m``.
    """

    def initialize(self, d_idx, d_theta):
        d_theta[d_idx] = 0.0

    def loop(self, d_idx, d_theta, WIJ):
        d_theta[d_idx] += WIJ

    def post_loop(self, d_idx, d_theta, d_rho, d_m):
        d_rho[d_idx] = d_m[d_idx] * d_theta[d_idx]


class MassDensitySummation(Equation):
    r"""**Standard mass-weighted density summation** (for comparison only)

    Lecture, "a direct summation" [Pozorski2023]_:

    .. math::

        \rho_a = \sum_b m_b W_{ab}, \qquad \Theta_a = \rho_a / m_a .

    Across an interface of density ratio :math:`\rho_1/\rho_2` the light
    particles next to the heavy phase get a density that is far too high;
    this is the failure the Θ form removes (see the stability benchmarks).

    Properties: ``d_theta``, ``d_rho``, ``d_m``, ``s_m``.
    """

    def initialize(self, d_idx, d_rho):
        d_rho[d_idx] = 0.0

    def loop(self, d_idx, d_rho, s_idx, s_m, WIJ):
        d_rho[d_idx] += s_m[s_idx] * WIJ

    def post_loop(self, d_idx, d_theta, d_rho, d_m):
        d_theta[d_idx] = d_rho[d_idx] / d_m[d_idx]


class ContinuityNumberDensity(Equation):
    r"""**Continuity equation in the zero-order-consistent form**

    Lecture, "to assure zero-order consistency, i.e., constant density in a
    uniform stream, another form is used" [Pozorski2023]_:

    .. math::

        \frac{d\rho_a}{dt} = \rho_a \sum_b \mathbf{u}_{ab}\cdot\nabla_a W_{ab}
        \,\Omega_b, \qquad \Omega_b = m_b/\rho_b ,

    and :math:`\Theta_a = \rho_a/m_a` for the Θ-form momentum terms. For wall
    sources :math:`\mathbf{u}_b` is the prescribed wall velocity and
    :math:`\Omega_b = 1/\Theta_b` their geometric volume.

    Properties: ``d_arho``, ``d_rho``, ``d_u``, ``s_u``, ``s_m``, ``s_rho``.
    """

    def initialize(self, d_idx, d_arho):
        d_arho[d_idx] = 0.0

    def loop(self, d_idx, d_arho, d_rho, s_idx, s_m, s_rho, DWIJ, VIJ):
        vijdotdwij = VIJ[0] * DWIJ[0] + VIJ[1] * DWIJ[1] + VIJ[2] * DWIJ[2]
        d_arho[d_idx] += d_rho[d_idx] * vijdotdwij * s_m[s_idx] / s_rho[s_idx]

    def post_loop(self, d_idx, d_theta, d_rho, d_m):
        d_theta[d_idx] = d_rho[d_idx] / d_m[d_idx]


class DensityDiffusionMolteni(Equation):
    r"""**δ-SPH density diffusion** (Eq. (9) in [Molteni2009]_)

    Added to the continuity equation, same-phase sources only (a diffusion of
    density across an interface would mix the phases' densities):

    .. math::

        \left.\frac{d\rho_a}{dt}\right|_\delta = \delta\, h\, c_0
        \sum_b 2\,(\rho_b - \rho_a)\,
        \frac{\mathbf{r}_{ba}\cdot\nabla_a W_{ab}}{r_{ab}^2 + \eta^2}\,
        \Omega_b, \qquad \eta^2 = 0.01 h^2 .

    The lecture recommends :math:`\delta \approx 0.1`. This form does not
    preserve a hydrostatic density gradient exactly (Antuono et al. 2010);
    the error is O(δ h c0 ∇²ρ) and small at the Mach numbers used here.

    Parameters
    ----------
    delta : float
        Non-dimensional diffusion coefficient, 0 <= delta <= 1.
    c0 : float
        Sound speed of the destination phase.

    Properties: ``d_arho``, ``d_rho``, ``d_h``, ``s_rho``, ``s_m``.
    """

    def __init__(self, dest, sources, delta, c0):
        self.delta = delta
        self.c0 = c0
        super().__init__(dest, sources)

    def loop(self, d_idx, d_arho, d_rho, d_h, s_idx, s_rho, s_m, DWIJ, XIJ,
             R2IJ, EPS):
        rbadotdw = -(XIJ[0] * DWIJ[0] + XIJ[1] * DWIJ[1] + XIJ[2] * DWIJ[2])
        psi = 2.0 * (s_rho[s_idx] - d_rho[d_idx]) * rbadotdw / (R2IJ + EPS)
        d_arho[d_idx] += (self.delta * d_h[d_idx] * self.c0 * psi *
                          s_m[s_idx] / s_rho[s_idx])
