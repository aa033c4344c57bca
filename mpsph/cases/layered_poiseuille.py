"""Two fluid layers between walls driven by a body force: the harmonic-mean viscosity test.

Channel 0 ≤ y ≤ H, periodic in x, dummy walls (Adami et al. 2012) at rest.
Fluid 1 (μ1) fills 0 < y < a, fluid 2 (μ2) a < y < H; both driven by the same
body force per unit mass g (force per volume f_k = ρ_k g). The steady profile
is exact (``mpsph.reference.layered_poiseuille_velocity``); it needs the shear
stress to be continuous at the interface, which the harmonic-mean viscosity
gives. Metric: L∞ error of u(y) against the exact profile, relative to its
maximum, at the end of the run: by default when the start-up from rest has decayed to
1e-3 of the steady profile, t_end = ln(10³)/λ1, λ1 the slowest decay rate of the
two-layer problem (``mpsph.reference.layered_poiseuille_decay_rate``).

Defaults (``shared/reference``): H = 1, a = 0.5, μ1 = 1, μ2 = 0.1 (μ1/μ2 = 10),
ρ = 1, g = 1, no surface tension (a flat interface has no curvature). ``--nx``
is particles across H.
"""
import math

import numpy as np
from mpsph.case import subplots
from mpsph.scenes import PeriodicChannelCase
from mpsph.reference import layered_poiseuille_decay_rate, layered_poiseuille_velocity
from mpsph.schemes import Phase, ThetaWCSPHScheme
from mpsph.checks import check_positive, check_range


class LayeredPoiseuille(PeriodicChannelCase):
    swept = True
    case_name = 'layered_poiseuille'
    title = 'Two-layer channel flow, mu1/mu2 = 10: profile vs exact (walls, 2D)'
    nx_default = 20
    nx_help = 'particles across the channel height H'
    nx_range = (6, 400)
    history_every = 50

    def add_case_options(self, group):
        group.add_argument('--height', type=float, default=1.0, help='Channel height H.')
        group.add_argument('--interface', type=float, default=0.5,
                           help='Interface height a as a fraction of H, (0, 1).')
        group.add_argument('--mu1', type=float, default=1.0, help='Lower-layer viscosity.')
        group.add_argument('--mu2', type=float, default=0.1, help='Upper-layer viscosity.')
        group.add_argument('--rho1', type=float, default=1.0, help='Lower-layer density.')
        group.add_argument('--rho2', type=float, default=1.0, help='Upper-layer density.')
        group.add_argument('--g', type=float, default=1.0,
                           help='Driving body force per unit mass (along x).')
        group.add_argument('--t-end', type=float, default=None, dest='t_end',
                           help='End time (default: the start-up decayed to 1e-3, '
                                'ln(10³)/λ1 with λ1 the slowest decay rate).')

    def consume_case_options(self):
        o = self.options
        self.H = check_positive('height', o.height)
        self.a = self.H * check_range('interface', o.interface, lo=0, hi=1,
                                      lo_open=True, hi_open=True)
        self.mu1 = check_positive('mu1', o.mu1)
        self.mu2 = check_positive('mu2', o.mu2)
        self.rho1 = check_positive('rho1', o.rho1)
        self.rho2 = check_positive('rho2', o.rho2)
        self.g = check_positive('g', o.g)
        self.dx = self.H / self.nx
        y = np.linspace(0, self.H, 201)
        self.u_max = float(np.max(self._exact(y)))
        if o.t_end is None:
            # the start-up's slowest mode down to 1e-3 (a run that stops earlier measures
            # its own transient: at equal viscosities 3 × (H/π)²/ν left 4.3 % at nx 20)
            lam = layered_poiseuille_decay_rate(self.a, self.H, self.rho1, self.mu1,
                                                self.rho2, self.mu2)
            self.t_end = math.log(1e3) / lam
        else:
            self.t_end = check_positive('t_end', o.t_end)
        self.width = 12 * self.dx

    def _exact(self, y):
        return layered_poiseuille_velocity(y, self.a, self.H, self.mu1, self.mu2,
                                           self.rho1 * self.g, self.rho2 * self.g)

    def sweep_point(self):
        return ('layered_poiseuille', self.rho1 / self.rho2, self.mu1 / self.mu2,
                ('ρ1/ρ2', 'μ1/μ2'))

    def case_parameters(self):
        return dict(nx=self.nx, height=self.H, interface=self.a, mu1=self.mu1,
                    mu2=self.mu2, rho1=self.rho1, rho2=self.rho2, g=self.g,
                    t_end=self.t_end, u_max=self.u_max,
                    density=self.scheme.density, kernel=self.scheme.kernel)

    def create_scheme(self):
        return ThetaWCSPHScheme(walls=['wall'], dim=2)

    def configure_scheme(self):
        c0 = 10 * self.u_max
        phases = [Phase('lower', self.rho1, self.mu1, c0),
                  Phase('upper', self.rho2, self.mu2,
                        c0 * math.sqrt(self.rho1 / self.rho2))]
        kw = {}
        # The viscous Laplacian needs a well-sampled kernel: on a lattice the
        # quintic spline at h = dx has a 0.07 % moment error against 0.8 % for
        # the scheme's default Wendland C2 at h = 1.5 dx (L_inf 1.6 % vs 3.4 %
        # at nx = 20, measured to the former end time). Explicit --kernel/--hdx options win.
        if self.options.kernel is None:
            kw['kernel'] = 'QuinticSpline'
        if self.options.hdx is None:
            kw['hdx'] = 1.0
        self.scheme.configure(phases=phases, dx=self.dx, gravity=(self.g, 0, 0),
                              tf=self.t_end, **kw)

    def create_particles(self):
        x, y, xw, yw = self.channel_lattice()
        low = y < self.a
        return [self.scheme.make_phase_array('lower', x=x[low], y=y[low]),
                self.scheme.make_phase_array('upper', x=x[~low], y=y[~low]),
                self.scheme.make_wall_array('wall', x=xw, y=yw)]

    def evaluate(self, run, last):
        p = run['parameters']
        ys, us = [], []
        for name in ('lower', 'upper'):
            pa = last['arrays'][name]
            real = pa.tag == 0
            ys.append(pa.y[real])
            us.append(pa.u[real])
        y, u = np.concatenate(ys), np.concatenate(us)
        exact = layered_poiseuille_velocity(y, p['interface'], p['height'], p['mu1'],
                                            p['mu2'], p['rho1'] * p['g'], p['rho2'] * p['g'])
        err = np.abs(u - exact)
        metrics = {'u_max_sph': float(u.max()), 'linf_abs': float(err.max()),
                   'l2_abs': float(np.sqrt(np.mean(err ** 2)))}
        reference = {'u_max': p['u_max']}
        errors = {'linf': float(err.max() / p['u_max']),
                  'l2': metrics['l2_abs'] / p['u_max'],
                  'u_max': abs(metrics['u_max_sph'] - p['u_max']) / p['u_max']}
        self._plot(y, u, p)
        return metrics, reference, errors

    def _plot(self, y, u, p):
        yy = np.linspace(0, p['height'], 300)
        fig, ax = subplots(figsize=(5, 4))
        ax.plot(u, y, '.', ms=3, label='SPH')
        ax.plot(layered_poiseuille_velocity(yy, p['interface'], p['height'], p['mu1'],
                                            p['mu2'], p['rho1'] * p['g'],
                                            p['rho2'] * p['g']), yy, 'k-', label='exact')
        ax.axhline(p['interface'], color='gray', ls=':')
        ax.set_xlabel('u')
        ax.set_ylabel('y')
        ax.legend()
        self.save_figure(fig)


App = LayeredPoiseuille
