"""N-phase weakly compressible SPH in the number-density (Θ) form, with CSF surface tension.

References
----------
.. [Pozorski2023] the lecture in ``shared/lecture`` (Pozorski, "Multiphase flow
   modeling using SPH"): Θ-based density, momentum-conserving pressure term,
   harmonic-mean viscosity, CSF surface tension, δ-SPH.
.. [Brackbill1992] J. U. Brackbill, D. B. Kothe, C. Zemach, J. Comput. Phys. 100
   (1992) 335: CSF and the capillary time-step limit.
.. [Adami2012] S. Adami, X. Y. Hu, N. A. Adams, J. Comput. Phys. 231 (2012) 7057:
   dummy-wall boundary condition.

Groups per evaluation (only the ones a scene needs are built):

1. ``density_normal`` (all fluids and walls as destinations; real=False so that
   periodic ghosts carry valid values): Θ and ρ (summation) and the equation of
   state, with ``bulk_viscosity`` the bulk-viscous pressure −ρν_b∇·u; the colour
   gradient and unit normal on the two surface-tension phases.
2. ``walls``: wall pressure and no-slip velocity extrapolated from the fluids
   (only when there are walls; wall particles only).
3. ``forces``: pressure, viscous (harmonic mean, optionally with the (∇u)ᵀ·∇μ
   term; skipped where μ = 0), wall
   no-slip, curvature and CSF, body force; the continuity equation and δ-SPH in
   the continuity variant. The curvature shares this neighbour pass (it needs
   the neighbours' n̂ from group 1 and only the particle's own κ is used by
   its CSF force, in post_loop): one pass fewer than a separate curvature
   group (measured: the three passes cost about the same each). With
   ``curvature_smoothing`` the curvature is a group of its own (``curvature``)
   before this one, whose pass then averages the neighbours' κ. With ``shift``
   the interface phases' shift velocity (the concentration gradient in this
   pass, u^s in post_loop from the final n̂), which the corrector adds to the move.
"""
import argparse
import math

import numpy as np
from pysph.sph.equation import Group
from pysph.sph.scheme import Scheme

from mpsph.equations.density import (
    ContinuityNumberDensity, DensityDiffusionMolteni, MassDensitySummation,
    NumberDensitySummation)
from mpsph.equations.eos import BulkViscousPressure, TaitEOSPhase
from mpsph.equations.heat import WallTemperatureDirichlet
from mpsph.equations.interface import (
    ColorGradientFreeSurface, ColorGradientNumberDensity, CurvatureRenormalized,
    CurvatureSmoothing, InterfaceLength, NormalSmoothing, SurfaceForceCSF,
    UnitNormalThreshold)
from mpsph.equations.momentum import (
    BodyAcceleration, PressureForceDensityWeighted, PressureForceNumberDensity,
    ViscousForceHarmonicMean, ViscousForceWallNoSlip, ViscousTransposeTerm)
from mpsph.equations.shifting import InterfaceShiftVelocity
from mpsph.equations.walls import WallExtrapolationAdami
from mpsph.equations.wetting import (ContactAngleNormal, FreeSurfaceDistance,
                                     InterfaceDistance, WallColorExtrapolation,
                                     PressureForceWallFreeSurface, WallColorSignedDistance,
                                     WallPressureColorWeighted, WallPressureFreeSurface,
                                     WettingBandShiftOff)
from mpsph.schemes import register_scheme
from mpsph.validate import (ParameterError, check_choice, check_non_negative,
                            check_positive, check_range)

KERNELS = ('WendlandQuintic', 'QuinticSpline', 'CubicSpline', 'Gaussian')
DENSITY_FORMS = ('summation', 'continuity', 'mass')
PRESSURE_FORMS = ('theta', 'density_weighted')
# the smallest tangential moment of a free surface's curvature sum
# (CurvatureRenormalized's min_moment; measured on the gas-free 30° sessile drop)
FREE_SURFACE_MIN_MOMENT = 0.1

FLUID_PROPS = [
    'theta', 'p', 'mu', 'color', 'arho', 'rhon', 'x0', 'y0', 'z0', 'u0', 'v0',
    'w0', 'au', 'av', 'aw']
INTERFACE_PROPS = ['nx', 'ny', 'nz', 'nmag', 'nflag', 'nhx', 'nhy', 'nhz',
                   'kappa', 'kden', 'knn', 'cden', 'ksm', 'kw']
VISCOUS_TRANSPOSE_PROPS = ['gxx', 'gxy', 'gxz', 'gyx', 'gyy', 'gyz', 'gzx', 'gzy', 'gzz',
                           'gmx', 'gmy', 'gmz', 'gden']
WALL_PROPS = ['theta', 'p', 'wij', 'uf', 'vf', 'wf', 'ug', 'vg', 'wg']
# with a thermal model (the heated cavity)
THERMAL_FLUID_PROPS = ['T', 'aT', 'Tn', 'kth', 'cp', 'qw']
THERMAL_WALL_PROPS = ['T', 'Tw', 'kth', 'wnx', 'wny', 'wnz', 'wdist']
WETTING_PROPS = ['cwx', 'cwy', 'cwz', 'cwd', 'cww', 'walpha']      # fluids beside a wetting wall
WETTING_WALL_PROPS = ['wnx', 'wny', 'wnz', 'wdepth']      # the wetting walls
# ... and, with wall_color, a colour and a normal of their own
WALL_COLOR_PROPS = (['color'] + INTERFACE_PROPS + WETTING_PROPS +
                    ['ppl', 'pwl', 'ppg', 'pwg'])    # the pressure split by phase
WALL_COLOR_MODELS = ('extension', 'distance')
# ... the 'distance' model's interface distance (fluids) and signed-distance sums (walls)
DISTANCE_PROPS = ['phi', 'phiw', 'pgx', 'plx']
DISTANCE_WALL_PROPS = ['csd', 'csw']
SHIFT_PROPS = ['gcx', 'gcy', 'gcz', 'us', 'vs', 'ws']    # the interface phases, shift > 0
# time-step limits of optional terms: (the term, the option that switches it off), so
# that a run says when one of them sets the step
OPTIONAL_LIMITS = {'viscous_transpose': ('(∇u)ᵀ·∇μ term', '--no-viscous-transpose'),
                   'bulk_viscous': ('bulk viscosity', '--bulk-viscosity 0')}
OUTPUT_PROPS = ['x', 'y', 'z', 'u', 'v', 'w', 'rho', 'm', 'h', 'p', 'theta',
                'pid', 'gid', 'tag', 'color']


class Phase:
    """A fluid phase: name, reference density ρ0, dynamic viscosity μ, sound speed c0.

    Parameters
    ----------
    name : str
        Name of the phase; also the name of its particle array.
    rho0 : float
        Reference density, > 0.
    mu : float
        Dynamic viscosity, >= 0 (0 switches the viscous term off).
    c0 : float
        Artificial sound speed, > 0 (about 10 × the largest expected velocity).
    gamma : float
        Tait exponent, >= 1 (7 for liquids).
    """

    def __init__(self, name, rho0, mu, c0, gamma=7.0):
        if not isinstance(name, str) or not name.isidentifier():
            raise ParameterError(
                f"mpsph: phase name must be an identifier (got {name!r})")
        self.name = name
        self.rho0 = check_positive(f'{name}.rho0', rho0)
        self.mu = check_non_negative(f'{name}.mu', mu)
        self.c0 = check_positive(f'{name}.c0', c0)
        self.gamma = check_range(f'{name}.gamma', gamma, lo=1.0, hi=10.0)

    @property
    def nu(self):
        return self.mu / self.rho0

    def __repr__(self):
        return (f"Phase({self.name!r}, rho0={self.rho0}, mu={self.mu}, "
                f"c0={self.c0}, gamma={self.gamma})")


@register_scheme
class ThetaWCSPHScheme(Scheme):
    """Θ-based N-phase WCSPH with CSF surface tension and dummy walls.

    Parameters
    ----------
    phases : list of Phase
        The fluid phases (one particle array each, named after the phase).
    walls : list of str
        Names of dummy-wall particle arrays.
    slip_walls : list of str
        Those of ``walls`` that are free-slip: they exert pressure but no
        viscous stress (no ``ViscousForceWallNoSlip`` term), so the kernel-
        truncated viscous sum gives ∂u_t/∂n ≈ 0 there.
    dim : int
        2 or 3.
    dx : float
        Initial particle spacing (sets h = hdx·dx and the time-step limits).
    sigma : dict
        ``{(phase_a, phase_b): σ}``; at most one interface with σ > 0.
        ``{(phase, None): σ}``: the free surface of a single phase (no gas
        particles; ``free_surface``), whose colour gradient counts the empty
        space as colour 0 (:class:`mpsph.equations.interface.ColorGradientFreeSurface`)
        and whose CSF force is doubled (the particles carry half the band).
    contact_angle : dict
        ``{wall: θ_D}`` in degrees, 0 < θ_D < 180, measured through the first
        phase of the σ interface: the wall's contact angle
        (:class:`mpsph.equations.wetting.ContactAngleNormal`). Walls not listed
        get no correction (the interface meets them at whatever angle the
        flow gives). Walls of different angles each turn the normals of the
        fluid in their own kernel support (one pass per angle); where two of
        them meet (a corner) the second turns the first's normal. A wetting
        wall's array needs its surface normal and the depth of each particle
        below the surface (``make_wall_array(normal=, depth=)``).
    wall_color : bool
        The wetting walls take the fluid's colour extended along the contact
        angle, a normal turned to it and their pressure jump where that colour
        has it, and enter the fluid's colour gradient and curvature sums
        (:class:`mpsph.equations.wetting.WallColorExtrapolation`,
        :class:`~mpsph.equations.wetting.WallPressureColorWeighted`; default
        on). Off: those sums stop at the wall.
    wall_color_model : str
        How the wetting walls get their colour: ``'extension'``, each fluid
        neighbour's colour carried along its (turned) gradient
        (:class:`~mpsph.equations.wetting.WallColorExtrapolation`), or
        ``'distance'``, a ramp 2Δx wide of the wall particle's signed distance
        to the interface continued at θ_D
        (:class:`~mpsph.equations.wetting.WallColorSignedDistance`, the fluid's
        distance to its interface from
        :class:`~mpsph.equations.wetting.InterfaceDistance` in the force pass;
        default; needs ``dx``).
    normal_smoothing : bool
        Unit normals from the kernel-averaged colour-gradient vectors
        (:class:`mpsph.equations.interface.NormalSmoothing`, after Olejnik &
        Pozorski 2020), before the contact-angle correction; one neighbour pass
        more (default off; the sessile drop's default).
    wetting_width : float
        Blending width δ of the contact-angle correction, 0 < δ ≤ 2h − Δx/2
        (default: that largest value, at which the wall's first dummy layer
        leaves the kernel support).
    gravity : tuple
        Body acceleration (gx, gy, gz).
    pressure_gradient : tuple
        A uniform driving force per unit volume (fx, fy, fz), i.e. −∇p of a
        mean pressure gradient across a periodic box: phase k is accelerated by
        f/ρ0_k (a channel flow driven at equal pressure drop in every phase).
    density : str
        'summation' (Θ, default), 'continuity' (+ δ-SPH) or 'mass'
        (plain Σ m_b W_ab, kept only to show where it fails).
    delta : float
        δ-SPH coefficient for the continuity variant, 0..1 (0 switches it off).
    p_b : float
        Background pressure added to every phase's equation of state.
    kernel : str
        One of ``KERNELS`` (PySPH kernels).
    hdx : float
        h/Δx, within the range the kernel needs (1 to 3).
    dt_factor : float
        Multiplies the scheme's own time-step limit, 0 < factor <= 2.
    normal_epsilon : float
        Threshold on |n| h for a reliable normal.
    csf_density_scaling : bool
        Brackbill's ρ/⟨ρ⟩ scaling of the CSF force (default on).
    curvature_smoothing : bool
        The CSF force takes the interface-weighted Shepard average of κ
        (:class:`mpsph.equations.interface.CurvatureSmoothing`) instead of the
        particle's own κ (default off). It costs one neighbour pass more (the
        curvature gets a group of its own) and pays where the interface is
        near equilibrium: the spurious currents of the static drop at R/Δx =
        40 fall 4.8 × and the sessile drops come to rest; it biases strongly
        deformed interfaces that are only a few h across (Hysing's bubble at
        R/Δx = 5: c_min −9 % against −2 %). Measured in ``docs/benchmarks``.
    viscous_transpose : bool
        Add the (∇u)ᵀ·∇μ part of the Newtonian stress
        (:class:`mpsph.equations.momentum.ViscousTransposeTerm`) to the
        harmonic-mean term, in the force pass of every viscous phase, when the
        phases' viscosities differ (default off; on in the rising bubble: Hysing's
        V_c,max +4.5 → +1.5 %, c_min −3.0 → −0.4 % at nx 40). Explicit, with its own
        time-step limit 0.125 h² ρ_min/Δμ: the interface force reaches the light
        phase's particles, so a light phase beside a much more viscous heavy one
        (1000:1 with μ 100:1) takes a far smaller step.
    bulk_viscosity : float
        Kinematic bulk viscosity ν_b >= 0 of every phase
        (:class:`mpsph.equations.eos.BulkViscousPressure`; default 0, off): damps
        the weakly compressible fluid's acoustic modes at the rate ν_b k²/2 and
        leaves a divergence-free flow alone. Its time-step limit is 0.125 h²/ν_b.
    thermal : mpsph.schemes.isph.ThermalModel or None
        Single phase, Boussinesq only: heat conduction (harmonic mean), the
        Dirichlet wall temperature of its ``heated_walls`` and the buoyancy
        −β(T − T0)g, which replaces gravity (the hydrostatic ρ0g is in the
        pressure); T is integrated by the predictor-corrector step. Its
        time-step limit is 0.125 h²ρ0c_p/k.
    free_surface : bool
        Single phase only: the fluid has a free surface (default: on for one
        phase). Its density then comes from the continuity equation
        (``density='continuity'``, required): a Θ summed over the particles is
        cut by the empty space beyond the surface, and its Shepard correction,
        Θ_a = Σ_b W_ab / Σ_b W_ab/Θ_b, is a weighted mean of the neighbours' Θ
        that stays at its initial value however the fluid is compressed
        (measured on the gas-free sessile drop: every particle's pressure the
        same to round-off for 68 steps while the drop collapsed). The walls
        keep their lattice Θ = 1/Δx^d. Beside a wetting wall, the wall's
        pressure term lifts the liquid only where the wall's colour is
        (:class:`mpsph.equations.wetting.PressureForceWallFreeSurface`) and the
        shift stops in the wetting band
        (:class:`mpsph.equations.wetting.WettingBandShiftOff`).
    pressure : str
        'theta' (the lecture's (p_a/Θ_a² + p_b/Θ_b²), default) or
        'density_weighted' (Adami et al. 2013's ρ-weighted inter-particle
        pressure, for stratified layers at large density ratio).
    shift : float
        Coefficient A >= 0 of the Fickian particle shift δr = −A h|u|δt ∇C of the
        surface-tension phases, along the interface in its band
        (:mod:`mpsph.equations.shifting`; default 0, off; summation density,
        or the continuity density of a free surface, whose shifted particle
        carries its ρ). Not part of the lecture's scheme: it heals the particle
        arrangement a large deformation leaves (a drop spreading to 30°) and
        stops with the flow. ∇C shares the force pass: no pass of its own.
    """

    name = 'theta_wcsph'

    def __init__(self, phases, walls=(), dim=2, dx=None, sigma=None, slip_walls=(),
                 gravity=(0.0, 0.0, 0.0), pressure_gradient=(0.0, 0.0, 0.0),
                 density='summation', delta=0.1,
                 p_b=0.0, kernel='WendlandQuintic', hdx=1.5, dt_factor=1.0,
                 normal_epsilon=0.02, csf_density_scaling=True,
                 free_surface=None, pressure='theta', contact_angle=None,
                 wetting_width=None, wall_color=True, wall_color_model='distance',
                 normal_smoothing=False,
                 curvature_smoothing=False,
                 viscous_transpose=False, bulk_viscosity=0.0, thermal=None, shift=0.0,
                 tf=1.0, pfreq=None):
        self.phases = list(phases)
        self.walls = list(walls)
        self.slip_walls = list(slip_walls)
        self.dx = dx
        self.sigma = dict(sigma or {})
        self.gravity = tuple(gravity)
        self.pressure_gradient = tuple(pressure_gradient)
        self.density = density
        self.delta = delta
        self.p_b = p_b
        self.kernel = kernel
        self.hdx = hdx
        self.dt_factor = dt_factor
        self.normal_epsilon = normal_epsilon
        self.csf_density_scaling = csf_density_scaling
        self.free_surface = free_surface
        self.pressure = pressure
        self.contact_angle = dict(contact_angle or {})
        self.wetting_width = wetting_width
        self.wall_color = wall_color
        self.wall_color_model = wall_color_model
        self.normal_smoothing = normal_smoothing
        self.curvature_smoothing = curvature_smoothing
        self.viscous_transpose = viscous_transpose
        self.bulk_viscosity = bulk_viscosity
        self.thermal = thermal
        self.shift = shift
        self.tf = tf
        self.pfreq = pfreq
        super().__init__(fluids=[p.name for p in self.phases],
                         solids=self.walls, dim=dim)

    # ------------------------------------------------------------------
    # validation and derived values
    def attributes_changed(self):
        if not self.phases:
            raise ParameterError("mpsph: 'phases' must list at least one Phase")
        names = [p.name for p in self.phases]
        if len(set(names)) != len(names) or set(names) & set(self.walls):
            raise ParameterError(
                f"mpsph: phase and wall names must be unique (got {names + self.walls})")
        for w in self.slip_walls:
            if w not in self.walls:
                raise ParameterError(
                    f"mpsph: slip wall {w!r} is not one of the walls {self.walls}")
        check_choice('dim', self.dim, (2, 3))
        check_choice('density', self.density, DENSITY_FORMS)
        check_choice('pressure', self.pressure, PRESSURE_FORMS)
        check_choice('kernel', self.kernel, KERNELS)
        check_range('hdx', self.hdx, lo=1.0, hi=3.0)
        check_range('delta', self.delta, lo=0.0, hi=1.0)
        check_range('dt_factor', self.dt_factor, lo=0.0, hi=2.0, lo_open=True)
        check_range('normal_epsilon', self.normal_epsilon, lo=0.0, hi=1.0,
                    lo_open=True, hi_open=True)
        check_non_negative('p_b', self.p_b)
        check_non_negative('bulk_viscosity', self.bulk_viscosity)
        check_range('shift', self.shift, lo=0.0, hi=10.0)
        check_positive('tf', self.tf)
        if self.thermal is not None:
            from mpsph.schemes.isph import ThermalModel
            if not isinstance(self.thermal, ThermalModel):
                raise ParameterError("mpsph: 'thermal' must be a ThermalModel or None")
            if len(self.phases) != 1 or not self.thermal.boussinesq:
                raise ParameterError(
                    "mpsph: the WCSPH scheme's thermal model is single-phase Boussinesq "
                    "(beyond Boussinesq: the ISPH scheme)")
            self.thermal.check(self.walls)
        if self.dx is not None:
            check_positive('dx', self.dx)
        if len(self.gravity) != 3:
            raise ParameterError("mpsph: 'gravity' must be (gx, gy, gz)")
        for i, g in enumerate(self.gravity):
            check_range(f'gravity[{i}]', g)
        if len(self.pressure_gradient) != 3:
            raise ParameterError("mpsph: 'pressure_gradient' must be (fx, fy, fz)")
        for i, f in enumerate(self.pressure_gradient):
            check_range(f'pressure_gradient[{i}]', f)
        self.interface = None
        active = {}
        for key, value in self.sigma.items():
            if len(key) != 2 or key[0] == key[1] or key[0] is None:
                raise ParameterError(
                    f"mpsph: sigma keys are pairs of two different phases, or "
                    f"(phase, None) for a free surface (got {key!r})")
            for n in key:
                if n is not None and n not in names:
                    raise ParameterError(
                        f"mpsph: unknown phase {n!r} in sigma; phases are {names}")
            s = check_non_negative(f'sigma{tuple(key)}', value)
            if s > 0:
                active[tuple(key)] = s
        if len(active) > 1:
            raise ParameterError(
                "mpsph: surface tension on more than one interface is not "
                f"supported by {self.name} (got {sorted(active)})")
        if active:
            (a, b), s = next(iter(active.items()))
            self.interface = (a, b, s)
        # free_surface=None means: on for a single phase (resolved anew on
        # every configure, so a reconfigured scheme does not keep a stale value)
        self.has_free_surface = (len(self.phases) == 1 if self.free_surface is None
                                 else bool(self.free_surface))
        if self.has_free_surface and len(self.phases) > 1:
            raise ParameterError(
                "mpsph: free_surface=True needs a single phase (no air phase)")
        if self.has_free_surface and self.density != 'continuity':
            raise ParameterError(
                f"mpsph: a free surface (a single phase, free_surface=True) needs "
                f"density='continuity': a summed density is cut by the empty space "
                f"beyond it (got density={self.density!r}; free_surface=False for a "
                f"closed box)")
        if self.shift > 0 and ((self.density == 'continuity' and not self.has_free_surface)
                               or self.thermal is not None):
            raise ParameterError("mpsph: 'shift' needs the summation density (or a free "
                                 "surface's continuity density) and no thermal model")
        if self.free_surface_tension() and not self.has_free_surface:
            raise ParameterError(
                "mpsph: surface tension on a free surface, sigma (phase, None), needs "
                "free_surface=True (a single phase)")
        for w, theta in self.contact_angle.items():
            if w not in self.walls:
                raise ParameterError(
                    f"mpsph: contact_angle wall {w!r} is not one of the walls {self.walls}")
            check_range(f'contact_angle[{w!r}]', theta, lo=0.0, hi=180.0,
                        lo_open=True, hi_open=True)
        if self.contact_angle and self.interface is None:
            raise ParameterError(
                "mpsph: contact_angle needs surface tension (a sigma > 0 interface)")
        check_choice('wall_color_model', self.wall_color_model, WALL_COLOR_MODELS)
        if (self.contact_angle and self.wall_color and self.wall_color_model == 'extension'
                and self.free_surface_tension()):
            raise ParameterError(
                "mpsph: a free surface's wall colour is the 'distance' model (the "
                "'extension' of its smoothed colour feeds back on itself and broke the "
                "gas-free sessile drop up; got wall_color_model='extension')")
        if (self.contact_angle and self.wall_color and self.wall_color_model == 'distance'
                and self.dx is None):
            raise ParameterError("mpsph: wall_color_model 'distance' needs the particle "
                                 "spacing 'dx'")
        if self.wetting_width is not None and self.dx is not None:
            check_range('wetting_width', self.wetting_width, lo=0.0,
                        hi=self.max_blending_width(), lo_open=True)
        self.fluids = names
        self.solids = list(self.walls)

    def free_surface_tension(self):
        """Whether the σ interface is a free surface, sigma ``{(phase, None): σ}``."""
        return self.interface is not None and self.interface[1] is None

    def shifted(self, name):
        """Whether phase ``name`` is shifted (``shift`` > 0: the interface's phases)."""
        return self.shift > 0 and self.interface is not None and name in self.interface[:2]

    def phase(self, name):
        for p in self.phases:
            if p.name == name:
                return p
        raise ParameterError(f"mpsph: unknown phase {name!r}")

    @property
    def h(self):
        return self.hdx * self.dx

    def max_blending_width(self, dx=None):
        """The largest δ: the distance from the wall surface at which the first
        layer of dummy particles (Δx/2 deep) leaves the kernel support; beyond it
        a particle cannot measure its distance to the wall. For spacing ``dx``
        (default: the scheme's)."""
        dx = self.dx if dx is None else dx
        return (self.get_kernel().radius_scale * self.hdx - 0.5) * dx

    def blending_width(self):
        """δ of the contact-angle correction: ``wetting_width`` or its largest value."""
        if self.wetting_width is not None:
            return self.wetting_width
        return self.max_blending_width()

    def body_acceleration(self, phase):
        """Gravity plus the driving pressure gradient over the phase's ρ0: (ax, ay, az)."""
        return tuple(gi + fi / phase.rho0 for gi, fi in
                     zip(self.gravity, self.pressure_gradient))

    def dt_limits(self):
        """Time-step limits [s] (without ``dt_factor``), by name."""
        if self.dx is None:
            raise ParameterError("mpsph: the scheme needs 'dx' to compute its time step")
        h = self.h
        lim = {'cfl': 0.25 * h / max(p.c0 for p in self.phases)}
        nu = max(p.nu for p in self.phases)
        if nu > 0:
            lim['viscous'] = 0.125 * h * h / nu
        if self.bulk_viscosity > 0:
            lim['bulk_viscous'] = 0.125 * h * h / self.bulk_viscosity
        th = self.thermal
        if th is not None:
            lim['thermal'] = th.dt_limit(h, self.phases[0].rho0)
        g = max(math.sqrt(sum(a * a for a in self.body_acceleration(p)))
                for p in self.phases)
        if g > 0:
            lim['body_force'] = 0.25 * math.sqrt(h / g)
        if self.transpose_active():
            # the interface force [μ](∇u)ᵀ·n̂ acts on the light phase too: a viscous
            # limit with the jump of μ over the smallest density
            mus = [p.mu for p in self.phases if p.mu > 0]
            lim['viscous_transpose'] = (0.125 * h * h * min(p.rho0 for p in self.phases) /
                                        (max(mus) - min(mus)))
        if self.interface is not None:
            a, b, s = self.interface
            # Brackbill's mean density; a free surface: half the liquid's (no gas)
            rho_bar = 0.5 * (self.phase(a).rho0 + (self.phase(b).rho0 if b else 0.0))
            lim['capillary'] = 0.25 * math.sqrt(rho_bar * h ** 3 / (2 * math.pi * s))
        return lim

    def transpose_active(self):
        """Whether the (∇u)ᵀ·∇μ term is built: asked for, and viscous phases differ in μ."""
        return self.viscous_transpose and len({p.mu for p in self.phases if p.mu > 0}) > 1

    def get_timestep(self):
        return self.dt_factor * min(self.dt_limits().values())

    def speed_limit(self):
        """Speed above which a run counts as blown up: the largest sound speed."""
        return max(p.c0 for p in self.phases)

    # ------------------------------------------------------------------
    # command line
    def add_user_options(self, group):
        group.add_argument(
            '--density', choices=DENSITY_FORMS, default=None,
            help="Density: 'summation' (Θ, default), 'continuity' (+δ-SPH) "
                 "or 'mass' (plain Σ m W, for comparison).")
        group.add_argument(
            '--pressure-form', choices=PRESSURE_FORMS, default=None, dest='pressure',
            help="Pressure term: 'theta' (lecture, default) or 'density_weighted' "
                 "(Adami et al. 2013).")
        group.add_argument('--background-pressure', type=float, default=None, dest='p_b',
                           help='Background pressure added to every phase, >= 0.')
        group.add_argument('--delta', type=float, default=None,
                           help='δ-SPH coefficient (continuity only), 0..1.')
        group.add_argument('--dt-factor', type=float, default=None,
                           dest='dt_factor',
                           help='Factor on the scheme time-step limit, (0, 2].')
        group.add_argument('--hdx', type=float, default=None,
                           help='h/dx ratio, 1..3 (default 1.5).')
        group.add_argument('--normal-epsilon', type=float, default=None,
                           dest='normal_epsilon',
                           help='Threshold on |n|h for reliable normals (0, 1).')
        group.add_argument('--no-csf-density-scaling', action='store_false',
                           dest='csf_density_scaling', default=None,
                           help="Switch off Brackbill's ρ/<ρ> CSF scaling.")
        group.add_argument('--curvature-smoothing', action=argparse.BooleanOptionalAction,
                           dest='curvature_smoothing', default=None,
                           help='Interface-weighted Shepard average of the curvature '
                                'before the CSF force (one neighbour pass more; default '
                                'off, on in the sessile drop).')
        group.add_argument('--viscous-transpose', action=argparse.BooleanOptionalAction,
                           dest='viscous_transpose', default=None,
                           help='Add the (∇u)ᵀ·∇μ part of the viscous stress where the '
                                'viscosity varies (default off).')
        group.add_argument('--bulk-viscosity', type=float, default=None,
                           dest='bulk_viscosity',
                           help='Kinematic bulk viscosity ν_b >= 0 (acoustic damping; '
                                'default 0, off).')
        group.add_argument('--no-wall-color', action='store_false', dest='wall_color',
                           default=None,
                           help='Wetting walls without a colour of their own: the colour '
                                'gradient and curvature sums stop at the wall.')
        group.add_argument('--wall-color-model', choices=WALL_COLOR_MODELS,
                           dest='wall_color_model', default=None,
                           help='How a wetting wall gets its colour: the fluid colour '
                                'extended along n (extension) or the distance to the '
                                'interface continued at theta_D (distance, default).')
        group.add_argument('--shift', type=float, default=None,
                           help='Fickian particle shift coefficient A, 0..10, of the '
                                'interface phases, along the interface in its band '
                                '(default 0, off).')
        group.add_argument('--normal-smoothing', action=argparse.BooleanOptionalAction,
                           dest='normal_smoothing', default=None,
                           help='Unit normals from the kernel-averaged colour-gradient '
                                'vectors (Olejnik & Pozorski 2020; one neighbour pass '
                                'more; default off, on in the sessile drop).')

    def consume_user_options(self, options):
        # --kernel is PySPH's own option (it also sets the solver's kernel)
        kw = {}
        for k in ('density', 'pressure', 'p_b', 'delta', 'dt_factor', 'kernel', 'hdx',
                  'normal_epsilon', 'csf_density_scaling', 'wall_color', 'wall_color_model',
                  'normal_smoothing',
                  'curvature_smoothing', 'viscous_transpose', 'bulk_viscosity', 'shift'):
            v = getattr(options, k, None)
            if v is not None:
                kw[k] = v
        self.configure(**kw)

    # ------------------------------------------------------------------
    # particles
    def make_phase_array(self, name, color=None, rho=None, **coords):
        """Particle array for phase ``name`` on a lattice of spacing ``dx``.

        ``rho`` (default the phase's ρ0) sets the initial density and, through
        m = ρ Δx^d, the density the Θ summation gives: use it to start from a
        known pressure field. Every property gets its value before the array is
        created: with a GPU backend PySPH copies the array to the device then.
        """
        ph = self.phase(name)
        n = len(coords['x'])
        if color is None:
            color = (1.0 if self.interface is not None
                     and name == self.interface[0] else 0.0)
        rho = ph.rho0 if rho is None else rho
        values = dict(m=rho * self.dx ** self.dim, h=self.h, rho=rho,
                      mu=ph.mu, theta=1.0 / self.dx ** self.dim, color=color)
        return self._make_array(name, n, values, coords)

    def lattice_theta(self):
        """Θ Δx^d on the initial lattice: the kernel's lattice sum (1 + its sampling error)."""
        kernel, h = self.get_kernel(), self.h
        r = int(math.ceil(3 * self.hdx)) + 1
        ax = np.arange(-r, r + 1)
        grids = np.meshgrid(*([ax] * self.dim), indexing='ij')
        dist = np.sqrt(sum(g.astype(float) ** 2 for g in grids)).ravel() * self.dx
        return float(sum(kernel.kernel([0.0, 0.0, 0.0], float(d), h) for d in dist)
                     * self.dx ** self.dim)

    def density_for_pressure(self, name, p):
        """Initial density ρ (for ``make_phase_array(rho=...)``) at which phase ``name``
        has pressure ``p`` once Θ is summed on the lattice (inverse Tait EOS)."""
        ph = self.phase(name)
        B = ph.rho0 * ph.c0 ** 2 / ph.gamma
        base = (np.asarray(p, dtype=float) - self.p_b) / B + 1.0
        if np.any(base <= 0):
            raise ParameterError(f"mpsph: pressure below the EOS limit for phase {name!r}")
        return ph.rho0 / self.lattice_theta() * base ** (1.0 / ph.gamma)

    def make_wall_array(self, name, normal=None, depth=None, **coords):
        """Dummy-wall particle array ``name`` (pass u, v, w for a moving wall).

        A wall with a contact angle also needs ``normal`` (its surface's unit
        normal out of the wall, a 3-tuple or three arrays) and ``depth`` (each
        particle's distance below the surface, > 0); :func:`plane_wall_geometry`
        gives both for a plane wall.
        """
        rho_ref = self.phases[0].rho0
        values = dict(m=rho_ref * self.dx ** self.dim, h=self.h, rho=rho_ref,
                      theta=1.0 / self.dx ** self.dim)
        if name in self.contact_angle:
            if normal is None or depth is None:
                raise ParameterError(
                    f"mpsph: wall {name!r} has a contact angle: make_wall_array needs "
                    "its surface 'normal' and the particles' 'depth' below it")
            values.update(wnx=normal[0], wny=normal[1], wnz=normal[2], wdepth=depth)
        return self._make_array(name, len(coords['x']), values, coords)

    def _make_array(self, name, n, values, coords):
        from mpsph.schemes.arrays import scheme_particle_array
        constants = {'S': 0.0} if name in self.fluids else None
        return scheme_particle_array(name, values, coords, self._required_props(name),
                                     self._output_props(name), constants)

    def _required_props(self, name):
        if name in self.fluids:
            props = list(FLUID_PROPS)
            if self.interface is not None and name in self.interface[:2]:
                props += INTERFACE_PROPS
                if self.free_surface_tension():
                    props.append('cs')
            if self.transpose_active():
                props += VISCOUS_TRANSPOSE_PROPS
            if self.bulk_viscosity > 0:
                props.append('divu')
            if self.contact_angle and name in self.interface[:2]:
                props += WETTING_PROPS
                if self.wall_color and self.wall_color_model == 'distance':
                    props += DISTANCE_PROPS
            if self.thermal is not None:
                props += THERMAL_FLUID_PROPS
            if self.shifted(name):
                props += SHIFT_PROPS
            return props
        props = list(WALL_PROPS)
        if self.thermal is not None:
            return props + THERMAL_WALL_PROPS
        if name in self.contact_angle:
            extra = WALL_COLOR_PROPS if self.wall_color else []
            if self.wall_color and self.wall_color_model == 'distance':
                extra = extra + DISTANCE_WALL_PROPS
            return props + WETTING_WALL_PROPS + extra
        return props

    def _output_props(self, name):
        if name in self.fluids:
            extra = (['nx', 'ny', 'nmag', 'kappa'] if self.interface is not None
                     and name in self.interface[:2] else [])
            if self.thermal is not None:
                extra += ['T', 'qw']
            return OUTPUT_PROPS + extra
        props = ['x', 'y', 'z', 'u', 'v', 'w', 'p', 'theta', 'm', 'h', 'rho',
                 'pid', 'gid', 'tag']
        if self.free_surface_tension() and self.wall_color and name in self.contact_angle:
            # the free surface's contour meets the wall through the wall's colour
            props.append('color')
        return props

    def setup_properties(self, particles, clean=True):
        """Add the properties this scheme needs (arrays made elsewhere)."""
        for pa in particles:
            if pa.name not in self.fluids + self.solids:
                continue
            for p in self._required_props(pa.name):
                if p not in pa.properties:
                    pa.add_property(p)
            if pa.name in self.fluids and 'S' not in pa.constants:
                pa.add_constant('S', 0.0)
            pa.set_output_arrays(self._output_props(pa.name))

    # ------------------------------------------------------------------
    # solver and equations
    def get_kernel(self):
        from pysph.base import kernels
        return getattr(kernels, self.kernel)(dim=self.dim)

    def configure_solver(self, kernel=None, integrator_cls=None,
                         extra_steppers=None, **kw):
        from pysph.solver.solver import Solver
        from pysph.sph.integrator import PECIntegrator
        from mpsph.schemes.steps import (PECStepVelocity, PECStepVelocityDensity,
                                         PECStepVelocityDensityShift, PECStepVelocityShift,
                                         PECStepVelocityTemperature)
        continuity = self.density == 'continuity'
        step = PECStepVelocityDensity if continuity else PECStepVelocity
        if self.thermal is not None:
            step = PECStepVelocityTemperature
        shift = PECStepVelocityDensityShift if continuity else PECStepVelocityShift
        steppers = {name: shift() if self.shifted(name) else step()
                    for name in self.fluids}
        if extra_steppers:
            steppers.update(extra_steppers)
        cls = integrator_cls or PECIntegrator
        lim = self.dt_limits()
        binding = min(lim, key=lim.get)
        if binding in OPTIONAL_LIMITS and not getattr(self, '_told', 0):
            self._told = 1      # once: the command line may be processed twice
            others = min(v for k, v in lim.items() if k not in OPTIONAL_LIMITS)
            term, switch = OPTIONAL_LIMITS[binding]
            print(f"mpsph: the {term}'s time-step limit binds: the step is "
                  f"{others / lim[binding]:.1f} × smaller than without it "
                  f"({switch} switches it off)")
        kw.setdefault('dt', self.get_timestep())
        kw.setdefault('tf', self.tf)
        if self.pfreq is not None:
            kw.setdefault('pfreq', self.pfreq)
        self.solver = Solver(dim=self.dim, integrator=cls(**steppers),
                             kernel=kernel or self.get_kernel(),
                             adaptive_timestep=False, **kw)

    def get_equations(self):
        fluids, walls = self.fluids, self.walls
        if self.shift > 0 and self.interface is None:
            raise ParameterError(
                "mpsph: shift needs surface tension (a sigma > 0 interface)")
        everything = fluids + walls
        gx, gy, gz = self.gravity
        st = self.interface
        free = self.free_surface_tension()
        st_phases = [n for n in st[:2] if n is not None] if st else []

        # walls that take part in the colour gradient and curvature sums
        color_walls = [w for w in walls if w in self.contact_angle] if self.wall_color else []
        width = self.blending_width() if self.contact_angle else None

        def same_angle(theta):
            return [w for w in walls if self.contact_angle.get(w) == theta]

        groups = []
        if color_walls:
            # 0. the wetting walls' colour (the fluid's colour changes only by motion)
            if self.wall_color_model == 'distance':
                eqs = [WallColorSignedDistance(dest=w, sources=st_phases,
                                               width=2 * self.dx) for w in color_walls]
            else:
                eqs = [WallColorExtrapolation(dest=w, sources=st_phases) for w in color_walls]
            groups.append(Group(equations=eqs, real=False, name='wall_color'))

        # 1. density, EOS, colour gradient and unit normal
        g1 = []
        for ph in self.phases:
            name = ph.name
            if self.density == 'summation':
                g1.append(NumberDensitySummation(dest=name, sources=everything))
            elif self.density == 'mass':
                g1.append(MassDensitySummation(dest=name, sources=everything))
            g1.append(TaitEOSPhase(dest=name, sources=None, rho0=ph.rho0,
                                   c0=ph.c0, gamma=ph.gamma, p_b=self.p_b))
            if self.bulk_viscosity > 0:
                g1.append(BulkViscousPressure(dest=name, sources=everything,
                                              nu_b=self.bulk_viscosity))
            if name in st_phases:
                if free:
                    g1.append(ColorGradientFreeSurface(
                        dest=name, sources=st_phases + color_walls, volume=self.dx ** self.dim))
                else:
                    g1.append(ColorGradientNumberDensity(
                        dest=name, sources=st_phases + color_walls, dim=self.dim))
                # a free surface's normal only where the support is cut: ∇·r < 0.94 d
                g1.append(UnitNormalThreshold(dest=name, sources=None,
                                              epsilon=self.normal_epsilon,
                                              support_cut=0.94 * self.dim if free else None))
        if not self.has_free_surface:
            # beside a free surface the walls keep their lattice Θ: a sum would be cut
            # by the empty space too (a dummy particle under a contact line then
            # weighs 1.3 × its volume in the fluid's sums)
            g1 += [NumberDensitySummation(dest=w, sources=everything) for w in walls]
        for w in color_walls:
            # the wall's own normal: its colour gradient from the fluid (zero where no
            # fluid is near), turned to the contact angle below (α = 1 inside the wall)
            g1 += [ColorGradientNumberDensity(dest=w, sources=st_phases, dim=self.dim),
                   UnitNormalThreshold(dest=w, sources=None, epsilon=self.normal_epsilon)]
        # 1b. the smoothed normal's direction (needs every neighbour's n: a pass of its
        # own), then the contact-angle correction (walls of one angle share one). The
        # corrections of one particle array share its wall sums (d_cw*): a second angle
        # takes a group of its own (after the first), or its sums would add to the first's
        turn, later = [], {}
        for name in st_phases + color_walls:
            if self.normal_smoothing:
                turn.append(NormalSmoothing(dest=name, sources=st_phases + color_walls))
            thetas = ([self.contact_angle[name]] if name in color_walls
                      else sorted(set(self.contact_angle.values())))
            for k, theta in enumerate(thetas):
                eq = ContactAngleNormal(dest=name, sources=same_angle(theta), theta=theta,
                                        width=width, first=k == 0)
                (later.setdefault(k + 1, []) if k else turn).append(eq)
        if self.normal_smoothing:
            groups.append(Group(equations=g1, real=False, name='density_normal'))
            if turn:
                groups.append(Group(equations=turn, real=False, name='normal'))
        else:
            groups.append(Group(equations=g1 + turn, real=False, name='density_normal'))
        groups += [Group(equations=eqs, real=False, name=f'normal_angle_{k}')
                   for k, eqs in later.items()]

        # 2. wall extrapolation (needs the fluids' pressure from group 1)
        g2 = [WallExtrapolationAdami(dest=w, sources=fluids, gx=gx, gy=gy, gz=gz)
              for w in walls]
        # ... a wetting wall's pressure jump where its colour has it
        # ... beside a free surface, the liquid's pressure where its colour is
        wall_p = WallPressureFreeSurface if free else WallPressureColorWeighted
        g2 += [wall_p(dest=w, sources=None if free else st_phases) for w in color_walls]
        if g2:
            groups.append(Group(equations=g2, real=False, name='walls'))
        th = self.thermal
        if th is not None and th.heated_walls:
            groups.append(Group(equations=[
                WallTemperatureDirichlet(dest=w, sources=fluids) for w in th.heated_walls],
                real=False, name='wall_temperature'))

        smooth = bool(st) and self.curvature_smoothing
        # a free surface's κ only where the band's tangential moment is not tiny
        curv_kw = dict(min_moment=FREE_SURFACE_MIN_MOMENT) if free else {}
        if smooth:
            # 2b. the curvature in a pass of its own: the smoothing in the force
            # pass needs the neighbours' finished κ. Real particles only: a periodic
            # ghost keeps the κ copied from its real particle at the domain update
            # (a ghost's own sum would lack the n̂ beyond the ghost layer)
            groups.append(Group(equations=[
                CurvatureRenormalized(dest=name, sources=st_phases + color_walls,
                                      dim=self.dim, **curv_kw)
                for name in st_phases],
                name='curvature'))

        # 3. forces (and continuity)
        g3 = []
        viscous = [p.name for p in self.phases if p.mu > 0]
        for ph in self.phases:
            name = ph.name
            if self.density == 'continuity':
                g3.append(ContinuityNumberDensity(dest=name, sources=everything))
                if self.delta > 0:
                    g3.append(DensityDiffusionMolteni(
                        dest=name, sources=[name], delta=self.delta, c0=ph.c0))
            pressure_cls = (PressureForceNumberDensity if self.pressure == 'theta'
                            else PressureForceDensityWeighted)
            if free and color_walls:
                # beside a free surface, the wetting walls' pressure lifts the liquid
                # only where their colour is
                g3 += [pressure_cls(dest=name, sources=[n for n in everything
                                                        if n not in color_walls]),
                       PressureForceWallFreeSurface(
                           dest=name, sources=color_walls,
                           density_weighted=self.pressure != 'theta')]
            else:
                g3.append(pressure_cls(dest=name, sources=everything))
            if ph.mu > 0:
                g3.append(ViscousForceHarmonicMean(dest=name, sources=viscous))
                if self.transpose_active():
                    g3.append(ViscousTransposeTerm(dest=name, sources=viscous, dim=self.dim))
                no_slip = [w for w in walls if w not in self.slip_walls]
                if no_slip:
                    g3.append(ViscousForceWallNoSlip(dest=name, sources=no_slip))
            if name in st_phases:
                # κ_a needs only the neighbours' n̂ (group 1), so it shares the
                # force pass; the CSF force uses it in post_loop, after it.
                if smooth:
                    g3.append(CurvatureSmoothing(dest=name, sources=st_phases))
                else:
                    g3.append(CurvatureRenormalized(dest=name,
                                                    sources=st_phases + color_walls,
                                                    dim=self.dim, **curv_kw))
                g3.append(InterfaceLength(dest=name, sources=None))
                if color_walls and self.wall_color_model == 'distance':
                    # for the next evaluation's wall colour, from the final n̂
                    g3.append(FreeSurfaceDistance(dest=name, sources=None) if free else
                              InterfaceDistance(dest=name, sources=st_phases,
                                                lateral=1.5 * self.dx))
                a, b, s = st
                if self.csf_density_scaling and not free:
                    rho_mean = 0.5 * (self.phase(a).rho0 + self.phase(b).rho0)
                else:
                    rho_mean = ph.rho0
                # a free surface's particles carry half the band (its δ integrates
                # to ½): twice the force per particle gives the whole jump σκ
                g3.append(SurfaceForceCSF(dest=name, sources=None,
                                          sigma=2 * s if free else s,
                                          rho_mean=rho_mean, smoothed=smooth))
            if self.shifted(name):
                g3.append(InterfaceShiftVelocity(
                    dest=name, sources=everything, coefficient=self.shift,
                    volume=self.dx ** self.dim,
                    wdx=self.get_kernel().kernel([self.dx, 0.0, 0.0], self.dx, self.h)))
                if free and color_walls:
                    g3.append(WettingBandShiftOff(dest=name, sources=None))
            if th is not None:
                g3 += th.force_equations(name, self.gravity)
                continue
            ax, ay, az = self.body_acceleration(ph)
            if ax or ay or az:
                g3.append(BodyAcceleration(dest=name, sources=None, gx=ax, gy=ay, gz=az))
        groups.append(Group(equations=g3, name='forces'))
        return groups


def plane_wall_geometry(x, y, z, point, normal):
    """``(normal, depth)`` of the dummy particles at ``x, y, z`` below the plane
    through ``point`` with unit normal ``normal`` (out of the wall), for
    ``make_wall_array``; the depth is the particles' distance below the plane."""
    n = np.asarray(normal, dtype=float)
    if n.shape != (3,) or not np.isclose(np.linalg.norm(n), 1.0):
        raise ParameterError(f"mpsph: a wall 'normal' must be a unit 3-vector (got {normal!r})")
    depth = -((np.asarray(x) - point[0]) * n[0] + (np.asarray(y) - point[1]) * n[1] +
              (np.asarray(z) - point[2]) * n[2])
    return tuple(n), depth
