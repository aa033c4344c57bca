"""Single-phase incompressible SPH: Cummins–Rudman projection, optional density correction.

References
----------
.. [CumminsRudman1999] S. J. Cummins, M. Rudman, J. Comput. Phys. 152 (1999) 584.
.. [PozorskiWawrenczuk2002] J. Pozorski, A. Wawreńczuk, J. Theor. Appl. Mech. 40
   (2002) 917.
.. [Szewc2012] K. Szewc, J. Pozorski, J.-P. Minier, "Analysis of the incompressibility
   constraint in the smoothed particle hydrodynamics method", Int. J. Numer. Meth.
   Engng 92 (2012) 343.

One step (``ISPHProjectionIntegrator``):

0. at xⁿ: Θ and ρ = mΘ (summation); walls' no-slip velocity; viscous (harmonic
   mean, the Θ form of the WCSPH scheme) and body forces → u* = uⁿ + δt a*;
1. at xⁿ: the projection ∇·(∇p/ρ) = ∇·u*/δt (PCG, :mod:`mpsph.equations.pcg`),
   uⁿ⁺¹ = u* − δt ∇p/ρ, xⁿ⁺¹ = xⁿ + δt (uⁿ + uⁿ⁺¹)/2;
2. at xⁿ⁺¹, ``correction='double'``: ρ̃ by summation, the density PPE
   (1/ρ0)∇·((ρⁿ/ρ0)∇p*) = 1 − ρ̃/ρ0, xⁿ⁺¹ += δr (positions only); with
   ``shift > 0`` (either correction) the Fickian shift is added to δr and u (and
   T) are Taylor-corrected to the displaced position (Lind et al., J. Comput.
   Phys. 231 (2012) 1499; not in the lecture: mpsph's stabiliser, which the
   cavity cases switch on).

``correction='single'`` is the divergence-free projection alone (density
drifts: the lecture's density r.m.s. comparison). Walls: ``'dummy'`` (wall
particles in the particle system with prescribed velocity, Adami et al. 2012
extrapolation for the viscous no-slip term) or ``'ghost'`` (the lecture's mirror
particles u' = 2u_w − u, made each step by
:class:`mpsph.domain.NoSlipMirrorDomainManager`; CPU only).
"""
import math

import numpy as np
from pysph.sph.equation import Group, MultiStageEquations

from mpsph.equations.density import NumberDensitySummation
from mpsph.equations.heat import (ThermalDilatationRHS, ThermalReferenceDensity,
                                  WallTemperatureDirichlet)
from mpsph.equations.isph import (
    DensityCorrectionDisplacement, DensityDeficitRHS, GradientCorrectionMatrix,
    MirrorGhostDensity, MirrorGhostInterfaceDistance, MirrorGhostNormalCopy,
    PhaseInterfaceDistance, PhaseInterfaceNormal, PredictorAccelerationReset,
    PredictorPressureSolution, ProjectionPressureAcceleration, VelocityDivergenceRHS,
    WallNeumannDivergenceRHS, WallNeumannPressureGradient)
from mpsph.equations.pcg import (CG_SIZE, ExactDivergenceProduct, ExactGradientProduct,
                                 ExactPPEStart, ExactProjectionVelocity, MirrorGhostCopy,
                                 MirrorGhostVectorCopy, PPEMeanFreeRHS,
                                 PPEOperatorProduct, PPEStart, PPEUpdateDirection,
                                 PPEUpdateSolution)
from mpsph.equations.interface import ColorGradientNumberDensity, UnitNormalThreshold
from mpsph.equations.surface_tension import (CurvatureRenormalized, CurvatureSmoothing,
                                              SurfaceForceCSF, SurfaceForceProjectionForm)
from mpsph.equations.shifting import FickianShiftDisplacement, ShiftTaylorCorrection
from mpsph.equations.momentum import (
    BodyAcceleration, ViscousForceHarmonicMean, ViscousForceWallNoSlip)
from mpsph.equations.walls import WallExtrapolationAdami, WallMirrorVelocity
from mpsph.schemes import register_scheme
from mpsph.schemes.base import MpsphScheme
from mpsph.schemes.components.heat import ThermalModel
from mpsph.schemes.groups import name_groups
from mpsph.checks import (ParameterError, check_choice, check_non_negative,
                            check_positive, check_range)

CORRECTIONS = ('single', 'double')
# Lind et al. (2012)'s Fickian shifting coefficient A, the cavities' default
LIND_SHIFT = 2.0
WALL_MODELS = ('dummy', 'ghost')
CSF_FORMS = ('balanced', 'brackbill')

OUTPUT_PROPS = ['x', 'y', 'z', 'u', 'v', 'w', 'rho', 'm', 'h', 'p', 'theta', 'pid',
                'gid', 'tag', 'T']


@register_scheme
class ISPHProjectionScheme(MpsphScheme):
    """Single-phase ISPH with the single or double density correction.

    Parameters
    ----------
    fluid : str
        Name of the fluid particle array.
    walls : list of str
        Dummy-wall arrays (``wall_model='dummy'``; empty for ghost walls).
    dim : int
        2 or 3.
    dx : float
        Initial particle spacing.
    rho0, mu : float
        Density (> 0) and dynamic viscosity (>= 0).
    u_ref : float
        Velocity scale for the CFL limit and the blow-up guard, > 0.
    correction : str
        'single' (projection only) or 'double' (+ density correction).
    wall_model : str
        'dummy' or 'ghost'.
    gravity : tuple
        Body acceleration.
    kernel, hdx : str, float
        PySPH kernel name and h/Δx (1..3).
    cfl : float
        δt ≤ cfl·h/u_ref, (0, 1].
    dt_factor : float
        Factor on the time-step limit, (0, 2].
    tolerance : float
        Relative residual of the PCG solves, (0, 0.1].
    max_iterations : int
        Cap on PCG iterations per solve, 1..100000 (reported when hit).
    thermal : ThermalModel or None
        Heat conduction and buoyancy (gravity then acts only through the
        buoyancy: the hydrostatic ρ0 g is in the pressure).
    ppe_stride : int
        Stored PPE neighbours per particle (default: twice the lattice
        neighbour count within the kernel support), 8..2000.
    shift : float
        Coefficient A of the Fickian particle shifting δr = −A h|u|δt ∇C
        (Lind et al. 2012; :class:`mpsph.equations.shifting.FickianShiftDisplacement`),
        0 (off, the lecture's scheme) .. 10; with it the velocity (and T) are
        Taylor-corrected to the shifted position. Lind et al. use A = 2.
    periodic : bool
        The domain is periodic: PySPH's periodic ghosts are made once per step, so
        within a step they take their original's density, PPE solution and search
        direction (``orig``), as the mirror ghosts do.
    phases : list of Phase or None
        Several fluids of unequal density and viscosity in the one fluid array (the
        PPE's scalar products run over one array): each particle carries its phase's
        ρ0 (``rhor``), μ and index (``phase``), :meth:`make_fluid_array` takes the
        index. The operators then weight pairs by volumes and the pair's mean
        density along its segment (``volume_form`` of :mod:`mpsph.equations.pcg`
        and :mod:`mpsph.equations.isph`); ``rho0``/``mu`` are the first phase's and
        the sound speeds are unused. Dummy walls, no heat, no shift.
    incremental : bool or None
        The incremental projection (u* carries −∇pⁿ/ρ, the PPE solves for the
        increment: :class:`mpsph.equations.isph.PredictorPressureSolution`); None
        (default): on with the exact projection (whose velocity it leaves as it is:
        only the solve starts from the increment), off otherwise (measured: moving
        tanks from a jittered start blew up with it at 10:1).
    exact_projection : bool
        The PPE K = A*A of the projection's own gradient A and its adjoint
        (:class:`mpsph.equations.pcg.ExactPPEStart`): uⁿ⁺¹ is the kinetic-energy
        orthogonal projection of u*, at the cost of two sparse products per CG
        iteration. Several phases; dummy walls or none. Walls are not in A nor A*
        (sums over the fluid alone): beside a wall the truncated kernel makes A*(u)
        see the normal velocity (a wall at rest, free slip in the projection; the
        viscous term keeps no slip), and under gravity the correction L_a of the
        fluid's own neighbours keeps A exact for a linear pressure there.
    sigma : float
        Surface tension between the first two phases (>= 0; two phases): the colour
        gradient, unit normal and curvature of the WCSPH scheme
        (:mod:`mpsph.equations.interface`, :mod:`mpsph.equations.surface_tension`)
        and the CSF force in the form ``csf``.
    csf : str
        'balanced' (:class:`mpsph.equations.surface_tension.SurfaceForceProjectionForm`,
        the projection gradient's own form) or 'brackbill' (``SurfaceForceCSF``,
        σκn/⟨ρ⟩).
    curvature_smoothing : bool
        The force takes the interface-weighted Shepard average of κ (one neighbour
        pass more).
    normal_epsilon : float
        Threshold on |n|h for a reliable normal, (0, 1).
    """

    name = 'isph'
    core_params = dict(rho0=1.0, mu=0.0, u_ref=1.0, correction='double', wall_model='dummy',
                       gravity=(0.0, 0.0, 0.0), kernel='QuinticSpline', hdx=1.0, cfl=0.25,
                       tolerance=1e-4, max_iterations=2000, thermal=None, ppe_stride=None,
                       shift=0.0, phases=None, periodic=False,
                       incremental=None, exact_projection=False, sigma=0.0,
                       csf='balanced', curvature_smoothing=False, normal_epsilon=0.02)

    def __init__(self, fluid='fluid', walls=(), dim=2, dx=None, **kw):
        self.fluid = fluid
        self.walls = list(walls)
        super().__init__(fluids=[fluid], solids=self.walls, dim=dim, dx=dx, **kw)

    def check(self):
        if not isinstance(self.fluid, str) or not self.fluid.isidentifier():
            raise ParameterError(f"mpsph: fluid name must be an identifier (got {self.fluid!r})")
        self.walls = list(self.walls)
        self.gravity = tuple(self.gravity)
        check_choice('correction', self.correction, CORRECTIONS)
        check_choice('wall_model', self.wall_model, WALL_MODELS)
        check_positive('rho0', self.rho0)
        check_non_negative('mu', self.mu)
        check_positive('u_ref', self.u_ref)
        check_range('cfl', self.cfl, lo=0.0, hi=1.0, lo_open=True)
        check_range('tolerance', self.tolerance, lo=0.0, hi=0.1, lo_open=True)
        check_range('max_iterations', self.max_iterations, lo=1, hi=100000)
        check_range('shift', self.shift, lo=0.0, hi=10.0)
        if len(self.gravity) != 3:
            raise ParameterError("mpsph: 'gravity' must be (gx, gy, gz)")
        if self.wall_model == 'ghost' and self.walls:
            raise ParameterError(
                "mpsph: wall_model='ghost' makes mirror particles; it takes no wall "
                f"arrays (got walls={self.walls})")
        if self.thermal is not None:
            if not isinstance(self.thermal, ThermalModel):
                raise ParameterError("mpsph: 'thermal' must be a ThermalModel or None")
            self.thermal.check(self.walls)
            if not self.thermal.boussinesq and self.correction != 'double':
                raise ParameterError(
                    "mpsph: the non-Boussinesq model needs correction='double' (the "
                    "density correction drives ρ to ρ0(1 − β(T − T0)))")
        if self.phases is not None:
            self.check_phases()
        self.exact_projection = bool(self.exact_projection)
        check_non_negative('sigma', self.sigma)
        check_choice('csf', self.csf, CSF_FORMS)
        check_range('normal_epsilon', self.normal_epsilon, lo=0.0, hi=1.0, lo_open=True,
                    hi_open=True)
        self.curvature_smoothing = bool(self.curvature_smoothing)
        if self.sigma > 0 and (self.phases is None or len(self.phases) != 2):
            raise ParameterError("mpsph: ISPH surface tension (sigma > 0) takes two phases")
        if self.exact_projection and (self.phases is None or self.wall_model == 'ghost'):
            raise ParameterError(
                "mpsph: ISPH exact_projection takes several phases and dummy walls or none "
                f"(got phases={self.phases is not None}, wall_model={self.wall_model!r})")
        # resolved anew on every configure (a later hdx or dim changes the default)
        stride = self.default_ppe_stride() if self.ppe_stride is None else self.ppe_stride
        self.stride = int(check_range('ppe_stride', stride, lo=8, hi=2000))
        self.fluids = [self.fluid]
        self.solids = list(self.walls)

    def check_phases(self):
        from mpsph.schemes.phase import Phase
        self.phases = list(self.phases)
        if len(self.phases) < 2 or not all(isinstance(p, Phase) for p in self.phases):
            raise ParameterError("mpsph: ISPH 'phases' must be two or more Phase objects "
                                 f"(got {self.phases!r})")
        for what, bad in (("wall_model='ghost'", self.wall_model == 'ghost'),
                          ('a thermal model', self.thermal is not None),
                          ('shift > 0', self.shift > 0)):
            if bad:
                raise ParameterError(f"mpsph: ISPH with several phases takes dummy walls, "
                                     f"no heat and no shift (got {what})")
        self.rho0 = self.phases[0].rho0
        self.mu = self.phases[0].mu

    @property
    def incremental_projection(self):
        """Whether the step is the incremental projection (``incremental``; None: with
        the exact projection)."""
        if self.incremental is None:
            return self.exact_projection
        return bool(self.incremental)

    @property
    def volume_form(self):
        """1 with several phases: the operators weight pairs by volumes."""
        return int(self.phases is not None)

    def default_ppe_stride(self):
        """Twice the lattice neighbours within the kernel support (3h, as the
        quintic spline's; the Wendland/cubic supports are smaller)."""
        r = 3.0 * self.hdx
        ball = math.pi * r * r if self.dim == 2 else 4.0 / 3.0 * math.pi * r ** 3
        return int(2 * ball) + 8

    @property
    def nu(self):
        """The largest kinematic viscosity (its time-step limit)."""
        if self.phases is not None:
            return max(p.nu for p in self.phases)
        return self.mu / self.rho0

    def speed_limit(self):
        """Speed above which a run counts as blown up (20 × u_ref)."""
        return 20.0 * self.u_ref

    def core_dt_limits(self):
        h = self.h
        lim = {'cfl': self.cfl * h / self.u_ref}
        if self.nu > 0:
            lim['viscous'] = 0.125 * h * h / self.nu
        g = math.sqrt(sum(gi * gi for gi in self.gravity))
        if g > 0:
            lim['body_force'] = self.body_force_limit(g)
        th = self.thermal
        if th is not None:
            lim['thermal'] = th.dt_limit(h, self.rho0)
        if self.sigma > 0:
            rho_bar = 0.5 * (self.phases[0].rho0 + self.phases[1].rho0)
            lim['capillary'] = 0.25 * math.sqrt(rho_bar * h ** 3 / (2 * math.pi * self.sigma))
        return lim

    def thermal_values(self, coords):
        """Initial thermal properties of the fluid (none without a thermal model)."""
        th = self.thermal
        if th is None:
            return {}
        return dict(kth=th.k, cp=th.cp, T=th.T0)

    # -- command line ----------------------------------------------------
    def add_core_options(self, group):
        group.add_argument('--correction', choices=CORRECTIONS, default=None,
                           help="ISPH: 'single' (projection) or 'double' "
                                "(+ density correction, default).")
        group.add_argument('--ppe-tolerance', type=float, default=None, dest='tolerance',
                           help='ISPH: relative residual of the PCG solves, (0, 0.1].')
        group.add_argument('--ppe-max-iterations', type=int, default=None,
                           dest='max_iterations',
                           help='ISPH: cap on PCG iterations per solve.')
        group.add_argument('--cfl', type=float, default=None,
                           help='ISPH: dt <= cfl*h/U, (0, 1].')
        group.add_argument('--csf', choices=CSF_FORMS, default=None,
                           help="ISPH: the CSF force's form, 'balanced' (the projection "
                                "gradient's, default) or 'brackbill' (σκn/<ρ>).")
        group.add_argument('--shift', type=float, default=None,
                           help='ISPH: Fickian particle shifting coefficient A '
                                '(Lind et al. 2012: 2), 0 (off) .. 10.')

    def core_option_names(self):
        # --dt-factor, --hdx, --curvature-smoothing: the common options (defined by the
        # WCSPH scheme where a case offers both)
        return ('correction', 'tolerance', 'max_iterations', 'cfl', 'shift', 'dt_factor',
                'hdx', 'csf', 'curvature_smoothing')

    # -- particles -------------------------------------------------------
    def make_fluid_array(self, phase=None, **coords):
        """The fluid array at ``coords``; with several phases ``phase`` is each
        particle's index into them (an int or an array)."""
        rho0, mu = self.rho0, self.mu
        extra = {}
        if self.phases is not None:
            if phase is None:
                raise ParameterError("mpsph: make_fluid_array needs 'phase' (each "
                                     "particle's index into the scheme's phases)")
            k = np.broadcast_to(np.asarray(phase, dtype=int), np.shape(coords['x']))
            if k.min() < 0 or k.max() >= len(self.phases):
                raise ParameterError(f"mpsph: 'phase' indices must be in 0.."
                                     f"{len(self.phases) - 1}")
            rho0 = np.array([p.rho0 for p in self.phases])[k]
            mu = np.array([p.mu for p in self.phases])[k]
            extra = dict(phase=k.astype(float), color=(k == 0).astype(float))
        values = dict(m=rho0 * self.dx ** self.dim, h=self.h, rho=rho0,
                      mu=mu, theta=1.0 / self.dx ** self.dim, rhor=rho0, **extra)
        values.update(self.thermal_values(coords))
        return self.make_array(self.fluid, values, coords)

    def make_wall_array(self, name, **coords):
        values = dict(m=self.rho0 * self.dx ** self.dim, h=self.h, rho=self.rho0,
                      theta=1.0 / self.dx ** self.dim, rhop=self.rho0)
        return self.make_array(name, values, coords)

    def _add_typed_props(self, pa):
        """The stored PPE coefficients and neighbour indices (``stride`` per particle),
        their count ``nnz`` and the mirror ghosts' originals ``orig`` (integers)."""
        if pa.name != self.fluid:
            return
        typed = [('kcoef', 'double', self.stride), ('kcol', 'int', self.stride),
                 ('nnz', 'int', 1), ('orig', 'int', 1), ('gradv', 'double', 9),
                 ('lmat', 'double', 9), ('gradt', 'double', 3)]
        if self.exact_projection:
            typed.append(('kvec', 'double', 3 * self.stride))
        for prop, kind, stride in typed:
            if prop not in pa.properties:
                pa.add_property(prop, type=kind, stride=stride)
                if prop == 'orig':
                    pa.orig[:] = np.arange(pa.get_number_of_particles())
                if pa.gpu is not None:
                    pa.gpu.add_prop(prop, pa.properties[prop])

    def required_props(self, name):
        typed = {'kcoef', 'kcol', 'nnz', 'orig', 'gradv', 'gradt', 'lmat', 'kvec'}
        return [p for p in super().required_props(name) if p not in typed]

    def constants(self, name):
        return {'cg': np.zeros(CG_SIZE), 'ppe': np.zeros(4)} if name == self.fluid else {}

    def output_props(self, name):
        if name != self.fluid:
            return OUTPUT_PROPS + ['ug', 'vg', 'wg']
        extra = ['phase', 'mu'] if self.phases is not None else []
        return OUTPUT_PROPS + ['qw'] + extra + (['kappa'] if self.sigma > 0 else [])

    # -- solver and equations -------------------------------------------
    def steppers(self):
        from mpsph.schemes.steps import ISPHProjectionStep
        return {self.fluid: ISPHProjectionStep()}

    def configure_solver(self, kernel=None, integrator_cls=None,
                         extra_steppers=None, **kw):
        from mpsph.schemes.steps import (ISPHProjectionIntegrator,
                                         ISPHDensityCorrectedIntegrator)
        if integrator_cls is None:
            # a third evaluation (at xⁿ⁺¹) for the density correction and/or the shift
            integrator_cls = (ISPHDensityCorrectedIntegrator
                              if self.correction == 'double' or self.shift > 0
                              else ISPHProjectionIntegrator)
        self.make_solver(integrator_cls, self.steppers(), kernel=kernel,
                         extra_steppers=extra_steppers, **kw)

    def _cg_groups(self, head, start, product):
        """The groups of one PCG solve: ``head`` (the right-hand side's groups), the
        ``start`` equation, then the iteration of the operator's ``product`` groups,
        the update of the solution and of the direction."""
        f = self.fluid
        ghost = self.copies_ghosts()

        def copy():
            return [Group(equations=[MirrorGhostCopy(dest=f, sources=None)], real=False)
                    ] if ghost else []

        body = copy() + list(product) + [
            Group(equations=[PPEUpdateSolution(dest=f, sources=None,
                                               tolerance=self.tolerance)]),
            Group(equations=[PPEUpdateDirection(dest=f, sources=None)])]
        return list(head) + [Group(equations=[start]),
                             Group(equations=body, iterate=True, min_iterations=1,
                                   max_iterations=self.max_iterations)] + copy()

    def _ppe_groups(self, rhs_equations):
        """The groups of one PPE solve after ``rhs_equations`` (which set rhs, rhop, ps)."""
        f = self.fluid
        head = [Group(equations=rhs_equations),
                Group(equations=[PPEMeanFreeRHS(dest=f, sources=None)])]
        if self.copies_ghosts():
            head.append(Group(equations=[MirrorGhostCopy(dest=f, sources=None)], real=False))
        start = PPEStart(dest=f, sources=[f], stride=self.stride, volume_form=self.volume_form)
        product = [Group(equations=[PPEOperatorProduct(dest=f, sources=None,
                                                       stride=self.stride)])]
        return self._cg_groups(head, start, product)

    def _exact_ppe_groups(self):
        """The groups of the exact projection's solve (its right-hand side included)."""
        f = self.fluid
        cor = int(self.hydrostatic())
        def vcopy():
            return [Group(equations=[MirrorGhostVectorCopy(dest=f, sources=None)],
                          real=False)] if self.copies_ghosts() else []

        head = [Group(equations=[ExactProjectionVelocity(dest=f, sources=None,
                                                         corrected=cor)])] + vcopy()
        start = ExactPPEStart(dest=f, sources=[f], stride=self.stride, corrected=cor,
                              tolerance=self.tolerance)
        product = [Group(equations=[ExactGradientProduct(dest=f, sources=None,
                                                         stride=self.stride,
                                                         corrected=cor)])] + vcopy() + [
            Group(equations=[ExactDivergenceProduct(dest=f, sources=None,
                                                    stride=self.stride)])]
        return self._cg_groups(head, start, product)

    def _density_groups(self):
        f, walls = self.fluid, self.walls
        eqs = [NumberDensitySummation(dest=f, sources=[f] + walls)]
        th = self.thermal
        if th is not None and not th.boussinesq:
            eqs.append(ThermalReferenceDensity(dest=f, sources=None, rho0=self.rho0,
                                               beta=th.beta, T0=th.T0))
        eqs += [NumberDensitySummation(dest=w, sources=[f] + walls) for w in walls]
        groups = [Group(equations=eqs)]
        if self.copies_ghosts():
            groups.append(Group(equations=[MirrorGhostDensity(dest=f, sources=None)],
                                real=False))
        return groups

    def copies_ghosts(self):
        """Whether ghosts (mirror or periodic) copy their original's values."""
        return self.wall_model == 'ghost' or bool(self.periodic)

    def hydrostatic(self):
        """Whether the pressure carries the body force (gravity not folded into it by a
        thermal model): the projection's gradient then takes the kernel-gradient
        correction (:class:`mpsph.equations.isph.GradientCorrectionMatrix`) and the
        dummy walls are Neumann walls."""
        return self.thermal is None and any(self.gravity)

    def neumann_walls(self):
        """Whether the dummy walls enter the projection as Neumann walls
        (:class:`mpsph.equations.isph.WallNeumannDivergenceRHS`): under a body force
        that the pressure carries (gravity not folded into it by a thermal model).
        Elsewhere the walls' velocity is a source of the divergence alone (the
        cavities' recorded form; measured with the Neumann walls: the cavity at Re 100,
        nx 25, 0.52 % off Ghia's centre lines against 0.92 %, but the heated cavity's
        Nu at nx 20 7.3 % against 2.7 %). The exact projection has no wall terms."""
        return bool(self.walls) and self.hydrostatic() and not self.exact_projection

    def predictor_equations(self):
        """Stage 0: density, wall velocity, viscous and body forces, heat conduction."""
        f, walls = self.fluid, self.walls
        gx, gy, gz = self.gravity
        groups = self._density_groups()
        # read in the projection, after the domain update has copied them to ghosts
        eqs = []
        if self.phases is not None:
            eqs.append(PhaseInterfaceNormal(dest=f, sources=[f]))
        if self.hydrostatic():
            # the exact projection's A sums over the fluid alone (its walls: below)
            eqs.append(GradientCorrectionMatrix(
                dest=f, sources=[f] if self.exact_projection else [f] + walls,
                dim=self.dim, volume_form=self.volume_form))
        if eqs:
            groups.append(Group(equations=eqs))
        if self.phases is not None:
            groups.append(Group(equations=[PhaseInterfaceDistance(
                dest=f, sources=[f], lateral=1.5 * self.dx)]))
            if (self.incremental_projection or self.sigma > 0) and self.copies_ghosts():
                groups.append(Group(equations=[MirrorGhostInterfaceDistance(
                    dest=f, sources=None)], real=False))
        if self.sigma > 0:
            groups += self._normal_groups()
        if walls:
            eqs = [WallExtrapolationAdami(dest=w, sources=[f], gx=gx, gy=gy, gz=gz)
                   for w in walls]
            groups.append(Group(equations=eqs))
            if self.neumann_walls():
                groups.append(Group(equations=[WallMirrorVelocity(dest=w, sources=[f])
                                               for w in walls]))
            if self.thermal is not None and self.thermal.heated_walls:
                groups.append(Group(equations=[
                    WallTemperatureDirichlet(dest=w, sources=[f])
                    for w in self.thermal.heated_walls]))
        eqs = [PredictorAccelerationReset(dest=f, sources=None)]
        if self.incremental_projection:
            # −∇pⁿ/ρ first: the correction L_a multiplies the whole sum of its group
            groups.append(Group(equations=[PredictorPressureSolution(dest=f, sources=None)],
                                real=False))
            groups.append(Group(equations=self._gradient_equations(incremental=0)))
            eqs = []
        if self.nu > 0:
            eqs.append(ViscousForceHarmonicMean(dest=f, sources=[f]))
            if walls:
                eqs.append(ViscousForceWallNoSlip(dest=f, sources=walls))
        if self.thermal is not None:
            eqs += self.thermal.force_equations(f, self.gravity)
        elif gx or gy or gz:
            eqs.append(BodyAcceleration(dest=f, sources=None, gx=gx, gy=gy, gz=gz))
        if self.sigma > 0:
            eqs += self._surface_force_equations()
        if eqs:
            groups.append(Group(equations=eqs))
        return groups

    def _normal_groups(self):
        """The colour gradient and unit normal (and, smoothed, the raw curvature)."""
        f = self.fluid
        groups = [Group(equations=[
            ColorGradientNumberDensity(dest=f, sources=[f], dim=self.dim),
            UnitNormalThreshold(dest=f, sources=None, epsilon=self.normal_epsilon)])]
        if self.copies_ghosts():
            groups.append(Group(equations=[MirrorGhostNormalCopy(dest=f, sources=None)],
                                real=False))
        if self.curvature_smoothing:
            # a ghost keeps the κ copied at the domain update (as in the WCSPH scheme)
            groups.append(Group(equations=[CurvatureRenormalized(dest=f, sources=[f],
                                                                 dim=self.dim)]))
        return groups

    def _surface_force_equations(self):
        """κ (raw, or its smoothed average) and the CSF force, in the force group."""
        f = self.fluid
        smooth = self.curvature_smoothing
        eqs = [CurvatureSmoothing(dest=f, sources=[f]) if smooth else
               CurvatureRenormalized(dest=f, sources=[f], dim=self.dim)]
        if self.csf == 'balanced':
            eqs.append(SurfaceForceProjectionForm(dest=f, sources=[f], sigma=self.sigma,
                                                  corrected=int(self.hydrostatic()),
                                                  smoothed=smooth))
        else:
            rho_mean = 0.5 * (self.phases[0].rho0 + self.phases[1].rho0)
            eqs.append(SurfaceForceCSF(dest=f, sources=None, sigma=self.sigma,
                                       rho_mean=rho_mean, smoothed=smooth))
        return eqs

    def get_equations(self):
        f, walls = self.fluid, self.walls
        stages = [self.predictor_equations()]
        neumann = self.neumann_walls()
        inc = self.incremental_projection
        # the increment's walls are homogeneous Neumann walls: u* carries ∇pⁿ
        gx, gy, gz = (0.0, 0.0, 0.0) if inc else self.gravity
        rhs = [VelocityDivergenceRHS(dest=f, sources=[f] if neumann else [f] + walls,
                                     incremental=int(inc), volume_form=self.volume_form)]
        if neumann:
            rhs.append(WallNeumannDivergenceRHS(dest=f, sources=walls, gx=gx, gy=gy, gz=gz))
        th = self.thermal
        if th is not None and not th.boussinesq:
            rhs.append(ThermalDilatationRHS(dest=f, sources=None, beta=th.beta, T0=th.T0))
        projection = self._exact_ppe_groups() if self.exact_projection else self._ppe_groups(rhs)
        projection.append(Group(equations=self._gradient_equations(incremental=int(inc))))
        stages.append(projection)
        dens = []
        if self.correction == 'double':
            dens = self._density_groups()
            dens += self._ppe_groups([DensityDeficitRHS(dest=f, sources=None,
                                                        volume_form=self.volume_form)])
            dens.append(Group(equations=[
                DensityCorrectionDisplacement(dest=f, sources=[f],
                                              volume_form=self.volume_form)]))
        if self.shift > 0:
            dens.append(Group(equations=self.shift_equations()))
        if dens:
            stages.append(dens)
        return name_groups(MultiStageEquations(stages), 'isph')

    def _gradient_equations(self, incremental):
        """−∇p/ρ of the projection (``incremental``: of the increment φ, whose walls
        carry no hydrostatic support), with the Neumann walls' support under gravity."""
        f = self.fluid
        eqs = [ProjectionPressureAcceleration(dest=f, sources=[f], volume_form=self.volume_form,
                                              corrected=int(self.hydrostatic()),
                                              incremental=incremental)]
        if self.neumann_walls() and not incremental:
            gx, gy, gz = self.gravity
            eqs.append(WallNeumannPressureGradient(dest=f, sources=self.walls, gx=gx, gy=gy,
                                                   gz=gz))
        return eqs

    def shift_equations(self):
        """The shift (fluid and wall sources) and the Taylor correction (fluid)."""
        f = self.fluid
        kernel = self.get_kernel()
        wdx = kernel.kernel([self.dx, 0.0, 0.0], self.dx, self.h)
        return [FickianShiftDisplacement(dest=f, sources=[f] + self.walls,
                                         coefficient=self.shift, wdx=wdx,
                                         accumulate=self.correction == 'double'),
                ShiftTaylorCorrection(dest=f, sources=[f],
                                      temperature=self.thermal is not None)]
