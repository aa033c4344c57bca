"""Rayleigh–Taylor instability: Grenier et al. (2009) shapes; linear growth against exact viscous theory.

Default (Grenier et al., J. Comput. Phys. 228 (2009) 8380, after Cummins & Rudman 1999;
the lecture's figure): box [0, 1] × [0, 2] with no-slip walls, heavy fluid ρ_h = 1.8 above
the interface y = 1 − 0.15 sin(2πx), light fluid ρ_l = 1 below, g = 1 downwards, equal
kinematic viscosity ν in both fluids, no surface tension. Re = 420 with the lecture's
definition Re = √(g W³)/ν (W the width: ν = 1/420); ``--re-length height`` uses PySPH's
example's Re = √(g W) H/ν instead (H = 2W: ν = 2/420). Output: the c = 0.5 contour
every 0.1 time units, snapshots at t = 1, 3, 5, the spike tip (lowest point of the
heavy fluid) and bubble tip (highest point of the light fluid) over time, the
interface length S(t). No digitised reference curves are public: accuracy is measured
by self-convergence across resolutions (``mpsph validate`` runs nx = 32, 64, 128 and
tabulates the tip positions' differences), and by the linear variant below.

The scene's options set up the other standard variants: ``--aspect`` (H/W, default 2),
``--sides periodic`` (a periodic box of period W instead of no-slip side walls) and
``--perturbation cosine`` (the interface y0 + a cos(2πx/W), the spike at x = W/2, instead
of y0 − a sin(2πx/W)). Tryggvason (1988) and He, Chen & Zhang (1999) take a 4W-high
periodic box and a cosine: ``--aspect 4 --sides periodic --perturbation cosine
--amplitude 0.1 --atwood 0.5 --re 256 --re-length width``.

``--linear``: a periodic box (period W) and a small perturbation
(``--amplitude``, default 0.005 W) made by displacing the particles along the
potential-flow field of the mode, so the interface is an exact sine at any
resolution. The mode amplitude a(t) = 2 Σ m_b sin(k x_b)/((ρ_h − ρ_l) W) (exact for
a sharp interface, from the particle masses) is fitted with A e^{nt} + B e^{−nt} while
k a < 0.2, after one inviscid growth time 1/√(Agk) (the start from rest); the error is
that n against the growth rate of the exact viscous
dispersion relation (:func:`mpsph.reference.rayleigh_taylor_growth_rate`).

Numerics: Θ-based WCSPH (:mod:`mpsph.schemes.wcsph`), dummy walls, c0 =
``--mach-factor`` × √(g H) in the heavy fluid and the same stiffness ρ0c²/γ in the light
one. ``--nx`` is particles across the width (default 128: the lecture's 128 × 256;
``--nx 64`` takes 4 minutes).
"""
import math

import numpy as np

from mpsph.case import MpsphCase, subplots
from mpsph.reference import rayleigh_taylor_growth_rate
from mpsph.checks import ParameterError, check_choice, check_positive, check_range

SNAPSHOTS = (1.0, 3.0, 5.0)
OUTPUT_EVERY = 0.1


MODES = {'sine': lambda kx: -np.sin(kx), 'cosine': np.cos}


def mode_amplitude(arrays, k, width, drho, shape='sine'):
    """a = −2 Σ m_b f(k x_b) / ((ρ_h − ρ_l) W) over the real particles of ``arrays``:
    the amplitude of a sharp interface y = y0 + a f(kx) (heavy above; f = −sin or cos,
    ``MODES``), since Σ m f = ∫ (ρ_h H − Δρ y_i(x)) f dx = −Δρ a W/2."""
    s = 0.0
    for pa in arrays:
        real = pa.tag == 0
        s += float(np.sum(pa.m[real] * MODES[shape](k * pa.x[real])))
    return -2.0 * s / (drho * width)


def fit_growth(t, a, a_max):
    """Growth rate n of a(t) = A e^{nt} + B e^{−nt} fitted (least squares, A and B
    linear, n by golden-section search) to the samples with |a| < ``a_max``
    (the first run of them). Returns (n, number of samples used)."""
    t, a = np.asarray(t, float), np.asarray(a, float)
    small = np.abs(a) < a_max
    end = len(a) if small.all() else int(np.argmin(small))
    t, a = t[:end], a[:end]
    if len(t) < 8:
        raise ValueError('mpsph: too few samples in the linear stage to fit a growth rate')

    def residual(n):
        basis = np.c_[np.exp(n * t), np.exp(-n * t)]
        coef = np.linalg.lstsq(basis, a, rcond=None)[0]
        return float(np.sum((basis @ coef - a) ** 2))

    lo, hi = 1e-3, 20.0 / max(t[-1], 1e-12)
    gr = (math.sqrt(5) - 1) / 2
    c, d = hi - gr * (hi - lo), lo + gr * (hi - lo)
    for _ in range(100):
        if residual(c) < residual(d):
            hi = d
        else:
            lo = c
        c, d = hi - gr * (hi - lo), lo + gr * (hi - lo)
    return 0.5 * (lo + hi), len(t)


class RayleighTaylor(MpsphCase):
    swept = True
    case_name = 'rayleigh_taylor'
    title = 'Rayleigh–Taylor instability: Grenier 2009 shapes or the linear growth rate (2D)'
    nx_default = 128
    nx_help = 'particles across the width'
    nx_range = (8, 1000)
    history_every = 20

    def add_case_options(self, group):
        group.add_argument('--re', type=float, default=420.0, help='Reynolds number.')
        group.add_argument('--re-length', choices=('width', 'height'), default='width',
                           dest='re_length',
                           help="Re definition: 'width' Re = sqrt(g W^3)/nu (lecture, "
                                "Grenier); 'height' Re = sqrt(g W) H/nu (PySPH's example).")
        group.add_argument('--atwood', type=float, default=0.8 / 2.8,
                           help='Atwood number (ρ_h − ρ_l)/(ρ_h + ρ_l), 0..0.99 '
                                '(default: ρ_h/ρ_l = 1.8).')
        group.add_argument('--rho-light', type=float, default=1.0, dest='rho_l',
                           help='Light-fluid density ρ_l.')
        group.add_argument('--viscosity-ratio', type=float, default=1.0, dest='nu_ratio',
                           help='ν_h/ν_l, 0.01..100 (default equal kinematic viscosity).')
        group.add_argument('--amplitude', type=float, default=None,
                           help='Interface perturbation amplitude / W (default 0.15; '
                                '0.005 with --linear).')
        group.add_argument('--linear', action='store_true', default=False,
                           help='Periodic box and a small perturbation made by displacing '
                                'the particles: growth rate against linear theory.')
        group.add_argument('--aspect', type=float, default=2.0,
                           help='Box height / width H/W, 1..8 (Tryggvason; He et al.: 4).')
        group.add_argument('--sides', choices=('no_slip', 'periodic'), default=None,
                           help='Side walls (no-slip dummy walls) or a periodic box '
                                '(default no_slip; periodic with --linear).')
        group.add_argument('--perturbation', choices=tuple(MODES), default='sine',
                           help='Interface y0 - a sin(2 pi x/W) (nodes at the sides) or '
                                'y0 + a cos(2 pi x/W) (extremes at the sides, the spike '
                                'at W/2).')
        group.add_argument('--g', type=float, default=1.0, help='Gravity g (downwards).')
        group.add_argument('--width', type=float, default=1.0, help='Box width W.')
        group.add_argument('--mach-factor', type=float, default=10.0, dest='mach_factor',
                           help='Heavy-fluid c0 / sqrt(g H), 1..1000.')
        group.add_argument('--t-end', type=float, default=None, dest='t_end',
                           help='End time (default 5; 2.5 with --linear).')

    def consume_case_options(self):
        o = self.options
        self.re = check_positive('re', o.re)
        self.re_length = check_choice('re_length', o.re_length, ('width', 'height'))
        self.atwood = check_range('atwood', o.atwood, lo=0.0, hi=0.99, lo_open=True)
        self.rho_l = check_positive('rho_light', o.rho_l)
        self.rho_h = self.rho_l * (1 + self.atwood) / (1 - self.atwood)
        self.nu_ratio = check_range('viscosity_ratio', o.nu_ratio, lo=0.01, hi=100.0)
        self.linear = bool(o.linear)
        amp = (0.005 if self.linear else 0.15) if o.amplitude is None else o.amplitude
        self.amplitude = check_range('amplitude', amp, lo=0.0, hi=0.4, lo_open=True)
        self.g = check_positive('g', o.g)
        self.W = check_positive('width', o.width)
        self.aspect = check_range('aspect', o.aspect, lo=1.0, hi=8.0)
        self.H = self.aspect * self.W
        sides = o.sides or ('periodic' if self.linear else 'no_slip')
        self.sides = check_choice('sides', sides, ('no_slip', 'periodic'))
        if self.linear and self.sides != 'periodic':
            raise ParameterError('mpsph: --linear takes a periodic box (--sides periodic): '
                                 'the linear theory is that of an unbounded layer')
        self.periodic = self.sides == 'periodic'
        self.perturbation = check_choice('perturbation', o.perturbation, tuple(MODES))
        if self.amplitude * self.W >= 0.2 * self.H:
            raise ParameterError(f'mpsph: --amplitude {self.amplitude:g} W leaves no '
                                 f'fluid layer in a box {self.aspect:g} W high (amplitude '
                                 f'< {0.2 * self.aspect:g})')
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        t_end = (2.5 if self.linear else 5.0) if o.t_end is None else o.t_end
        self.t_end = check_positive('t_end', t_end)
        length = self.W if self.re_length == 'width' else self.H
        # ν_l from Re; the heavy fluid's ν_h = ratio × ν_l
        self.nu_l = math.sqrt(self.g * self.W) * length / self.re
        self.nu_h = self.nu_ratio * self.nu_l
        self.dx = self.W / self.nx
        self.c0 = self.mach_factor * math.sqrt(self.g * self.H)
        self.k = 2 * math.pi / self.W
        if self.linear and self.amplitude * self.k > 0.2:
            raise ParameterError(
                f"mpsph: --linear needs a small amplitude, k a <= 0.2 (amplitude <= "
                f"{0.2 / (2 * math.pi):.4f} W; got {self.amplitude:g})")

    def sweep_point(self):
        # swept with --linear, against the linear growth rate (the nonlinear scenes have no
        # reference); the sweep's density ratio ρ_h/ρ_l = (1 + A)/(1 − A)
        if not self.linear:
            return None
        return ('rayleigh_taylor', (1 + self.atwood) / (1 - self.atwood), self.nu_ratio,
                ('ρ_h/ρ_l (from --atwood)', '--viscosity-ratio'))

    def case_parameters(self):
        return dict(nx=self.nx, re=self.re, re_length=self.re_length, atwood=self.atwood,
                    rho_heavy=self.rho_h, rho_light=self.rho_l, nu_heavy=self.nu_h,
                    nu_light=self.nu_l, amplitude=self.amplitude, linear=self.linear,
                    g=self.g, width=self.W, height=self.H, c0=self.c0, t_end=self.t_end,
                    sides=self.sides, perturbation=self.perturbation,
                    density=self.scheme.density, pressure=self.scheme.pressure,
                    p_b=self.scheme.p_b, kernel=self.scheme.kernel, hdx=self.scheme.hdx)

    # -- scheme, domain, particles --------------------------------------------
    def create_scheme(self):
        from mpsph.schemes import ThetaWCSPHScheme
        return ThetaWCSPHScheme(walls=['wall'], dim=2)

    def configure_scheme(self):
        from mpsph.schemes import Phase
        ratio = self.rho_h / self.rho_l
        phases = [Phase('heavy', self.rho_h, self.rho_h * self.nu_h, self.c0),
                  Phase('light', self.rho_l, self.rho_l * self.nu_l,
                        self.c0 * math.sqrt(ratio))]
        self.scheme.configure(phases=phases, dx=self.dx, gravity=(0, -self.g, 0),
                              tf=self.t_end)

    def output_times(self):
        return list(np.arange(1, int(round(self.t_end / OUTPUT_EVERY)) + 1) * OUTPUT_EVERY)

    mpi_hint = 'run the wall-bounded default (without --linear) on several ranks'

    def periodic_box(self):
        return dict(xmin=0, xmax=self.W, periodic_in_x=True) if self.periodic else None

    def interface_height(self, x):
        return 0.5 * self.H + self.amplitude * self.W * MODES[self.perturbation](self.k * x)

    def create_particles(self):
        dx = self.dx
        layers = int(math.ceil(3 * self.scheme.hdx)) + 1
        side = 0 if self.periodic else layers
        x, y = np.mgrid[dx / 2 - side * dx:self.W + side * dx:dx,
                        dx / 2 - layers * dx:self.H + layers * dx:dx]
        x, y = x.ravel(), y.ravel()
        fluid = (y > 0) & (y < self.H) & (x > 0) & (x < self.W)
        xf, yf = x[fluid], y[fluid]
        y0 = 0.5 * self.H
        if self.linear:
            # displacement along the potential flow of the mode f: divergence free in
            # each fluid, the interface becomes y0 + a f(kx) exactly (δy = a f e^{−k|y−y0|},
            # δx = ∓(a/k) f'(kx) e^{−k|y−y0|} above / below)
            a, k = self.amplitude * self.W, self.k
            decay = np.exp(-k * np.abs(yf - y0))
            upper = yf > y0
            slope = {'sine': lambda kx: -np.cos(kx),
                     'cosine': lambda kx: -np.sin(kx)}[self.perturbation]
            x_start = x[fluid]
            xf = xf + np.where(upper, -a, a) * slope(k * x_start) * decay
            yf = yf + a * MODES[self.perturbation](k * x_start) * decay
            xf = np.mod(xf, self.W)
            heavy = upper
        else:
            heavy = yf > self.interface_height(xf)
        # hydrostatic start (zero at the top wall), masses from the inverse EOS
        y_i = self.interface_height(xf)
        p = self.scheme.p_b + np.where(
            heavy, self.rho_h * self.g * (self.H - yf),
            self.rho_h * self.g * (self.H - y_i) + self.rho_l * self.g * (y_i - yf))
        arrays = []
        for name, sel, c in (('heavy', heavy, 1.0), ('light', ~heavy, 0.0)):
            rho = self.scheme.density_for_pressure(name, p[sel])
            arrays.append(self.scheme.make_phase_array(name, x=xf[sel], y=yf[sel], rho=rho,
                                                       color=c))
        arrays.append(self.scheme.make_wall_array('wall', x=x[~fluid], y=y[~fluid]))
        return arrays

    # -- history and results ------------------------------------------------------
    def extra_history(self, solver):
        heavy, light = self._history_arrays()     # x, m, tag pulled by record_history
        amp = self.global_sum([mode_amplitude([heavy, light], self.k, self.W,
                                              self.rho_h - self.rho_l, self.perturbation)])[0]
        return {'amplitude': float(amp)}

    def contour_series(self, p):
        from mpsph.postprocess.interface import contour_time_series, interface_extent
        out = []
        periodic = (p.get('sides', 'periodic' if p['linear'] else 'no_slip') == 'periodic',
                    False)
        for t, lines in contour_time_series(self.output_files, ('heavy', 'light'),
                                            (0, p['width']), (0, p['height']),
                                            p['width'] / p['nx'], periodic=periodic):
            e = interface_extent(lines)
            e.update(t=t, lines=lines)
            out.append(e)
        return out

    def evaluate(self, run, last):
        p = run['parameters']
        hist = [r for r in run['history'] if 'amplitude' in r]
        t = np.array([r['t'] for r in hist])
        amp = np.array([r['amplitude'] for r in hist])
        series = self.contour_series(p)
        ts = np.array([e['t'] for e in series])
        metrics = {'t': t.tolist(), 'amplitude': amp.tolist(), 't_contour': ts.tolist(),
                   'spike_tip': [e['y_min'] for e in series],
                   'bubble_tip': [e['y_max'] for e in series],
                   'S': [e['S'] for e in series]}
        for ti in SNAPSHOTS:
            j = int(np.argmin(np.abs(ts - ti))) if len(ts) else None
            if j is not None and abs(ts[j] - ti) < 0.5 * OUTPUT_EVERY:
                metrics[f'spike_tip_t{ti:g}'] = series[j]['y_min']
                metrics[f'bubble_tip_t{ti:g}'] = series[j]['y_max']
                metrics[f'S_t{ti:g}'] = series[j]['S']
        reference, errors = {}, {}
        k = 2 * math.pi / p['width']
        if p['linear']:
            n_exact = rayleigh_taylor_growth_rate(
                k, p['g'], p['rho_heavy'], p['rho_light'], p['rho_heavy'] * p['nu_heavy'],
                p['rho_light'] * p['nu_light'])
            reference['growth_rate'] = n_exact
            reference['source'] = 'exact viscous linear theory (semi-infinite layers)'
            # skip the start from rest (one inviscid growth time 1/sqrt(A g k)): the
            # viscous start-up is not in the two-exponential model (measured: fitting
            # from t = 0 gives −18 / −7.8 / −5.8 % at nx 32 / 64 / 128, from this time
            # −16 / −3.3 / −3.5 %, from t = 1: −16 / −3.7 / −5.0 %)
            t_skip = 1.0 / math.sqrt(p['atwood'] * p['g'] * k)
            late = t >= t_skip
            try:
                n_fit, used = fit_growth(t[late] - t_skip, amp[late], 0.2 / k)
                used += int(np.count_nonzero(~late))
            except ValueError as exc:          # a run of a few steps (tests)
                metrics['growth_rate'] = None
                print(f'{self.case_name}: no growth rate: {exc}')
            else:
                metrics.update(growth_rate=n_fit, growth_t_start=t_skip,
                               growth_t_end=float(t[used - 1]))
                errors['growth_rate'] = abs(n_fit - n_exact) / n_exact
        else:
            reference['source'] = ('none public (Grenier et al. 2009 curves not digitised): '
                                   'self-convergence across resolutions')
        self._plot(p, t, amp, series, reference)
        return metrics, reference, errors

    def _plot(self, p, t, amp, series, reference):
        fig, ax = subplots(1, 5, figsize=(18, 5), gridspec_kw={'width_ratios': [1, 1, 1, 2, 2]})
        for a, ti in zip(ax[:3], SNAPSHOTS):
            pick = [e for e in series if abs(e['t'] - ti) < 0.5 * OUTPUT_EVERY]
            for ln in (pick[0]['lines'] if pick else []):
                a.plot(ln[:, 0], ln[:, 1], 'k-', lw=0.8)
            a.set_title(f't = {ti:g}' + ('' if pick else ' (not reached)'))
            a.set_xlim(0, p['width'])
            a.set_ylim(0, p['height'])
            a.set_aspect('equal')
        ts = [e['t'] for e in series]
        ax[3].plot(ts, [e['y_min'] for e in series], label='spike tip')
        ax[3].plot(ts, [e['y_max'] for e in series], label='bubble tip')
        ax[3].set_xlabel('t')
        ax[3].set_ylabel('y')
        ax[3].legend()
        ax[4].semilogy(t, np.abs(amp) / p['width'], label='SPH mode amplitude a/W')
        if 'growth_rate' in reference:
            a0 = abs(amp[0]) / p['width']
            n = reference['growth_rate']
            ax[4].semilogy(t, a0 * np.cosh(n * t), 'k--', lw=1,
                           label=f'a0 cosh(n t), exact n = {n:.4f}')
        ax[4].set_xlabel('t')
        ax[4].legend()
        self.save_figure(fig)


App = RayleighTaylor
