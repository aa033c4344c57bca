"""Two fluid layers at rest under gravity, heavy below light: a static state must stay static.

Channel 0 ≤ y ≤ H between dummy walls (Adami et al. 2012), periodic in x; heavy
fluid (ρ1) below y = H/2, light fluid (ρ1/ratio) above, gravity −g ŷ, no surface
tension (a flat interface needs none). The exact state is u = 0 with the
hydrostatic pressure p(y) = p_b + ρ2 g (H − y) above the interface and
p_b + ρ2 g H/2 + ρ1 g (H/2 − y) below (p_b: ``--background-pressure``). The particles start from that state (masses set
from the inverse equation of state on the lattice), so every deviation is the
scheme's own. Metrics: pressure noise rms(p − p_exact)/(ρ1 g H), spurious velocity
max|u|/√(gH) over time (and its largest value from t = 2 √(H/g) on), and interface
mixing: the fraction of particles more than 2h on the wrong side of the interface.
``--jitter`` starts the particles off the lattice (each displaced by a uniform random
±jitter·Δx), which is not a discrete equilibrium: the layers must settle.

A stability test: with WCSPH whether the layers stay at rest depends on the pressure term
and the background pressure (measured: ``docs/benchmarks/stability.md``, "The tank at
rest"); the ISPH default holds them at every ratio swept (``docs/benchmarks/ratio_sweep.md``).

Schemes (``--scheme``): ``isph`` (default: the projection with both layers in one
array, at rest at every density ratio from 1 to 1000 and air over water) and ``wcsph``
(the Θ scheme, one array per layer, which leaves rest above 1:1: its measured limit,
``docs/benchmarks/ratio_sweep.md``). ISPH starts at p = 0 and
takes its pressure from the first projection (measured: a start at the exact
hydrostatic pressure, the warm start of that solve, leaves the OpenCL and OpenMP fields
2.7e-8 apart after 20 steps at 1000:1, against 5e-12 from p = 0); it has no equation of
state, no sound speed and no background pressure, and its pressure is defined up to a
constant (the noise is measured after removing the mean offset). ``--projection``:
``exact`` (default; the PPE K = A*A of the projection's own gradient, walls outside its
operator: an orthogonal projection, which keeps the jittered 1:1 layers at rest to 1e-8
√(gH), where the Cummins–Rudman Laplacian of ``approximate`` leaves 1.7e-3 with equal
viscosities and 0.26 with μ ratio 100; ``docs/benchmarks/stability.md``).

Defaults: H = 1, g = 1, ρ1 = 1, ratio 10, μ1 = 0.01, μ2 = μ1/100; with WCSPH c0 = 10 √(gH)
in the heavy fluid and equal stiffness ρ0c²/γ in the light one, the masses from the
inverse equation of state.
``--nx`` is particles across H.
"""
import math

import numpy as np
from mpsph.case import subplots
from mpsph.scenes import PeriodicChannelCase
from mpsph.schemes import ISPHProjectionScheme, Phase, ThetaWCSPHScheme, choose_scheme
from mpsph.checks import ParameterError, check_positive, check_range
from mpsph.measured import MEASURED_HELP as MEASURED


def hydrostatic_pressure(y, H, a, rho1, rho2, g):
    """Exact pressure of the two layers at rest, zero at the top wall y = H."""
    y = np.asarray(y, dtype=float)
    upper = rho2 * g * (H - y)
    lower = rho2 * g * (H - a) + rho1 * g * (a - y)
    return np.where(y >= a, upper, lower)


class HydrostaticTank(PeriodicChannelCase):
    swept = True
    case_name = 'hydrostatic_tank'
    title = 'Two layers at rest under gravity, heavy under light (walls, 2D)'
    nx_default = 20
    nx_help = 'particles across the height H'
    nx_range = (6, 400)
    history_every = 50
    mpi_hint = ('run it serially, or on several ranks with --scheme wcsph --closed '
                '--density-ratio 1 (the WCSPH layers hold at 1:1 only)')

    def add_case_options(self, group):
        group.add_argument('--height', type=float, default=1.0, help='Height H.')
        group.add_argument('--g', type=float, default=1.0, help='Gravity g.')
        group.add_argument('--rho1', type=float, default=1.0, help='Heavy-fluid density.')
        group.add_argument('--density-ratio', type=float, default=10.0,
                           dest='density_ratio', help='ρ1/ρ2, 1..1e4' + MEASURED)
        group.add_argument('--mu1', type=float, default=0.01, help='Heavy-fluid viscosity.')
        group.add_argument('--viscosity-ratio', type=float, default=100.0,
                           dest='viscosity_ratio', help='μ1/μ2, 1e-3..1e4' + MEASURED)
        group.add_argument('--mach-factor', type=float, default=10.0, dest='mach_factor',
                           help='c0 of the heavy fluid / sqrt(gH).')
        group.add_argument('--t-end', type=float, default=2.0, dest='t_end',
                           help='End time (sqrt(H/g) = 1 at the default H and g).')
        group.add_argument('--closed', action='store_true', default=False,
                           help='Side walls instead of periodicity in x (MPI runs need it, '
                                'with --scheme wcsph).')
        group.add_argument('--jitter', type=float, default=0.0,
                           help='Start off the lattice: each fluid particle displaced by a '
                                'uniform random ±jitter·Δx in x and y (seeded), 0..0.3.')
        group.add_argument('--projection', choices=('exact', 'approximate'),
                           default='exact',
                           help="ISPH: 'exact' (K = A*A of the projection's own gradient: "
                                "an orthogonal projection, default) or 'approximate' (the "
                                "Cummins-Rudman Laplacian).")

    def consume_case_options(self):
        o = self.options
        self.H = check_positive('height', o.height)
        self.g = check_positive('g', o.g)
        self.rho1 = check_positive('rho1', o.rho1)
        self.ratio = check_range('density_ratio', o.density_ratio, lo=1.0, hi=1e4)
        self.mu1 = check_positive('mu1', o.mu1)
        self.mu_ratio = check_range('viscosity_ratio', o.viscosity_ratio, lo=1e-3, hi=1e4)
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        self.t_end = check_positive('t_end', o.t_end)
        self.closed = bool(o.closed)
        self.jitter = check_range('jitter', o.jitter, lo=0.0, hi=0.3)
        self.dx = self.H / self.nx
        self.a = 0.5 * self.H
        self.width = 12 * self.dx
        self.c0 = self.mach_factor * math.sqrt(self.g * self.H)
        self.method = o.scheme
        self.projection = o.projection
        if o.projection != 'exact' and self.method != 'isph':
            raise ParameterError(f"mpsph: --projection {o.projection} takes --scheme isph")
        if self.method == 'isph':
            self.refuse_mpi_for_isph()
            if not self.closed and (o.with_opencl or o.with_cuda):
                raise ParameterError(
                    "mpsph: --scheme isph with periodicity runs on the CPU (measured: "
                    "OpenCL fails making its periodic ghosts, clCreateBuffer "
                    "INVALID_BUFFER_SIZE); use --closed on a GPU")

    def sweep_point(self):
        sweep = 'hydrostatic_tank' if self.method == 'isph' else 'hydrostatic_tank wcsph'
        return (sweep, self.ratio, self.mu_ratio, ('--density-ratio', '--viscosity-ratio'))

    def case_parameters(self):
        s = self.scheme.scheme
        p = dict(nx=self.nx, height=self.H, g=self.g, rho1=self.rho1,
                 density_ratio=self.ratio, mu1=self.mu1, viscosity_ratio=self.mu_ratio,
                 t_end=self.t_end, scheme=self.method, kernel=s.kernel, hdx=s.hdx,
                 closed=self.closed, jitter=self.jitter, dt=s.get_timestep())
        if self.method == 'isph':
            p.update(correction=s.correction, tolerance=s.tolerance, p_b=0.0,
                     projection=self.projection)
        else:
            p.update(c0=self.c0, density=s.density, pressure=s.pressure, p_b=s.p_b)
        return p

    def create_scheme(self):
        wcsph = ThetaWCSPHScheme(walls=['wall'], dim=2)
        isph = ISPHProjectionScheme(fluid='fluid', walls=['wall'], dim=2)
        return choose_scheme('isph', wcsph=wcsph, isph=isph)

    def configure_scheme(self):
        phases = [Phase('heavy', self.rho1, self.mu1, self.c0),
                  Phase('light', self.rho1 / self.ratio, self.mu1 / self.mu_ratio,
                        self.c0 * math.sqrt(self.ratio))]
        kw = dict(phases=phases, dx=self.dx, gravity=(0, -self.g, 0), tf=self.t_end)
        if self.method == 'isph':
            kw.update(u_ref=math.sqrt(self.g * self.H), periodic=not self.closed,
                      exact_projection=self.projection == 'exact')
        self.scheme.configure(**kw)

    def create_particles(self):
        x, y, xw, yw = self.channel_lattice()
        low = y < self.a                # the layers of the lattice rows, before any jitter
        if self.jitter > 0:
            rng = np.random.default_rng(1)
            x = x + self.jitter * self.dx * rng.uniform(-1, 1, x.size)
            y = y + self.jitter * self.dx * rng.uniform(-1, 1, y.size)
        wall = self.scheme.make_wall_array('wall', x=xw, y=yw)
        if self.method == 'isph':
            return [self.scheme.make_fluid_array(x=x, y=y, phase=np.where(low, 0, 1)), wall]
        p = self.scheme.p_b + hydrostatic_pressure(y, self.H, self.a, self.rho1,
                                                   self.rho1 / self.ratio, self.g)
        arrays = []
        for name, sel in (('heavy', low), ('light', ~low)):
            rho = self.scheme.density_for_pressure(name, p[sel])
            arrays.append(self.scheme.make_phase_array(name, x=x[sel], y=y[sel], rho=rho))
        return arrays + [wall]

    @staticmethod
    def layers(arrays):
        """``{'heavy': (y, p, tag), 'light': ...}`` of particle arrays by name (one per
        layer, or the one ISPH array with its ``phase``)."""
        if 'fluid' in arrays:
            pa = arrays['fluid']
            k = np.round(pa.phase).astype(int)
            return {name: (pa.y[k == i], pa.p[k == i], pa.tag[k == i])
                    for i, name in enumerate(('heavy', 'light'))}
        return {name: (arrays[name].y, arrays[name].p, arrays[name].tag)
                for name in ('heavy', 'light')}

    def extra_history(self, solver):
        arrays = {pa.name: pa for pa in self._history_arrays()}
        for pa in arrays.values():
            if pa.gpu is not None:
                pa.gpu.pull('y', 'tag', *(['phase'] if pa.name == 'fluid' else []))
        return {'mixing': self._mixing(self.layers(arrays), arrays[self.scheme.fluids[0]].h[0])}

    def _mixing(self, layers, h):
        (yh, _, th), (yl, _, tl) = layers['heavy'], layers['light']
        wrong, total = self.global_sum([
            np.sum(yh[th == 0] > self.a + 2 * h) + np.sum(yl[tl == 0] < self.a - 2 * h),
            np.sum(th == 0) + np.sum(tl == 0)])
        return float(wrong / total)

    def evaluate(self, run, last):
        p = run['parameters']
        H, g, rho1 = p['height'], p['g'], p['rho1']
        rho2 = rho1 / p['density_ratio']
        ys, dps = [], []
        escaped = 0
        for y, pr, tag in self.layers(last['arrays']).values():
            real = tag == 0
            escaped += int(np.count_nonzero((y[real] < 0) | (y[real] > H)))
            exact = p['p_b'] + hydrostatic_pressure(y[real], H, 0.5 * H, rho1, rho2, g)
            ys.append(y[real])
            dps.append(pr[real] - exact)
        y, dp = np.concatenate(ys), np.concatenate(dps)
        if p.get('scheme') == 'isph':
            # an incompressible pressure is defined up to a constant (the PPE's
            # Neumann problem): compared after removing its mean offset
            dp = dp - dp.mean()
        scale = rho1 * g * H
        hist = run['history']
        vel = [rec['umax'] / math.sqrt(g * H) for rec in hist]
        late = [v for rec, v in zip(hist, vel) if rec['t'] >= 2.0 * math.sqrt(H / g)]
        metrics = {'pressure_noise': float(np.sqrt(np.mean(dp ** 2)) / scale),
                   'velocity_max': max(vel), 'velocity_final': vel[-1],
                   'velocity_after_t2': max(late) if late else None,
                   'mixing_final': hist[-1]['mixing'],
                   'mixing_max': max(rec['mixing'] for rec in hist),
                   'escaped_particles': escaped,
                   'velocity_t': [rec['t'] for rec in hist], 'velocity': vel}
        reference = {'pressure_noise': 0.0, 'velocity': 0.0, 'mixing': 0.0}
        errors = {'pressure_noise': metrics['pressure_noise'],
                  'velocity': metrics['velocity_max'], 'mixing': metrics['mixing_final']}
        self._plot(y, dp / scale, hist, vel)
        return metrics, reference, errors

    def _plot(self, y, dpn, hist, vel):
        fig, ax = subplots(1, 2, figsize=(10, 4))
        ax[0].plot(dpn, y, '.', ms=2)
        ax[0].set_xlabel('(p − p_hydrostatic) / (ρ1 g H)')
        ax[0].set_ylabel('y')
        ax[1].semilogy([h['t'] for h in hist], np.maximum(vel, 1e-16))
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('max|u| / sqrt(gH)')
        self.save_figure(fig)


App = HydrostaticTank
