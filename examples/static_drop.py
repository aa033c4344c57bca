"""Static circular drop in a periodic box: Laplace pressure jump and spurious currents. (1 minute)

A drop of radius R at rest in a periodic square box of side 4R, surface
tension σ, no gravity. The exact steady state is u = 0 with the Laplace jump
Δp = σ/R (2D). Metrics: Δp from the particles (mean pressure inside r < R − 3h
minus mean outside r > R + 3h) against σ/R, and the spurious-current capillary
number Ca = max|u| μ/σ over time.

Default parameters (Adami, Hu & Adams 2010 use the same box and σ): R = 0.25,
σ = 1, ρ_drop = 1, μ_drop = 0.05 (Oh = μ/√(ρσR) = 0.1), c0 = 10 √(σ/(ρ R)).
``--density-ratio`` ρ_drop/ρ_matrix (default 1, also 1000) and
``--viscosity-ratio`` μ_drop/μ_matrix (default 1). ``--nx`` is R/Δx.
"""
import math

import numpy as np
from pysph.base.nnps import DomainManager

from mpsph.case import MpsphCase
from mpsph.reference import laplace_pressure_jump
from mpsph.schemes import Phase, ThetaWCSPHScheme
from mpsph.validate import check_positive, check_range


class StaticDrop(MpsphCase):
    case_name = 'static_drop'
    title = 'Static drop: Laplace jump and spurious currents (periodic, 2D)'
    runtime = '1 minute'
    nx_default = 20
    nx_help = 'particles per drop radius, R/dx'
    nx_range = (4, 400)

    def add_case_options(self, group):
        group.add_argument('--radius', type=float, default=0.25, help='Drop radius R.')
        group.add_argument('--sigma', type=float, default=1.0, help='Surface tension σ.')
        group.add_argument('--rho', type=float, default=1.0, help='Drop density.')
        group.add_argument('--mu', type=float, default=0.05, help='Drop viscosity.')
        group.add_argument('--density-ratio', type=float, default=1.0,
                           dest='density_ratio', help='ρ_drop/ρ_matrix, 1..1e4.')
        group.add_argument('--viscosity-ratio', type=float, default=1.0,
                           dest='viscosity_ratio', help='μ_drop/μ_matrix, 1e-3..1e4.')
        group.add_argument('--mach-factor', type=float, default=10.0,
                           dest='mach_factor',
                           help='c0 / sqrt(σ/(ρR)), the inverse capillary Mach number.')
        group.add_argument('--c-ratio', type=float, default=1.0, dest='c_ratio',
                           help='c0_matrix / c0_drop, 0.1..100; sqrt(density ratio) '
                                'gives both phases the same stiffness ρ0c²/γ '
                                '(Colagrossi & Landrini 2003) at a smaller time step.')
        group.add_argument('--t-end', type=float, default=0.5, dest='t_end',
                           help='End time (in units of the default problem).')

    def consume_case_options(self):
        o = self.options
        self.R = check_positive('radius', o.radius)
        self.sigma = check_positive('sigma', o.sigma)
        self.rho = check_positive('rho', o.rho)
        self.mu = check_positive('mu', o.mu)
        self.ratio = check_range('density_ratio', o.density_ratio, lo=1.0, hi=1e4)
        self.mu_ratio = check_range('viscosity_ratio', o.viscosity_ratio, lo=1e-3, hi=1e4)
        self.mach_factor = check_range('mach_factor', o.mach_factor, lo=1.0, hi=1e3)
        self.t_end = check_positive('t_end', o.t_end)
        self.c_ratio = check_range('c_ratio', o.c_ratio, lo=0.1, hi=100.0)
        self.L = 4.0 * self.R
        self.dx = self.R / self.nx
        self.c0 = self.mach_factor * math.sqrt(self.sigma / (self.rho * self.R))

    def case_parameters(self):
        return dict(nx=self.nx, radius=self.R, sigma=self.sigma, rho=self.rho,
                    mu=self.mu, density_ratio=self.ratio,
                    viscosity_ratio=self.mu_ratio, c0=self.c0, c_ratio=self.c_ratio,
                    t_end=self.t_end,
                    density=self.scheme.density, kernel=self.scheme.kernel,
                    hdx=self.scheme.hdx)

    def create_scheme(self):
        # Placeholder phases: replaced in configure_scheme once options are read.
        return ThetaWCSPHScheme([Phase('drop', 1, 1, 1), Phase('matrix', 1, 1, 1)],
                                dim=2)

    def configure_scheme(self):
        rho_m = self.rho / self.ratio
        phases = [Phase('drop', self.rho, self.mu, self.c0),
                  Phase('matrix', rho_m, self.mu / self.mu_ratio,
                        self.c0 * self.c_ratio)]
        self.scheme.configure(
            phases=phases, dx=self.dx, sigma={('drop', 'matrix'): self.sigma},
            tf=self.t_end, pfreq=10 ** 9)
        self.scheme.configure_solver(output_at_times=[self.t_end])

    def create_domain(self):
        return DomainManager(xmin=0, xmax=self.L, ymin=0, ymax=self.L,
                             periodic_in_x=True, periodic_in_y=True)

    def create_particles(self):
        dx = self.dx
        x, y = np.mgrid[dx / 2:self.L:dx, dx / 2:self.L:dx]
        x, y = x.ravel(), y.ravel()
        r = np.hypot(x - self.L / 2, y - self.L / 2)
        inside = r < self.R
        drop = self.scheme.make_phase_array('drop', x=x[inside], y=y[inside])
        matrix = self.scheme.make_phase_array('matrix', x=x[~inside], y=y[~inside])
        return [drop, matrix]

    def extra_history(self, solver):
        d, m = self._history_arrays()
        for pa in (d, m):
            if pa.gpu is not None:
                pa.gpu.pull('x', 'y', 'p', 'tag')
        return {'laplace_dp': laplace_jump_from_particles(d, m, self.L / 2, self.R)}

    def evaluate(self, run, last):
        hist = run['history']
        p = run['parameters']
        R, sigma, mu = p['radius'], p['sigma'], p['mu']
        arrays = last['arrays']
        c = 2 * R
        d = arrays['drop']
        m = arrays['matrix']
        # Time average over the second half of the run: the WCSPH start excites a
        # weakly damped acoustic breathing mode that a single snapshot would alias.
        t_end = hist[-1]['t']
        dps = [rec['laplace_dp'] for rec in hist if rec['t'] >= 0.5 * t_end]
        dp = float(np.mean(dps))
        dp_exact = laplace_pressure_jump(sigma, R, 2)
        ca = [rec['umax'] * mu / sigma for rec in hist]
        metrics = {'laplace_dp': dp, 'laplace_dp_std': float(np.std(dps)),
                   'capillary_number_max': max(ca),
                   'capillary_number_final': ca[-1],
                   'capillary_number_t': [rec['t'] for rec in hist],
                   'capillary_number': ca,
                   'momentum_rel': max(
                       float(np.linalg.norm(rec['momentum'])) /
                       max(rec['momentum_abs'], 1e-300) for rec in hist)}
        reference = {'laplace_dp': dp_exact, 'capillary_number': 0.0}
        # spurious currents once the start-up transient has passed (second half)
        late = [c for rec, c in zip(hist, ca) if rec['t'] >= 0.5 * t_end]
        metrics['capillary_number_late_max'] = max(late)
        errors = {'laplace_dp': abs(dp - dp_exact) / dp_exact,
                  'capillary_number': metrics['capillary_number_late_max']}
        self._plot(hist, ca, d, m, c)
        return metrics, reference, errors

    def _plot(self, hist, ca, d, m, c):
        import os
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for pa in (d, m):
            r = np.hypot(pa.x - c, pa.y - c)
            ax[0].plot(r, pa.p, '.', ms=2, label=pa.name)
        ax[0].axhline(0, color='k', lw=0.5)
        ax[0].set_xlabel('r')
        ax[0].set_ylabel('p')
        ax[0].set_title('pressure; exact jump σ/R at r = R')
        ax[0].legend()
        ax[1].semilogy([h['t'] for h in hist], np.maximum(ca, 1e-16))
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('Ca = max|u| μ/σ')
        fig.tight_layout()
        fig.savefig(os.path.join(self.output_dir, 'static_drop.png'), dpi=100)
        plt.close(fig)


def laplace_jump_from_particles(drop, matrix, centre, R):
    """Mean pressure inside r < R - 3h minus mean outside r > R + 3h (real particles)."""
    h = drop.h[0]
    out = []
    for pa, sel in ((drop, lambda r: r < R - 3 * h), (matrix, lambda r: r > R + 3 * h)):
        real = pa.tag == 0
        r = np.hypot(pa.x[real] - centre, pa.y[real] - centre)
        out.append(float(np.mean(pa.p[real][sel(r)])))
    return out[0] - out[1]


App = StaticDrop

if __name__ == '__main__':
    app = App()
    app.run()
    app.post_process(app.info_filename)
