"""2D rising bubble: Hysing et al. (2009) case 1 against its reference series; bubbles set by (Eo, Mo).

Default: test case 1 of the 2D rising-bubble benchmark (Hysing et al., IJNMF 60 (2009)
1259): domain [0, 1] × [0, 2], bubble of radius 0.25 at (0.5, 0.5), no slip at the
bottom and top, free slip at the sides, liquid ρ1 = 1000, μ1 = 10, bubble ρ2 = 100,
μ2 = 1, σ = 24.5, g = 0.98 (Eo = 10, Re = ρ1√(g d) d/μ1 = 35), t_end = 3. Metrics,
with Hysing's definitions (:mod:`mpsph.postprocess.interface`): circularity c (from the
c = 0.5 contour of the colour, every 0.05 time units), centroid y_c and rise velocity
V_c = ∫v dA/∫dA over the bubble particles (every ``history_every`` steps). Errors
against the MooNMD values: V_c,max, c_min, y_c(t_end), and the r.m.s. of V_c(t) and
y_c(t) against the reference series (``mpsph/reference/hysing2009_case1.txt``);
also V_c,max of V_c averaged over the period 2 max(W, H)/c0 of the box's lowest
acoustic mode (``V_c_max_filtered``, against the reference averaged alike: the weakly
compressible liquid rings in those modes, the incompressible reference does not).

``--eo`` and ``--mo`` set σ and μ1 from the Eötvös and Morton numbers of the bubble
(d = 2 r, ρ1 and g kept): the lecture's Bhaga & Weber cases and Hua's Bo = 243,
Mo = 266 (with ``--density-ratio 1000 --viscosity-ratio 100``). Those are 3D
experiments: a 2D run reports its shape (circularity, aspect ratio) and the rise
Reynolds number ρ1 d V_c/μ1, with no reference to compare against.

At ρ1/ρ2 = 1000 two things keep the run stable (measured on Bhaga C, nx = 40, t = 3):
the number-density form ρ_a = m_a Θ_a, which keeps the density jump sharp (plain mass
summation Σ m_b W_ab, ``--density mass``, gives a gas particle beside the liquid a
density hundreds of times its own and blows up in step 1), and a gas sound speed of at
least about 10 × the liquid's (``--c-ratio 1`` blows up in step 2, at t = 1.9e-3: the
gas is 1000 × softer than the liquid). Brackbill's CSF density scaling is not needed for
stability there (without it V_c(0.5) changes by 0.4 %).

Numerics: Θ-based WCSPH of :mod:`mpsph.schemes.wcsph` with CSF surface tension; dummy
walls, the side walls free slip (pressure only). The particles start from the
hydrostatic state with the Laplace jump σ/r inside the bubble (masses set through the
inverse equation of state). c0 = ``--mach-factor`` × √(gH) in the liquid (default 20)
and c0 ×
``--c-ratio`` in the bubble (default √(ρ1/ρ2): both phases have the same stiffness
ρ0c²/γ). ``--nx`` is particles across the width.
"""
import math

import numpy as np

from mpsph.case import MpsphCase, subplots
from mpsph.reference import (HYSING_CASE1, HYSING_CASE1_POINTS, bubble_numbers,
                             from_eo_mo, hysing_case1_series)
from mpsph.checks import ParameterError, check_choice, check_positive, check_range
from mpsph.measured import MEASURED_HELP as MEASURED

OUTPUT_EVERY = 0.05          # time between the outputs the circularity is measured on


def acoustic_average(t, v, period):
    """Moving average of the samples v(t) over one ``period`` (uniform samples):
    ``(t, v)`` of the averaged series (shorter by the window).

    The weakly compressible liquid rings in the acoustic modes of the box; the
    incompressible reference has none. The lowest is the vertical one, period 2H/c0
    (0.29 at c0 = 14, H = 2: the dominant peak of V_c's spectrum at 3.3–4 Hz in every
    run, nx 20–80), and a window of that length also removes its harmonics and the
    transverse mode 2W/c0 = H/c0 (W = H/2). The window also lowers a smooth peak
    (the reference's by 0.44 %): compare with the reference averaged alike."""
    t, v = np.asarray(t, float), np.asarray(v, float)
    if len(t) < 3:
        return t, v
    w = max(1, int(round(period / np.median(np.diff(t)))))
    if w >= len(v):
        return t, v
    avg = np.convolve(v, np.ones(w) / w, 'valid')
    return t[w // 2:w // 2 + len(avg)], avg


def acoustic_period(p):
    """The period of the box's lowest acoustic mode, 2 max(W, H)/c0 (liquid c0)."""
    return 2 * max(p['width'], p['height']) / p['c0']


class RisingBubble(MpsphCase):
    swept = True
    case_name = 'rising_bubble'
    title = 'Rising bubble, Hysing et al. 2009 case 1 or given (Eo, Mo) (walls, 2D)'
    nx_default = 40
    nx_help = 'particles across the width'
    nx_range = (8, 1000)
    history_every = 20
    # the full viscous stress across the viscosity jump (ViscousTransposeTerm): with
    # the harmonic-mean term alone Hysing's bubble rises 4.5 % too fast and flattens
    # 3 % too much at nx 40 (docs/benchmarks/buoyancy.md)
    # and a bulk viscosity ν_b = 1 (BulkViscousPressure): it damps the box's lowest
    # acoustic mode at ν_b π²/(2H²) = 1.2 per time unit, so that V_c,max is the
    # flow's peak, not a crest of the ±0.01 ringing (nx 80: +2.9 % → −0.4 %)
    scheme_defaults = {'viscous_transpose': True, 'bulk_viscosity': 1.0}

    def add_case_options(self, group):
        h = HYSING_CASE1
        group.add_argument('--rho-liquid', type=float, default=h['rho1'], dest='rho1',
                           help='Liquid density ρ1.')
        group.add_argument('--density-ratio', type=float, default=h['rho1'] / h['rho2'],
                           dest='density_ratio', help='ρ1/ρ2, 1..1e4' + MEASURED)
        group.add_argument('--mu-liquid', type=float, default=h['mu1'], dest='mu1',
                           help='Liquid viscosity μ1.')
        group.add_argument('--viscosity-ratio', type=float, default=h['mu1'] / h['mu2'],
                           dest='viscosity_ratio', help='μ1/μ2, 1e-3..1e4' + MEASURED)
        group.add_argument('--sigma', type=float, default=h['sigma'], help='Surface tension σ.')
        group.add_argument('--g', type=float, default=h['g'], help='Gravity g (downwards).')
        group.add_argument('--eo', type=float, default=None,
                           help='Eötvös number ρ1 g d²/σ: sets σ (with --mo: also μ1).')
        group.add_argument('--mo', type=float, default=None,
                           help='Morton number g μ1⁴/(ρ1 σ³): sets μ1 (needs --eo).')
        group.add_argument('--radius', type=float, default=h['radius'], help='Bubble radius r.')
        group.add_argument('--width', type=float, default=h['width'], help='Domain width.')
        group.add_argument('--height', type=float, default=h['height'], help='Domain height H.')
        group.add_argument('--centre-y', type=float, default=h['centre'][1], dest='yc',
                           help='Initial height of the bubble centre.')
        group.add_argument('--side-walls', choices=('slip', 'no_slip'), default='slip',
                           dest='side_walls', help='Side-wall condition (Hysing: slip).')
        # 20, not the usual 10: at 10 the hydrostatic compression gH/c0² is 1 % and
        # y_c(3) 1 point high at nx 40 and 80 (docs/benchmarks/buoyancy.md)
        group.add_argument('--mach-factor', type=float, default=20.0, dest='mach_factor',
                           help='Liquid c0 / sqrt(g H), 1..1000 (default 20).')
        group.add_argument('--c-ratio', type=float, default=None, dest='c_ratio',
                           help='c0_bubble / c0_liquid, 0.1..100 (default sqrt(ρ1/ρ2)).')
        group.add_argument('--t-end', type=float, default=h['t_end'], dest='t_end',
                           help='End time.')

    def consume_case_options(self):
        o = self.options
        self.rho1 = check_positive('rho_liquid', o.rho1)
        self.ratio = check_range('density_ratio', o.density_ratio, lo=1.0, hi=1e4)
        self.mu_ratio = check_range('viscosity_ratio', o.viscosity_ratio, lo=1e-3, hi=1e4)
        self.g = check_positive('g', o.g)
        self.radius = check_positive('radius', o.radius)
        self.width = check_positive('width', o.width)
        self.H = check_positive('height', o.height)
        if 2 * self.radius >= min(self.width, self.H):
            raise ParameterError(f"mpsph: radius must be below width/2 = {self.width / 2:g} "
                                 f"and height/2 (got {self.radius:g})")
        self.yc0 = check_range('centre_y', o.yc, lo=self.radius, hi=self.H - self.radius,
                               lo_open=True, hi_open=True)
        if o.mo is not None and o.eo is None:
            raise ParameterError("mpsph: --mo needs --eo (σ comes from the Eötvös number)")
        if o.eo is None:
            self.sigma = check_positive('sigma', o.sigma)
            self.mu1 = check_positive('mu_liquid', o.mu1)
        else:
            eo = check_range('eo', o.eo, lo=1e-2, hi=1e4)
            mo = None if o.mo is None else check_range('mo', o.mo, lo=1e-12, hi=1e6)
            self.sigma, mu1 = from_eo_mo(eo, mo, self.rho1, self.g, 2 * self.radius)
            self.mu1 = check_positive('mu_liquid', o.mu1) if mu1 is None else mu1
        self.side_walls = check_choice('side_walls', o.side_walls, ('slip', 'no_slip'))
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        c_ratio = math.sqrt(self.ratio) if o.c_ratio is None else o.c_ratio
        self.c_ratio = check_range('c_ratio', c_ratio, lo=0.1, hi=100.0)
        self.t_end = check_positive('t_end', o.t_end)
        self.dx = self.width / self.nx
        self.c0 = self.mach_factor * math.sqrt(self.g * self.H)

    def is_hysing_case1(self, p):
        h = HYSING_CASE1
        return (all(math.isclose(p[k], v, rel_tol=1e-9) for k, v in (
            ('rho_liquid', h['rho1']), ('density_ratio', h['rho1'] / h['rho2']),
            ('mu_liquid', h['mu1']), ('viscosity_ratio', h['mu1'] / h['mu2']),
            ('sigma', h['sigma']), ('g', h['g']), ('radius', h['radius']),
            ('width', h['width']), ('height', h['height']), ('centre_y', h['centre'][1])))
            and p['side_walls'] == 'slip')

    def sweep_point(self):
        # swept with Hysing's σ and μ (no --eo): an Eötvös–Morton bubble is another scene
        # (the Bhaga & Weber bubbles at 1000:1, validated on their own: docs/validation)
        if self.options.eo is not None:
            return None
        return (self.case_name, self.ratio, self.mu_ratio,
                ('--density-ratio', '--viscosity-ratio'))

    def case_parameters(self):
        d = 2 * self.radius
        return dict(nx=self.nx, rho_liquid=self.rho1, density_ratio=self.ratio,
                    mu_liquid=self.mu1, viscosity_ratio=self.mu_ratio, sigma=self.sigma,
                    g=self.g, radius=self.radius, width=self.width, height=self.H,
                    centre_y=self.yc0, side_walls=self.side_walls, c0=self.c0,
                    c_ratio=self.c_ratio, t_end=self.t_end,
                    **bubble_numbers(self.rho1, self.mu1, self.sigma, self.g, d),
                    density=self.scheme.density, pressure=self.scheme.pressure,
                    p_b=self.scheme.p_b, kernel=self.scheme.kernel, hdx=self.scheme.hdx,
                    viscous_transpose=self.scheme.viscous_transpose,
                    bulk_viscosity=self.scheme.bulk_viscosity)

    # -- scheme and particles -----------------------------------------------
    def create_scheme(self):
        from mpsph.schemes import ThetaWCSPHScheme
        return ThetaWCSPHScheme(walls=['wall', 'side'], dim=2)

    def configure_scheme(self):
        from mpsph.schemes import Phase
        phases = [Phase('bubble', self.rho1 / self.ratio, self.mu1 / self.mu_ratio,
                        self.c0 * self.c_ratio),
                  Phase('liquid', self.rho1, self.mu1, self.c0)]
        self.scheme.configure(phases=phases, dx=self.dx, gravity=(0, -self.g, 0),
                              sigma={('bubble', 'liquid'): self.sigma},
                              slip_walls=['side'] if self.side_walls == 'slip' else [],
                              tf=self.t_end)

    def output_times(self):
        return list(np.arange(1, int(round(self.t_end / OUTPUT_EVERY)) + 1) * OUTPUT_EVERY)

    def bubble_centres(self):
        """Initial bubble centres (x, y), all of radius ``self.radius``."""
        return [(0.5 * self.width, self.yc0)]

    def initial_pressure(self, x, y):
        """Hydrostatic liquid (zero at the top wall); inside a bubble the liquid's
        pressure at its centre, the Laplace jump σ/r and the bubble's own hydrostatic
        gradient. Returns (p, index of the bubble or −1)."""
        rho2 = self.rho1 / self.ratio
        p = self.rho1 * self.g * (self.H - y)
        which = np.full(len(x), -1)
        for i, (xc, yc) in enumerate(self.bubble_centres()):
            inside = np.hypot(x - xc, y - yc) < self.radius
            which[inside] = i
            p = np.where(inside, self.rho1 * self.g * (self.H - yc) + self.sigma / self.radius
                         - rho2 * self.g * (y - yc), p)
        return p, which

    def create_particles(self):
        dx = self.dx
        layers = int(math.ceil(3 * self.scheme.hdx)) + 1
        x, y = np.mgrid[dx / 2 - layers * dx:self.width + layers * dx:dx,
                        dx / 2 - layers * dx:self.H + layers * dx:dx]
        x, y = x.ravel(), y.ravel()
        in_x, in_y = (x > 0) & (x < self.width), (y > 0) & (y < self.H)
        fluid = in_x & in_y
        p, which = self.initial_pressure(x, y)
        p, inside = self.scheme.p_b + p, which >= 0
        arrays = []
        for name, sel in (('bubble', fluid & inside), ('liquid', fluid & ~inside)):
            rho = self.scheme.density_for_pressure(name, p[sel])
            arrays.append(self.scheme.make_phase_array(name, x=x[sel], y=y[sel], rho=rho))
        arrays.append(self.scheme.make_wall_array('wall', x=x[~in_y], y=y[~in_y]))
        side = in_y & ~in_x
        arrays.append(self.scheme.make_wall_array('side', x=x[side], y=y[side]))
        return arrays

    # -- history and results ----------------------------------------------------
    def extra_history(self, solver):
        from mpsph.postprocess.interface import phase_statistics
        bubble = self._history_arrays()[0]
        if bubble.gpu is not None:
            bubble.gpu.pull('rho')        # record_history pulled x, u, m, tag
        st = phase_statistics(bubble)
        return {'yc': st['yc'], 'vc': st['vc'], 'area': st['area']}

    def shape_series(self, p):
        """Contour shape metrics at every output time: a list of dicts with 't'."""
        from mpsph.postprocess import contour_length
        from mpsph.postprocess.interface import bubble_shape, contour_time_series
        series = []
        for t, lines in contour_time_series(self.output_files, ('bubble', 'liquid'),
                                            (0, p['width']), (0, p['height']),
                                            p['width'] / p['nx']):
            try:
                s = bubble_shape(lines)
            except ValueError:          # no closed contour (bubble reached a wall)
                continue
            s.update(t=t, lines=lines, line=max(lines, key=len), S=contour_length(lines))
            series.append(s)
        return series

    def evaluate(self, run, last):
        p = run['parameters']
        hist = [r for r in run['history'] if 'yc' in r]
        t = np.array([r['t'] for r in hist])
        yc = np.array([r['yc'] for r in hist])
        vc = np.array([r['vc'] for r in hist])
        shapes = self.shape_series(p)
        ts = np.array([s['t'] for s in shapes])
        circ = np.array([s['circularity'] for s in shapes])
        area0 = math.pi * p['radius'] ** 2
        d = 2 * p['radius']
        i_v = int(np.argmax(vc))
        tf, vf = acoustic_average(t, vc, acoustic_period(p))
        i_f = int(np.argmax(vf))
        metrics = {
            'V_c_max': float(vc[i_v]), 't_V_c_max': float(t[i_v]),
            'V_c_max_filtered': float(vf[i_f]), 't_V_c_max_filtered': float(tf[i_f]),
            'y_c_end': float(yc[-1]), 't_end': float(t[-1]),
            'area_change': float(hist[-1]['area'] / area0 - 1.0),
            'Re_rise': float(p['rho_liquid'] * d * vc[-1] / p['mu_liquid']),
            't': t.tolist(), 'y_c': yc.tolist(), 'V_c': vc.tolist(),
            't_shape': ts.tolist(), 'circularity': circ.tolist(),
            'aspect_ratio': [s['aspect_ratio'] for s in shapes],
        }
        if len(shapes):
            i_c = int(np.argmin(circ))
            metrics.update(c_min=float(circ[i_c]), t_c_min=float(ts[i_c]),
                           circularity_end=float(circ[-1]),
                           aspect_ratio_end=float(shapes[-1]['aspect_ratio']),
                           contour_pieces_end=int(shapes[-1]['pieces']))
        reference, errors = {}, {}
        ref = None
        if self.is_hysing_case1(p):
            ref = hysing_case1_series()
            pts = HYSING_CASE1_POINTS
            reference = dict(pts, source='Hysing et al. (2009) case 1, MooNMD')
            rt, rc, ry, rv = ref
            within = t <= rt[-1]
            errors['V_c_max'] = abs(metrics['V_c_max'] - pts['V_c_max']) / pts['V_c_max']
            # the reference through the same window, on the same samples
            _, rf = acoustic_average(t[within], np.interp(t[within], rt, rv),
                                     acoustic_period(p))
            metrics['V_c_max_filtered_reference'] = float(rf.max())
            errors['V_c_max_filtered'] = (abs(metrics['V_c_max_filtered'] - rf.max())
                                          / rf.max())
            if 'c_min' in metrics and ts[-1] >= pts['t_c_min']:
                errors['c_min'] = abs(metrics['c_min'] - pts['c_min']) / pts['c_min']
            t3 = HYSING_CASE1['t_end']
            if t[-1] >= t3 - 1e-3:         # the last history sample may fall just short
                errors['y_c_end'] = abs(np.interp(t3, t, yc) - pts['y_c_end']) / pts['y_c_end']
            errors['V_c_rms'] = float(np.sqrt(np.mean(
                (vc[within] - np.interp(t[within], rt, rv)) ** 2)) / pts['V_c_max'])
            errors['y_c_rms'] = float(np.sqrt(np.mean(
                (yc[within] - np.interp(t[within], rt, ry)) ** 2)) / p['radius'])
        self._plot(t, yc, vc, ts, circ, shapes, ref, p)
        return metrics, reference, errors

    def _plot(self, t, yc, vc, ts, circ, shapes, ref, p):
        fig, ax = subplots(1, 4, figsize=(16, 4.2))
        ax[0].plot(ts, circ, label='SPH (c = 0.5 contour)')
        ax[1].plot(t, yc, label='SPH')
        ax[2].plot(t, vc, label='SPH')
        if ref is not None:
            rt, rc, ry, rv = ref
            for a, r in zip(ax[:3], (rc, ry, rv)):
                a.plot(rt, r, 'k--', lw=1, label='Hysing et al. 2009 (MooNMD)')
        for a, lab in zip(ax[:3], ('circularity', 'centroid y_c', 'rise velocity V_c')):
            a.set_xlabel('t')
            a.set_ylabel(lab)
            a.legend()
        from mpsph.postprocess.interface import snapshots
        for s in snapshots(shapes):
            ax[3].plot(s['line'][:, 0], s['line'][:, 1], lw=1, label=f"t = {s['t']:.2f}")
        ax[3].set_xlim(0, p['width'])
        ax[3].set_ylim(0, p['height'])
        ax[3].set_aspect('equal')
        ax[3].legend(fontsize=6, loc='upper right')
        self.save_figure(fig)


App = RisingBubble
