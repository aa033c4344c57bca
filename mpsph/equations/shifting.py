"""Particle shifting for the two-phase WCSPH scheme, tangential at the interface.

References
----------
.. [Lind2012] S. J. Lind, R. Xu, P. K. Stansby, B. D. Rogers, "Incompressible
   smoothed particle hydrodynamics for free-surface flows: a generalised diffusion-based
   algorithm for stability and validations for impulsive flows and propagating waves",
   J. Comput. Phys. 231 (2012) 1499, Eqs. (21)–(24), (27)–(29): the Fickian shift
   δr = −A h |u| δt ∇C and, at a free surface, its normal part removed.
.. [Mokos2017] A. Mokos, B. D. Rogers, P. K. Stansby, "A multi-phase particle shifting
   algorithm for SPH simulations of violent hydrodynamics with a large number of
   particles", J. Hydraul. Res. 55 (2017) 143: the same at a two-phase interface
   (shift only along it).
.. [Monaghan2000] J. J. Monaghan, "SPH without a tensile instability", J. Comput.
   Phys. 159 (2000) 290: the pair term R (W/W(Δx))⁴ that breaks up particle pairs.
"""
from math import sqrt

from pysph.sph.equation import Equation


class InterfaceShiftVelocity(Equation):
    r"""**Shift velocity, tangential at the interface** ([Lind2012]_, [Mokos2017]_, [Monaghan2000]_)

    .. math::

        \nabla C_a = V \sum_b \Big[1 + R\Big(\frac{W_{ab}}{W(\Delta x)}\Big)^{4}\Big]
        \nabla_a W_{ab}, \qquad
        \mathbf{u}^s_a = -A\,h\,|\mathbf{u}_a|\,\nabla C_a, \qquad
        \mathbf{u}^s_a \leftarrow (\mathbf{I} - \hat{\mathbf{n}}_a\hat{\mathbf{n}}_a)\,
        \mathbf{u}^s_a \quad\text{where } N_a = 1,

    so that the step moves the particle by δr = u^s δt = −A h |u| δt ∇C
    (Lind's Fickian shift) in addition to its velocity, and a particle in the
    interface band (a reliable normal, N = 1) only along the interface: a
    shift across it would carry a particle into the other phase.

    ∇C is the gradient of the concentration of particles whatever their phase,
    summed over every phase and the walls with the lattice volume V = Δx^d for
    every neighbour (the phases share one spacing), so it is smooth across the
    interface and a wall's dummy particles push a fluid particle off the wall
    it comes too close to. It is zero on a regular lattice, whatever its
    spacing ratio; Monaghan's pair term (R = ``tensile`` = 0.2; ``wdx`` =
    W(Δx, h), given by the scheme) makes a clump or a column of close pairs
    push itself apart.

    The shift is proportional to the particle's own speed, so it stops with
    the flow: it heals the particle arrangement a large deformation leaves
    behind (the columns of a drop spreading to a small angle) and cannot move
    a drop at rest. The velocity is not Taylor-corrected to the new position
    (the shift per step is a small fraction of |u| δt). For the two phases of
    an interface; in the force group, after the unit normal is final: the loop
    shares the pressure force's neighbour pass, post_loop reads n̂.

    Properties: ``d_us, d_vs, d_ws``, ``d_gcx, d_gcy, d_gcz``, ``d_u, d_v, d_w``,
    ``d_h``, ``d_nflag``, ``d_nhx, d_nhy, d_nhz``.
    """

    def __init__(self, dest, sources, coefficient, volume, wdx, tensile=0.2):
        self.coefficient = coefficient
        self.volume = volume
        self.wdx = wdx
        self.tensile = tensile
        super().__init__(dest, sources)

    def initialize(self, d_idx, d_gcx, d_gcy, d_gcz):
        d_gcx[d_idx] = 0.0
        d_gcy[d_idx] = 0.0
        d_gcz[d_idx] = 0.0

    def loop(self, d_idx, d_gcx, d_gcy, d_gcz, WIJ, DWIJ):
        q = WIJ / self.wdx
        q2 = q * q
        fac = self.volume * (1.0 + self.tensile * q2 * q2)
        d_gcx[d_idx] += fac * DWIJ[0]
        d_gcy[d_idx] += fac * DWIJ[1]
        d_gcz[d_idx] += fac * DWIJ[2]

    def post_loop(self, d_idx, d_us, d_vs, d_ws, d_gcx, d_gcy, d_gcz, d_u, d_v, d_w,
                  d_h, d_nflag, d_nhx, d_nhy, d_nhz):
        umag = sqrt(d_u[d_idx] * d_u[d_idx] + d_v[d_idx] * d_v[d_idx] +
                    d_w[d_idx] * d_w[d_idx])
        dcoef = self.coefficient * d_h[d_idx] * umag
        us = -dcoef * d_gcx[d_idx]
        vs = -dcoef * d_gcy[d_idx]
        ws = -dcoef * d_gcz[d_idx]
        if d_nflag[d_idx] > 0.5:
            dot = us * d_nhx[d_idx] + vs * d_nhy[d_idx] + ws * d_nhz[d_idx]
            us -= dot * d_nhx[d_idx]
            vs -= dot * d_nhy[d_idx]
            ws -= dot * d_nhz[d_idx]
        d_us[d_idx] = us
        d_vs[d_idx] = vs
        d_ws[d_idx] = ws
