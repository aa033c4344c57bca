"""Predictor-corrector integrator step (used with PySPH's ``PECIntegrator``).

PySPH's ``WCSPHStep`` moves particles with ``ax`` set by an XSPH equation; this
step moves them with their own velocity and needs no extra equation.
"""
from pysph.sph.integrator import Integrator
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

    For the continuity density (:math:`\dot\rho` from the evaluation); with a
    summation density the scheme uses :class:`PECStepVelocity`.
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


class PECStepVelocity(IntegratorStep):
    r"""**Predict-evaluate-correct step for u and x (density by summation)**

    :class:`PECStepVelocityDensity` without ρ: with a summation density the
    evaluation sets ρ, and a step that wrote ρ = ρⁿ back would leave the
    stored (output) ρ at its initial value for ever.
    """

    def initialize(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0,
                   d_w0, d_u, d_v, d_w):
        d_x0[d_idx] = d_x[d_idx]
        d_y0[d_idx] = d_y[d_idx]
        d_z0[d_idx] = d_z[d_idx]
        d_u0[d_idx] = d_u[d_idx]
        d_v0[d_idx] = d_v[d_idx]
        d_w0[d_idx] = d_w[d_idx]

    def stage1(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dtb2 * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dtb2 * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dtb2 * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * d_u[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * d_v[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * d_w[d_idx]

    def stage2(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dt * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dt * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * (d_u0[d_idx] + d_u[d_idx])
        d_y[d_idx] = d_y0[d_idx] + dtb2 * (d_v0[d_idx] + d_v[d_idx])
        d_z[d_idx] = d_z0[d_idx] + dtb2 * (d_w0[d_idx] + d_w[d_idx])


class PECStepVelocityShift(IntegratorStep):
    r"""**:class:`PECStepVelocity` with a particle shift in the corrector**

    .. math:: \mathbf{x}^{n+1} = \mathbf{x}^n + \tfrac{\delta t}{2}(\mathbf{u}^n +
              \mathbf{u}^{n+1}) + \delta t\,\mathbf{u}^s

    with the shift velocity u^s of the midpoint evaluation
    (:class:`mpsph.equations.shifting.InterfaceShiftVelocity`); the velocity is
    not changed. Every stage is written out: PySPH's OpenCL and CUDA code
    generation takes only the methods a step class defines itself.
    """

    def initialize(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0,
                   d_w0, d_u, d_v, d_w):
        d_x0[d_idx] = d_x[d_idx]
        d_y0[d_idx] = d_y[d_idx]
        d_z0[d_idx] = d_z[d_idx]
        d_u0[d_idx] = d_u[d_idx]
        d_v0[d_idx] = d_v[d_idx]
        d_w0[d_idx] = d_w[d_idx]

    def stage1(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dtb2 * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dtb2 * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dtb2 * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * d_u[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * d_v[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * d_w[d_idx]

    def stage2(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, d_us, d_vs, d_ws, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dt * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dt * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * (d_u0[d_idx] + d_u[d_idx]) + dt * d_us[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * (d_v0[d_idx] + d_v[d_idx]) + dt * d_vs[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * (d_w0[d_idx] + d_w[d_idx]) + dt * d_ws[d_idx]


class PECStepVelocityDensityShift(IntegratorStep):
    r"""**:class:`PECStepVelocityDensity` with a particle shift in the corrector**

    The shift of :class:`PECStepVelocityShift` for the continuity density (a free
    surface): the shifted particle carries its ρ (no δr·∇ρ correction, of the order of
    the weakly compressible density variation times δr/h).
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
               d_u, d_v, d_w, d_au, d_av, d_aw, d_rho, d_rhon, d_arho, d_us, d_vs,
               d_ws, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dt * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dt * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * (d_u0[d_idx] + d_u[d_idx]) + dt * d_us[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * (d_v0[d_idx] + d_v[d_idx]) + dt * d_vs[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * (d_w0[d_idx] + d_w[d_idx]) + dt * d_ws[d_idx]
        d_rho[d_idx] = d_rhon[d_idx] + dt * d_arho[d_idx]


class PECStepVelocityTemperature(IntegratorStep):
    r"""**:class:`PECStepVelocity` with the temperature** (the WCSPH heated cavity)

    .. math:: T^{n+1/2} = T^n + \tfrac{\Delta t}{2}\dot T^{n-1/2},\qquad
              T^{n+1} = T^n + \Delta t\,\dot T^{n+1/2}.

    The velocity and position updates are :class:`PECStepVelocity`'s, written out
    (PySPH translates each step method on its own: it cannot call the parent's).
    """

    def initialize(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0,
                   d_w0, d_u, d_v, d_w, d_T, d_Tn):
        d_x0[d_idx] = d_x[d_idx]
        d_y0[d_idx] = d_y[d_idx]
        d_z0[d_idx] = d_z[d_idx]
        d_u0[d_idx] = d_u[d_idx]
        d_v0[d_idx] = d_v[d_idx]
        d_w0[d_idx] = d_w[d_idx]
        d_Tn[d_idx] = d_T[d_idx]

    def stage1(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, d_T, d_Tn, d_aT, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dtb2 * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dtb2 * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dtb2 * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * d_u[d_idx]
        d_y[d_idx] = d_y0[d_idx] + dtb2 * d_v[d_idx]
        d_z[d_idx] = d_z0[d_idx] + dtb2 * d_w[d_idx]
        d_T[d_idx] = d_Tn[d_idx] + dtb2 * d_aT[d_idx]

    def stage2(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
               d_u, d_v, d_w, d_au, d_av, d_aw, d_T, d_Tn, d_aT, dt):
        dtb2 = 0.5 * dt
        d_u[d_idx] = d_u0[d_idx] + dt * d_au[d_idx]
        d_v[d_idx] = d_v0[d_idx] + dt * d_av[d_idx]
        d_w[d_idx] = d_w0[d_idx] + dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + dtb2 * (d_u0[d_idx] + d_u[d_idx])
        d_y[d_idx] = d_y0[d_idx] + dtb2 * (d_v0[d_idx] + d_v[d_idx])
        d_z[d_idx] = d_z0[d_idx] + dtb2 * (d_w0[d_idx] + d_w[d_idx])
        d_T[d_idx] = d_Tn[d_idx] + dt * d_aT[d_idx]


class ISPHProjectionStep(IntegratorStep):
    r"""**ISPH step: predictor, projection, density correction**

    .. math::

        \mathbf{u}^* = \mathbf{u}^n + \delta t\,\mathbf{a}^*;\quad
        \mathbf{u}^{n+1} = \mathbf{u}^* + \delta t\,\mathbf{a}^p,\quad
        \mathbf{x}^{n+1} = \mathbf{x}^n + \tfrac{\delta t}{2}(\mathbf{u}^n + \mathbf{u}^{n+1});
        \quad \mathbf{x}^{n+1} \mathrel{+}= \delta\mathbf{r}\ \text{(stage 3)}.

    ``a*`` (viscous, body forces) from stage 0, ``a^p = −∇p/ρ`` from the
    projection, ``δr`` (in ``ax, ay, az``) from the density correction; the
    temperature T += δt Ṫ (explicit Euler, Ṫ from stage 0; zero without heat).
    """

    def initialize(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0,
                   d_u, d_v, d_w):
        d_x0[d_idx] = d_x[d_idx]
        d_y0[d_idx] = d_y[d_idx]
        d_z0[d_idx] = d_z[d_idx]
        d_u0[d_idx] = d_u[d_idx]
        d_v0[d_idx] = d_v[d_idx]
        d_w0[d_idx] = d_w[d_idx]

    def stage1(self, d_idx, d_u, d_v, d_w, d_au, d_av, d_aw, d_T, d_aT, dt):
        d_u[d_idx] += dt * d_au[d_idx]
        d_v[d_idx] += dt * d_av[d_idx]
        d_w[d_idx] += dt * d_aw[d_idx]
        d_T[d_idx] += dt * d_aT[d_idx]

    def stage2(self, d_idx, d_x0, d_y0, d_z0, d_x, d_y, d_z, d_u0, d_v0, d_w0, d_u,
               d_v, d_w, d_au, d_av, d_aw, dt):
        d_u[d_idx] += dt * d_au[d_idx]
        d_v[d_idx] += dt * d_av[d_idx]
        d_w[d_idx] += dt * d_aw[d_idx]
        d_x[d_idx] = d_x0[d_idx] + 0.5 * dt * (d_u0[d_idx] + d_u[d_idx])
        d_y[d_idx] = d_y0[d_idx] + 0.5 * dt * (d_v0[d_idx] + d_v[d_idx])
        d_z[d_idx] = d_z0[d_idx] + 0.5 * dt * (d_w0[d_idx] + d_w[d_idx])

    def stage3(self, d_idx, d_x, d_y, d_z, d_ax, d_ay, d_az):
        d_x[d_idx] += d_ax[d_idx]
        d_y[d_idx] += d_ay[d_idx]
        d_z[d_idx] += d_az[d_idx]


class ISPHProjectionIntegrator(Integrator):
    """Predictor (evaluation 0), projection (evaluation 1) at xⁿ; then the move.

    The domain update after the predictor gives mirror ghosts the predicted
    velocity u*, and the projection's evaluation then searches neighbours again
    (the ghost arrays were rebuilt); with dummy walls both are redundant but
    cheap (measured: one neighbour search per step is 0.3 % of the 900-particle
    cavity's step, 0.14 % at 10 000 particles).
    """

    def initial_acceleration(self, t, dt):
        pass

    def one_timestep(self, t, dt):
        self.initialize()
        self.compute_accelerations(0)
        self.stage1()
        self.update_domain()
        self.compute_accelerations(1)
        self.stage2()
        self.update_domain()
        self.do_post_stage(dt, 1)


class ISPHDensityCorrectedIntegrator(Integrator):
    """As :class:`ISPHProjectionIntegrator`, then the density correction (evaluation 2)
    at xⁿ⁺¹ and the displacement (stage 3)."""

    def initial_acceleration(self, t, dt):
        pass

    def one_timestep(self, t, dt):
        self.initialize()
        self.compute_accelerations(0)
        self.stage1()
        self.update_domain()
        self.compute_accelerations(1)
        self.stage2()
        self.update_domain()
        self.compute_accelerations(2)
        self.stage3()
        self.update_domain()
        self.do_post_stage(dt, 1)
