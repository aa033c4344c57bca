"""Sessile drop on a wetting wall: contact angle, height and base against the exact shapes.

A 2D liquid drop, started as a half-disc of radius R0 on a wall at y = 0, relaxes to the
prescribed contact angle θ_D (Olejnik & Pozorski 2020 contact-angle normal,
:class:`mpsph.equations.wetting.ContactAngleNormal`) in a resolved gas (or without it,
``--no-gas``), in a box periodic in x with a lid at the top. Without gravity (``--eo 0``,
default) the equilibrium is the
circular cap of the drop's area A (reference [D] in ``shared/reference``): R = √(A/(θ −
sinθ cosθ)), base w = 2R sinθ, height h = R(1 − cosθ). With gravity (``--eo``, Eötvös
number Eo = Δρ g d²/σ, d = 2 R0 the diameter of the half-disc of the drop's area) the
equilibrium is the Young–Laplace shape, integrated from the apex
(:func:`mpsph.reference.sessile_drop_profile`); Eo ≫ 1 tends to a puddle of height
2 l_c sin(θ/2), l_c = √(σ/(Δρ g)).

Metrics (:mod:`mpsph.postprocess.wetting`, on the c = 0.5 contour, averaged over the
outputs of the last quarter of the run, with the spread of the angle there):
the apparent contact angle from the circle fitted to the contour above the blending band
(no gravity) and the local angles at both contact lines (quadratics in the arc length
through the contour within 2δ of the wall, extrapolated to it: inside the band where the
model turns the normal), the height (contour top) and base (distance between
the contour's lowest points), against the exact values for the drop's final area
Σ m/ρ (the weakly compressible liquid loses about (σ/R)/(ρ c0²) of its area to the
Laplace pressure). With gravity: also the distance of the contour from the exact
profile (max and r.m.s., over R0). Symmetry: the drop's centroid drift and the
difference of its two local angles.

Model choices (each option switches one off; what each measured, with and without it:
``docs/benchmarks/wetting.md``):

- ``--substrate`` free-slip by default: the equilibrium does not depend on it, and a
  no-slip wall holds the contact line back (it moves only by the numerical slip);
- the substrate's dummy particles take the fluid's colour continued along θ_D, a normal
  at θ_D and their pressure jump where that colour has it (``--no-wall-color``: the
  colour-gradient and curvature sums stop at the wall);
- ``--initial-angle``: the cap of the same area at another angle, to approach the
  equilibrium from the other side (where the contact line stops depends on the way there
  by a fraction of a particle spacing);
- the CSF takes the smoothed curvature (``--no-curvature-smoothing``): the equilibrium
  cap has one curvature, and the raw κ's spurious current keeps a drop from resting;
- the unit normal is the direction of the kernel-averaged colour gradients
  (:class:`mpsph.equations.interface.NormalSmoothing`; ``--no-normal-smoothing``);
- the particles are shifted (``--shift 2``, Lind et al. 2012 along the interface:
  :class:`mpsph.equations.shifting.InterfaceShiftVelocity`; ``--shift 0``): a spreading
  drop flattens its lattice into columns whose noisy curvature holds the apex up; the
  shift stops with the flow. The box holds an even number of lattice columns, so that the
  drop's axis lies between two of them and the run keeps its mirror symmetry;
- the contact-angle normal turns over the δ = 1.75 Δx nearest the substrate
  (``--wetting-width``, in Δx; at most 2h − Δx/2): a wider band pulls the apparent angle
  towards 90°;
- the density-weighted pressure term of Adami et al. (2013) (``--pressure-form theta``:
  the lecture's Θ form, with which a particle-free gap of about 1.5 Δx opens around the
  drop).

The gas sets how fast the drop reaches its equilibrium, not the equilibrium (without
gravity). ``--no-gas`` runs the liquid alone, 6–14 × faster: the free surface's CSF
(:class:`mpsph.equations.interface.ColorGradientFreeSurface`), the continuity density, the
wall's colour from the free surface continued at θ_D and the wall terms of
:mod:`mpsph.equations.wetting_free_surface`, no lid. It is enough at 90°; at other angles
the gas matters (measured: ``docs/benchmarks/wetting.md``). The contour of the gas-free
drop is the c = 0.5 level of the liquid's unnormalised colour with the substrate's.

Defaults: R0 = 1, σ = 1, ρ_L = 1, μ_L from the Ohnesorge number Oh = μ_L/√(ρ_L σ R0) =
0.5 (about critically damped), ρ_L/ρ_G = 10 and μ_L/μ_G = 10 (``--density-ratio``,
``--viscosity-ratio``), c0 = 10 × the larger of the capillary velocity √(σ/(ρ_L R0)) and
√(g R0), the gas c0 × √(ρ_L/ρ_G) (equal stiffness), t_end = 20 √(ρ_L R0³/σ). ``--nx`` is
R0/Δx.
"""
import argparse
import math

import numpy as np

from mpsph.case import MpsphCase, subplots
from mpsph.reference import sessile_cap, sessile_drop_profile
from mpsph.schemes import plane_wall_geometry
from mpsph.checks import ParameterError, check_positive, check_range
from mpsph.measured import MEASURED_HELP as MEASURED

N_OUTPUTS = 20


class SessileDrop(MpsphCase):
    swept = True
    case_name = 'sessile_drop'
    title = 'Sessile drop: contact angle, height, base vs circular cap / Young-Laplace (2D)'
    nx_default = 20
    nx_help = 'particles per initial drop radius, R0/dx'
    nx_range = (6, 400)
    history_every = 50
    # defaults a subclass may change (one place)
    # wetting_width_dx: δ/Δx of the contact-angle normal (None: the scheme's largest,
    # 2h - Δx/2); 1.75 Δx holds all four angles within 2° and the heights within 2 %
    # at R0/Δx = 20, where 2.5 Δx stops the 150° drop at 146.6° (docs/benchmarks/wetting.md)
    defaults = dict(theta=50.0, ohnesorge=0.5, density_ratio=10.0, viscosity_ratio=10.0,
                    substrate='slip', wetting_width_dx=1.75)
    # an equilibrium shape: the smoothed curvature lets it come to rest, the
    # density-weighted pressure closes the gap the Θ form opens between the phases,
    # the smoothed normals keep the R0/Δx = 20 contact lines where they stop and the
    # shift heals the particle columns a drop spreading to a small angle leaves
    # (docs/benchmarks/wetting.md)
    scheme_defaults = {'curvature_smoothing': True, 'pressure': 'density_weighted',
                       'normal_smoothing': True, 'shift': 2.0}

    def case_scheme_defaults(self):
        d = dict(self.scheme_defaults)
        if not self.options.gas:
            # a free surface: the liquid alone (its values: configure_scheme) and the
            # continuity density (a summed one is cut by the empty space)
            from mpsph.schemes import Phase
            d.update(phases=[Phase('liquid', 1, 1, 1)], walls=['substrate'],
                     sigma={('liquid', None): 1.0}, density='continuity')
        return d

    def add_case_options(self, group):
        d = self.defaults
        group.add_argument('--theta', type=float, default=d['theta'],
                           help='Prescribed contact angle θ_D in degrees, (0, 180).')
        group.add_argument('--eo', type=float, default=0.0,
                           help='Eötvös number Δρ g d²/σ (d = 2 R0), 0..1000 (0: no gravity).')
        group.add_argument('--radius', type=float, default=1.0,
                           help='Radius R0 of the half-disc of the drop\'s area.')
        group.add_argument('--initial-angle', type=float, default=90.0,
                           dest='initial_angle',
                           help='Contact angle of the initial circular cap (of the '
                                'half-disc\'s area) in degrees, (0, 180); default 90: the '
                                'half-disc. Above θ_D the drop spreads to equilibrium, '
                                'below it recedes: both sides of a contact-angle hysteresis.')
        group.add_argument('--sigma', type=float, default=1.0, help='Surface tension σ.')
        group.add_argument('--rho-liquid', type=float, default=1.0, dest='rho_liquid',
                           help='Liquid density ρ_L.')
        group.add_argument('--ohnesorge', type=float, default=d['ohnesorge'],
                           help='Oh = μ_L/√(ρ_L σ R0), 1e-3..10: sets μ_L.')
        measured = MEASURED if self.swept else '.'
        group.add_argument('--density-ratio', type=float, default=d['density_ratio'],
                           dest='density_ratio',
                           help='ρ_L/ρ_G, 1..1e4' + measured)
        group.add_argument('--viscosity-ratio', type=float, default=d['viscosity_ratio'],
                           dest='viscosity_ratio', help='μ_L/μ_G, 1e-2..1e4' + measured)
        group.add_argument('--mach-factor', type=float, default=10.0, dest='mach_factor',
                           help='Liquid c0 over max(√(σ/(ρ_L R0)), √(g R0)), 1..1000.')
        group.add_argument('--c-ratio', type=float, default=None, dest='c_ratio',
                           help='c0_gas / c0_liquid, 0.1..100 (default √(ρ_L/ρ_G)).')
        ww = d['wetting_width_dx']
        group.add_argument('--wetting-width', type=float, default=None, dest='wetting_width',
                           help='Blending width δ of the contact-angle normal in units '
                                'of dx, (0, 2 hdx - 0.5] (default: '
                                + ('that largest value' if ww is None else
                                   f'{ww:g}, or that largest value if smaller') + ').')
        group.add_argument('--width', type=float, default=None,
                           help='Box width (periodic; default: the equilibrium base + 3 R0, '
                                'at least 4 R0).')
        group.add_argument('--height', type=float, default=None,
                           help='Box height (default: the taller of R0 and the equilibrium '
                                'height, + 1.5 R0).')
        group.add_argument('--substrate', choices=('slip', 'no_slip'), default=d['substrate'],
                           help='Wall condition for the flow along the substrate (the '
                                'equilibrium does not depend on it; a no-slip wall holds '
                                'the contact line back).')
        group.add_argument('--t-end', type=float, default=None, dest='t_end',
                           help='End time (default 20 √(ρ_L R0³/σ)).')
        group.add_argument('--gas', action=argparse.BooleanOptionalAction, default=True,
                           help='Resolve the gas (default); --no-gas: the liquid alone, '
                                'with the free surface\'s CSF and the continuity density '
                                '(no lid); measured: it meets the goals at 90°, stops 2.5° '
                                'steep at 30° and 50°, and a fast-receding contact line '
                                '(150° from the half-disc) and 50° at nx 20 break up '
                                'without the gas (docs/benchmarks/wetting.md).')

    def consume_case_options(self):
        o = self.options
        self.theta = check_range('theta', o.theta, lo=0.0, hi=180.0, lo_open=True,
                                 hi_open=True)
        self.eo = check_range('eo', o.eo, lo=0.0, hi=1e3)
        self.theta0 = check_range('initial_angle', o.initial_angle, lo=0.0, hi=180.0,
                                  lo_open=True, hi_open=True)
        self.R0 = check_positive('radius', o.radius)
        self.sigma = check_positive('sigma', o.sigma)
        self.rho_l = check_positive('rho_liquid', o.rho_liquid)
        self.oh = check_range('ohnesorge', o.ohnesorge, lo=1e-3, hi=10.0)
        self.ratio = check_range('density_ratio', o.density_ratio, lo=1.0, hi=1e4)
        self.mu_ratio = check_range('viscosity_ratio', o.viscosity_ratio, lo=1e-2, hi=1e4)
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        c_ratio = math.sqrt(self.ratio) if o.c_ratio is None else o.c_ratio
        self.c_ratio = check_range('c_ratio', c_ratio, lo=0.1, hi=100.0)
        self.substrate = o.substrate
        self.gas = bool(o.gas)
        self.wetting_width = (None if o.wetting_width is None else
                              check_positive('wetting_width', o.wetting_width))
        self.mu_l = self.oh * math.sqrt(self.rho_l * self.sigma * self.R0)
        self.rho_g = self.rho_l / self.ratio
        d = 2 * self.R0
        self.g = self.eo * self.sigma / ((self.rho_l - self.rho_g) * d * d) if self.eo else 0.0
        self.dx = self.R0 / self.nx
        if self.wetting_width is None and self.defaults['wetting_width_dx'] is not None:
            # the case's δ, or the scheme's largest where that is smaller (small hdx)
            self.wetting_width = min(self.defaults['wetting_width_dx'],
                                     self.scheme.max_blending_width(dx=1.0))
        t_cap = math.sqrt(self.rho_l * self.R0 ** 3 / self.sigma)
        self.t_end = 20 * t_cap if o.t_end is None else check_positive('t_end', o.t_end)
        self.c0 = self.mach_factor * max(math.sqrt(self.sigma / (self.rho_l * self.R0)),
                                         math.sqrt(self.g * self.R0))
        area = 0.5 * math.pi * self.R0 ** 2
        ref = self.exact(area)
        self.start = sessile_cap(area, math.radians(self.theta0))
        base = max(ref['w'], self.start['w'])
        width = max(4 * self.R0, base + 3 * self.R0) if o.width is None else o.width
        height = (max(self.R0, ref['h'], self.start['h']) + 1.5 * self.R0
                  if o.height is None else o.height)
        # an even number of spacings across the periodic box: the drop's axis (mid-box)
        # lies between two lattice columns and the box is mirror symmetric about it.
        # The run keeps that symmetry to round-off, so a particle on the axis could
        # only move along it, and a drop spreading from the half-disc stacked that
        # column into its apex (R0/Δx = 20, 30°: 20 particles 0.55 Δx apart, the apex
        # 0.4 Δx high, height +3.9 %; docs/benchmarks/wetting.md)
        self.width = 2 * self.dx * round(
            check_range('width', width, lo=2.5 * self.R0) / (2 * self.dx))
        self.H = check_range('height', height, lo=1.5 * self.R0)
        if self.width < base + 4 * self.dx:
            raise ParameterError(f"mpsph: width must exceed the equilibrium and initial "
                                 f"bases, {base:.3g} (got {self.width:g})")
        if self.H < max(ref['h'], self.start['h']) + 4 * self.dx:
            raise ParameterError(f"mpsph: height must exceed the equilibrium and initial "
                                 f"heights, {max(ref['h'], self.start['h']):.3g} "
                                 f"(got {self.H:g})")

    def capillary_length(self):
        return (math.sqrt(self.sigma / ((self.rho_l - self.rho_g) * self.g)) if self.g
                else math.inf)

    def exact(self, area, p=None):
        """The exact equilibrium for area ``area``: circular cap or Young–Laplace."""
        if p is None:
            theta, lc = self.theta, self.capillary_length()
        else:
            theta = p['theta']
            lc = p['capillary_length'] if p['eo'] > 0 else math.inf
        if math.isinf(lc):
            cap = sessile_cap(area, math.radians(theta))
            t = np.linspace(0.0, math.radians(theta), 400)
            x, y = cap['R'] * np.sin(t), cap['yc'] + cap['R'] * np.cos(t)
            return dict(cap, x=x, y=y)
        return sessile_drop_profile(area, math.radians(theta), lc)

    def sweep_point(self):
        return ('sessile_drop', self.ratio, self.mu_ratio,
                ('--density-ratio', '--viscosity-ratio'))

    def case_parameters(self):
        return dict(nx=self.nx, theta=self.theta, eo=self.eo, radius=self.R0,
                    initial_angle=self.theta0,
                    sigma=self.sigma, rho_liquid=self.rho_l, mu_liquid=self.mu_l,
                    ohnesorge=self.oh, density_ratio=self.ratio,
                    viscosity_ratio=self.mu_ratio, g=self.g,
                    capillary_length=self.capillary_length() if self.g else None,
                    width=self.width, height=self.H, substrate=self.substrate,
                    gas=self.gas,
                    c0=self.c0, c_ratio=self.c_ratio,
                    t_end=self.t_end, wetting_width=self.scheme.blending_width(),
                    wetting_width_dx=round(self.scheme.blending_width() / self.dx, 9),
                    curvature_smoothing=self.scheme.curvature_smoothing,
                    normal_smoothing=self.scheme.normal_smoothing,
                    shift=self.scheme.shift,
                    wall_color_model=self.scheme.wall_color_model,
                    pressure=self.scheme.pressure, density=self.scheme.density,
                    kernel=self.scheme.kernel, hdx=self.scheme.hdx)

    # -- scheme and particles -----------------------------------------------
    def create_scheme(self):
        from mpsph.schemes import ThetaWCSPHScheme
        return ThetaWCSPHScheme(walls=['substrate', 'lid'], dim=2)

    def configure_scheme(self):
        from mpsph.schemes import Phase
        phases = [Phase('liquid', self.rho_l, self.mu_l, self.c0),
                  Phase('gas', self.rho_g, self.mu_l / self.mu_ratio, self.c0 * self.c_ratio)]
        ww = None if self.wetting_width is None else self.wetting_width * self.dx
        walls, sigma = ['substrate', 'lid'], {('liquid', 'gas'): self.sigma}
        if not self.gas:
            # the free surface: its CSF and no lid (case_scheme_defaults: its density)
            phases, walls, sigma = phases[:1], ['substrate'], {('liquid', None): self.sigma}
        self.scheme.configure(phases=phases, walls=walls, dx=self.dx,
                              gravity=(0, -self.g, 0),
                              pressure_gradient=self.pressure_gradient(),
                              sigma=sigma,
                              contact_angle={'substrate': self.theta}, wetting_width=ww,
                              slip_walls=['substrate'] if self.substrate == 'slip' else [],
                              tf=self.t_end)

    def output_times(self):
        return list(np.linspace(self.t_end / N_OUTPUTS, self.t_end, N_OUTPUTS))

    def periodic_box(self):
        return dict(xmin=0, xmax=self.width, periodic_in_x=True)

    def create_particles(self):
        dx = self.dx
        layers = int(math.ceil(3 * self.scheme.hdx)) + 1
        x, y = np.mgrid[dx / 2:self.width:dx, dx / 2 - layers * dx:self.H + layers * dx:dx]
        x, y = x.ravel(), y.ravel()
        fluid = (y > 0) & (y < self.H)
        xc = 0.5 * self.width
        R, yc = self.start['R'], self.start['yc']
        drop = fluid & (np.hypot(x - xc, y - yc) < R)
        # hydrostatic gas (zero at the lid), the liquid at the gas pressure at its
        # base plus the cap's Laplace jump σ/R and its own hydrostatic gradient
        p = self.rho_g * self.g * (self.H - y)
        p_drop = (self.rho_g * self.g * self.H + self.sigma / R - self.rho_l * self.g * y)
        p = np.where(drop, p_drop, p)
        arrays = []
        phases = (('liquid', drop), ('gas', fluid & ~drop)) if self.gas else (('liquid', drop),)
        for name, sel in phases:
            rho = self.scheme.density_for_pressure(name, p[sel])
            arrays.append(self.scheme.make_phase_array(
                name, x=x[sel], y=y[sel], rho=rho, **self.initial_velocity(name, y[sel])))
        below = y < 0
        z = np.zeros(np.count_nonzero(below))
        normal, depth = plane_wall_geometry(x[below], y[below], z, (0, 0, 0), (0, 1, 0))
        arrays.append(self.scheme.make_wall_array('substrate', x=x[below], y=y[below],
                                                  normal=normal, depth=depth))
        if self.gas:
            above = y > self.H
            arrays.append(self.scheme.make_wall_array('lid', x=x[above], y=y[above]))
        return arrays

    def pressure_gradient(self):
        """Driving force per unit volume (fx, fy, fz): none."""
        return (0.0, 0.0, 0.0)

    def initial_velocity(self, name, y):
        """Initial velocity components of phase ``name`` at heights ``y`` (at rest)."""
        return {}

    # -- history and results ----------------------------------------------------
    def extra_history(self, solver):
        from mpsph.postprocess.interface import phase_statistics
        from mpsph.postprocess.wetting import periodic_centroid
        liquid = self._history_arrays()[0]
        if liquid.gpu is not None:
            liquid.gpu.pull('rho')
        st = phase_statistics(liquid)
        real = liquid.tag == 0
        xc = periodic_centroid(liquid.x[real], liquid.m[real] / liquid.rho[real], self.width)
        return {'xc': xc, 'yc': st['yc'], 'uc': st['uc'], 'area': st['area']}

    def shape_series(self, p, centre=None):
        """Contact angles, height and base at every output
        (:func:`mpsph.postprocess.wetting.shape_series`)."""
        from mpsph.postprocess.wetting import shape_series
        return shape_series(self.output_files, p, centre)

    def evaluate(self, run, last):
        from mpsph.postprocess.interface import phase_statistics
        from mpsph.postprocess.wetting import pieces, profile_distance
        p = run['parameters']
        liquid = last['arrays']['liquid']
        real = liquid.tag == 0
        # a drop that broke up is no cap: link the particles closer than 1.5 Δx
        parts = pieces(liquid.x[real], liquid.y[real], 1.5 * p['radius'] / p['nx'],
                       p['width'])
        share = len(parts[0]) / max(int(real.sum()), 1)
        shapes = self.shape_series(p)
        fin = shapes[-1]
        area = phase_statistics(liquid)['area']
        ref = self.exact(area, p)
        theta = p['theta']
        R0 = p['radius']
        hist = run['history']
        xc = np.array([r['xc'] for r in hist])
        # the equilibrium: the mean over the last quarter of the run (the outputs are
        # uniform in time); its spread says whether the drop has come to rest
        late = [s for s in shapes if s['t'] >= 0.75 * shapes[-1]['t']]

        def mean(key):
            return float(np.mean([s.get(key, np.nan) for s in late]))

        metrics = {
            'theta_fit': mean('theta_fit'),
            'theta_fit_spread': float(np.ptp([s.get('theta_fit', np.nan) for s in late])),
            'theta_fit_final': fin.get('theta_fit', float('nan')),
            'theta_left': mean('theta_left'), 'theta_right': mean('theta_right'),
            'height': mean('height'), 'base': mean('base'),
            'height_final': fin['height'],
            'base_fit': mean('base_fit'),
            'area': area, 'area_change': area / hist[0]['area'] - 1.0,
            'centroid_drift': float(np.max(np.abs(xc - 0.5 * p['width'])) / R0),
            'angle_asymmetry': abs(fin['theta_left'] - fin['theta_right']),
            'umax_end': hist[-1]['umax'],
            't_shape': [s['t'] for s in shapes],
            'theta_fit_t': [s.get('theta_fit', float('nan')) for s in shapes],
            'theta_left_t': [s['theta_left'] for s in shapes],
            'theta_right_t': [s['theta_right'] for s in shapes],
            'height_t': [s['height'] for s in shapes],
        }
        metrics['pieces'] = len(parts)
        metrics['largest_piece_share'] = share
        if share < 0.99:
            metrics['failure'] = (
                f"the drop broke up by t = {fin['t']:.4g}: {len(parts)} pieces, the "
                f"largest {100 * share:.1f} % of the liquid's particles (its shape is "
                "no sessile drop's)")
        theta_local = 0.5 * (metrics['theta_left'] + metrics['theta_right'])
        metrics['theta_local'] = theta_local
        reference = {'theta': theta, 'height': ref['h'], 'base': ref['w']}
        errors = {'height': abs(metrics['height'] - ref['h']) / ref['h'],
                  'base': abs(metrics['base'] - ref['w']) / ref['w'],
                  'theta_local': abs(theta_local - theta) / theta}
        metrics['theta_local_error_deg'] = theta_local - theta
        if p['eo'] == 0:
            errors['theta_fit'] = abs(metrics['theta_fit'] - theta) / theta
            metrics['theta_fit_error_deg'] = metrics['theta_fit'] - theta
        x_mid = 0.5 * (np.nanmin(fin['line'][:, 0]) + np.nanmax(fin['line'][:, 0]))
        dist = profile_distance(fin['line'], ref['x'], ref['y'], x_mid, y_min=0.0)
        metrics['profile_distance_max'] = float(dist.max() / R0)
        metrics['profile_distance_rms'] = float(np.sqrt(np.mean(dist ** 2)) / R0)
        errors['profile'] = metrics['profile_distance_rms']
        self._plot(shapes, ref, x_mid, p)
        return metrics, reference, errors

    def _plot(self, shapes, ref, x_mid, p):
        fig, ax = subplots(1, 2, figsize=(12, 4.2))
        from mpsph.postprocess.interface import snapshots
        for s in snapshots(shapes, 4):
            ax[0].plot(s['line'][:, 0], s['line'][:, 1], lw=1, label=f"SPH t = {s['t']:.3g}")
        ax[0].plot(x_mid + ref['x'], ref['y'], 'k--', lw=1,
                   label='exact (cap)' if p['eo'] == 0 else 'exact (Young–Laplace)')
        ax[0].plot(x_mid - ref['x'], ref['y'], 'k--', lw=1)
        ax[0].set_aspect('equal')
        ax[0].set_xlabel('x')
        ax[0].set_ylabel('y')
        ax[0].legend(fontsize=7)
        t = [s['t'] for s in shapes]
        for key, lab in (('theta_fit', 'circle fit'), ('theta_left', 'left contact line'),
                         ('theta_right', 'right contact line')):
            ax[1].plot(t, [s.get(key, np.nan) for s in shapes], label=lab)
        ax[1].axhline(p['theta'], color='k', ls='--', lw=1, label='θ_D')
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('contact angle [deg]')
        ax[1].legend(fontsize=7)
        self.save_figure(fig)


App = SessileDrop
