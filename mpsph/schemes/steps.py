"""Predictor-corrector integrator step (used with PySPH's ``PECIntegrator``).

PySPH's ``WCSPHStep`` moves particles with ``ax`` set by an XSPH equation; this
step moves them with their own velocity and needs no extra equation.
"""
from pysph.sph.integrator_step import IntegratorStep


class PECStepVelocityDensity(IntegratorStep):
    r"""**Predict-evaluate-correct step for u, x and ρ**

    .. math::

        \mathbf{u}^{n+1/2} = \mathbf{u}^n + \tfrac{\Delta t}{2}\mathbf{a}^{n-1/2},
        \quad \mathbf{x}^{n+1/2} = \mathbf{x}^n + \tfrac{\Delta t}{2}\mathbf{u}^{n+1/2},
        \quad \rho^{n+1/2} = \rho^n + \tfrac{\Delta t}{2}\dot\rho^{n-1/2};

        \mathbf{u}^{n+1} = \mathbf{u}^n + \Delta t\,\mathbf{a}^{n+1/2},
        \quad \mathbf{x}^{n+1} = \mathbf{x}^n + \tfrac{\Delta t}{2}
        (\mathbf{u}^n + \mathbf{u}^{n+1}),
        \quad \rho^{n+1} = \rho^n + \Delta t\,\dot\rho^{n+1/2}.

    With density by summation :math:`\dot\rho = 0` here and ρ is overwritten
    by the summation at every evaluation.
    """

    def initialize(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0,
                   d_w0, d_u, d_v, d_w, d_rho, d_rhon):
        d_x0[d_idx] = d_x[d_idx]
        d_y0[d_idx] = d_y[d_idx]
        d_z0[d_idx] = d_z[d_idx]
        d_u0[d_idx] = d_u[d_idx]
        d_v0[d_idx] = d_v[d_idx]
        d_w0[d_idx] = d_w[d_idx]
        d_rhon[d_idx] = d_rho[d_idx]

    def stage1(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, d_rho, d_rhon, d_arho, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dtb2 * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dtb2 * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dtb2 * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * d_u[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * d_v[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * d_w[d_idx]
        d_rho[d_idx] = d_rhon[d_idx] + dtb2 * d_arho[d_idx]

    def stage2(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, d_rho, d_rhon, d_arho, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dt * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dt * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * (d_u0[d_idx] + d_u[d_idx])
        d_y[d_idx] = d_y0[d_idx] + dtb2 * (d_v0[d_idx] + d_v[d_idx])
        d_z[d_idx] = d_z0[d_idx] + dtb2 * (d_w0[d_idx] + d_w[d_idx])
        d_rho[d_idx] = d_rhon[d_idx] + dt * d_arho[d_idx]
