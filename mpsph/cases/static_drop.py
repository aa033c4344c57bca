"""Static circular drop in a periodic box: Laplace pressure jump and spurious currents.

A drop of radius R at rest in a periodic square box of side 4R, surface
tension σ, no gravity. The exact steady state is u = 0 with the Laplace jump
Δp = σ/R (2D; ``--dim 3``: a sphere in a periodic cube, Δp = 2σ/R). Metrics: Δp from the particles (mean pressure inside r < R − 3h
minus mean outside r > R + 3h) against σ/R, and the spurious-current capillary
number Ca = max|u| μ/σ over time.

Default parameters (Adami, Hu & Adams 2010 use the same box and σ): R = 0.25,
σ = 1, ρ_drop = 1, μ_drop = 0.05 (Oh = μ/√(ρσR) = 0.1), c0 = 10 √(σ/(ρ R)).
``--density-ratio`` ρ_drop/ρ_matrix (default 1, also 1000) and
``--viscosity-ratio`` μ_drop/μ_matrix (default 1). ``--nx`` is R/Δx.
``--translate U``: both phases start with the uniform velocity U x̂ (periodic box), a
Galilean-invariance test (the translating drop of Popinet 2009, J. Comput. Phys.
228:5838): the exact state is the static one carried at U, and the metrics are taken in
the drop's frame (Ca from max|u − U x̂|, the jump about the moving centre).

Schemes (``--scheme``): ``wcsph`` (default: the Θ scheme, one array per phase) and
``isph`` (the two-phase projection, both phases in one array, the exact projection and
the CSF force in the projection gradient's form: a balanced force; periodic box, CPU;
by default Wendland C2 at h = 1.5Δx, the smoothed curvature and PCG tolerance 1e-2, the
form that measured best: ``case_scheme_defaults``).
ISPH has no sound speed: ``--mach-factor`` and ``--c-ratio`` do not apply.
"""
import types

import numpy as np

from mpsph.case import subplots
from mpsph.scenes import PeriodicDropCase
from mpsph.reference import laplace_pressure_jump
from mpsph.checks import ParameterError, check_positive, check_range
from mpsph.schemes import ISPHProjectionScheme, Phase, ThetaWCSPHScheme, choose_scheme


class StaticDrop(PeriodicDropCase):
    swept = True
    case_name = 'static_drop'
    title = 'Static drop: Laplace jump and spurious currents (periodic, 2D)'
    nx_default = 20
    nx_help = 'particles per drop radius, R/dx'
    nx_range = (4, 400)
    dims = (2, 3)

    def add_geometry_options(self, group):
        group.add_argument('--radius', type=float, default=0.25, help='Drop radius R.')

    def consume_geometry(self):
        self.R = self.R_ref = check_positive('radius', self.options.radius)
        self.L = 4.0 * self.R
        self.dx = self.R / self.nx

    def geometry_parameters(self):
        return {'radius': self.R, 'translate': self.translate}

    def sweep_point(self):
        sweep = 'static_drop' if self.method == 'wcsph' else f'static_drop {self.method}'
        return (sweep, self.ratio, self.mu_ratio, ('--density-ratio', '--viscosity-ratio'))

    def case_parameters(self):
        p = super().case_parameters()
        s = self.scheme.scheme
        p['scheme'] = self.method
        if self.method == 'isph':
            p.update(tolerance=s.tolerance, curvature_smoothing=s.curvature_smoothing,
                     csf=s.csf)
        return p

    def centre(self):
        return (self.L / 2,) * 2 + ((self.L / 2,) if self.dim == 3 else (0.0,))

    def inside(self, x, y, z):
        return distance(x, y, z, self.centre()) < self.R

    def create_scheme(self):
        return choose_scheme('wcsph', wcsph=ThetaWCSPHScheme(dim=2),
                             isph=ISPHProjectionScheme(fluid='fluid', dim=2))

    def case_scheme_defaults(self):
        """ISPH: the form that measured best at R/Δx 20 (docs/benchmarks/stability.md, the
        static drop with the exact projection): Wendland C2 at h = 1.5Δx, smoothed κ
        (1:1 0.53 %, Ca 6.9e-4; 1000:1 1.33 %, Ca 4.3e-4), PCG tolerance 1e-2 (the same
        jump and Ca as 1e-4 to three digits in 1/2–1/3 of the time)."""
        out = super().case_scheme_defaults()
        if self.options.scheme == 'isph':
            out.update(kernel='WendlandQuintic', hdx=1.5, curvature_smoothing=True,
                       tolerance=1e-2)
        return out

    def consume_case_options(self):
        super().consume_case_options()
        self.translate = check_range('translate', self.options.translate, lo=0.0, hi=100.0)
        if self.translate and self.walls:
            raise ParameterError("mpsph: static_drop --translate takes the periodic box "
                                 "(got --walls)")
        self.method = self.options.scheme
        if self.translate and self.method == 'isph':
            # measured at R/Δx 10, U = 1: WCSPH carries the drop with the Laplace jump
            # and Ca of the drop at rest to four digits; ISPH (exact projection) loses
            # the translation (momentum 1 → 0.37 in 9 steps, 5e-4 by t = 0.5, with or
            # without increments; at σ = 1e-3 the run blows up in step 3)
            raise ParameterError("mpsph: static_drop --translate takes --scheme wcsph "
                                 "(measured: the exact projection does not carry a "
                                 "uniform flow, the drop's momentum falls from 1 to 5e-4 "
                                 "by t = 0.5)")
        if self.method == 'isph':
            self.refuse_mpi_for_isph()
            o = self.options
            for what, bad in (('--walls', self.walls), ('--opencl/--cuda (its periodic '
                              'ghosts fail there)', o.with_opencl or o.with_cuda)):
                if bad:
                    raise ParameterError(f"mpsph: static_drop --scheme isph runs in the "
                                         f"periodic box on the CPU (got {what})")

    def configure_scheme(self):
        if self.method != 'isph':
            return super().configure_scheme()
        phases = [Phase('drop', self.rho, self.mu, 1.0),
                  Phase('matrix', self.rho / self.ratio, self.mu / self.mu_ratio, 1.0)]
        u_cap = (self.sigma / (self.rho * self.R_ref)) ** 0.5
        self.scheme.configure(phases=phases, dx=self.dx, dim=self.dim, sigma=self.sigma,
                              periodic=True, exact_projection=True, u_ref=u_cap,
                              tf=self.t_end)

    def create_particles(self):
        if self.method != 'isph':
            arrays = super().create_particles()
        else:
            xyz, mask, box = self.drop_lattice()
            fluid = self.scheme.make_fluid_array(phase=np.where(mask[box], 0, 1),
                                                 **{k: v[box] for k, v in xyz.items()})
            if self.options.preset_laplace:
                fluid.p[:] = np.where(mask[box], laplace_pressure_jump(self.sigma, self.R,
                                                                       self.dim), 0.0)
            arrays = [fluid]
        for pa in arrays:
            if pa.name in self.scheme.fluids:
                pa.u[:] = self.translate
        return arrays



    def add_case_options(self, group):
        super().add_case_options(group)
        group.add_argument('--translate', type=float, default=0.0,
                           help='Uniform start velocity U in x (periodic box), 0..100: '
                                'the metrics in the drop\'s frame.')
        group.add_argument('--preset-laplace', action='store_true', dest='preset_laplace',
                           default=False,
                           help='Start the drop at the Laplace pressure σ/R (through its '
                                'particle masses) instead of at rest pressure.')

    def drop_density(self):
        if not self.options.preset_laplace:
            return None
        # the drop's pressure exceeds the matrix's rest pressure by σ/R
        dp = laplace_pressure_jump(self.sigma, self.R, self.dim)
        theta = self.scheme.lattice_theta()
        pm = self.scheme.phase('matrix')
        p_matrix = pm.rho0 * pm.c0 ** 2 / pm.gamma * (theta ** pm.gamma - 1.0)
        return float(self.scheme.density_for_pressure('drop', p_matrix + dp))

    def extra_history(self, solver):
        arrays = self._history_arrays()
        for pa in arrays:
            if pa.gpu is not None:
                pa.gpu.pull('x', 'y', 'z', 'p', 'tag')
        # PySPH calls post_step before it advances solver.t: the positions are at t + δt
        d, m = in_drop_frame(drop_and_matrix({pa.name: pa for pa in arrays}),
                             self.translate * (solver.t + solver.dt), self.L)
        c = self.centre()
        rec = {'laplace_dp': laplace_jump_from_particles(d, m, c, self.R, self.global_sum),
               'mixing': mixing_fraction(d, m, c, self.R, self.global_sum)}
        if self.translate:
            rel = 0.0
            for pa in arrays:
                real = pa.tag == 0
                rel = max(rel, float(np.sqrt((pa.u[real] - self.translate) ** 2
                                             + pa.v[real] ** 2 + pa.w[real] ** 2).max()))
            rec['umax_relative'] = self.global_max(rel)
        if self.method == 'isph':
            rec['ppe_iterations'] = float(arrays[0].ppe[0])
        return rec

    def evaluate(self, run, last):
        hist = run['history']
        p = run['parameters']
        R, sigma, mu = p['radius'], p['sigma'], p['mu']
        dim = p.get('dim', 2)
        c = (2 * R, 2 * R, 2 * R if dim == 3 else 0.0)
        d, m = in_drop_frame(drop_and_matrix(last['arrays']),
                             p.get('translate', 0.0) * last['solver_data']['t'], 4 * R)
        # Time average over the second half of the run: the WCSPH start excites a
        # weakly damped acoustic breathing mode that a single snapshot would alias.
        t_end = hist[-1]['t']
        dps = [rec['laplace_dp'] for rec in hist if rec['t'] >= 0.5 * t_end]
        dp = float(np.mean(dps))
        dp_exact = laplace_pressure_jump(sigma, R, dim)
        ca = [rec.get('umax_relative', rec['umax']) * mu / sigma for rec in hist]
        metrics = {'laplace_dp': dp, 'laplace_dp_std': float(np.std(dps)),
                   'mixing_max': max(rec['mixing'] for rec in hist),
                   'capillary_number_max': max(ca),
                   'capillary_number_final': ca[-1],
                   'capillary_number_t': [rec['t'] for rec in hist],
                   'capillary_number': ca,
                   'momentum_rel': max(
                       float(np.linalg.norm(rec['momentum'])) /
                       max(rec['momentum_abs'], 1e-300) for rec in hist)}
        if 'ppe_iterations' in hist[-1]:
            metrics['ppe_iterations_mean'] = float(np.mean([rec['ppe_iterations']
                                                            for rec in hist]))
        reference = {'laplace_dp': dp_exact, 'capillary_number': 0.0}
        # spurious currents once the start-up transient has passed (second half)
        late = [c for rec, c in zip(hist, ca) if rec['t'] >= 0.5 * t_end]
        metrics['capillary_number_late_max'] = max(late)
        errors = {'laplace_dp': abs(dp - dp_exact) / dp_exact,
                  'capillary_number': metrics['capillary_number_late_max']}
        self._plot(hist, ca, d, m, c)
        return metrics, reference, errors

    def _plot(self, hist, ca, d, m, c):
        fig, ax = subplots(1, 2, figsize=(10, 4))
        for pa in (d, m):
            r = distance(pa.x, pa.y, pa.z, c)
            ax[0].plot(r, pa.p, '.', ms=2, label=pa.name)
        ax[0].axhline(0, color='k', lw=0.5)
        ax[0].set_xlabel('r')
        ax[0].set_ylabel('p')
        ax[0].set_title('pressure; exact jump (d − 1)σ/R at r = R')
        ax[0].legend()
        ax[1].semilogy([h['t'] for h in hist], np.maximum(ca, 1e-16))
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('Ca = max|u| μ/σ')
        self.save_figure(fig)


def drop_and_matrix(arrays):
    """The two phases' particles (``x, y, z, p, tag, h``) of arrays by name: the
    'drop' and 'matrix' arrays, or the one ISPH 'fluid' array split by ``phase``."""
    if 'fluid' not in arrays:
        return arrays['drop'], arrays['matrix']
    pa = arrays['fluid']
    k = np.round(np.asarray(pa.phase)).astype(int)
    return [types.SimpleNamespace(name=name, **{a: np.asarray(getattr(pa, a))[k == i]
                                                for a in ('x', 'y', 'z', 'p', 'tag', 'h')})
            for i, name in enumerate(('drop', 'matrix'))]


def in_drop_frame(phases, shift, L):
    """The phases' particles (``x, y, z, p, tag, h``) with x in the frame of a drop
    carried ``shift`` along x̂, wrapped into the periodic box [0, L) (its centre stays
    where it started)."""
    if not shift:
        return phases
    return [types.SimpleNamespace(name=pa.name, x=np.mod(np.asarray(pa.x) - shift, L),
                                  **{a: np.asarray(getattr(pa, a))
                                     for a in ('y', 'z', 'p', 'tag', 'h')})
            for pa in phases]


def distance(x, y, z, centre):
    return np.sqrt((x - centre[0]) ** 2 + (y - centre[1]) ** 2 + (z - centre[2]) ** 2)


def laplace_jump_from_particles(drop, matrix, centre, R, total=np.asarray):
    """Mean pressure inside r < R - 3h minus mean outside r > R + 3h (real particles);
    ``centre`` is (x, y, z), z = 0 in 2D; ``total`` sums over MPI ranks."""
    h = drop.h[0]
    sums = []
    for pa, sel in ((drop, lambda r: r < R - 3 * h), (matrix, lambda r: r > R + 3 * h)):
        real = pa.tag == 0
        r = distance(pa.x[real], pa.y[real], pa.z[real], centre)
        p = pa.p[real][sel(r)]
        sums += [p.sum(), p.size]
    s = total(sums)
    return float(s[0] / s[1] - s[2] / s[3])


def mixing_fraction(drop, matrix, centre, R, total=np.asarray):
    """Fraction of the real particles more than 2h on the wrong side of r = R."""
    h = drop.h[0]
    counts = []
    for pa, bad in ((drop, lambda r: r > R + 2 * h), (matrix, lambda r: r < R - 2 * h)):
        real = pa.tag == 0
        r = distance(pa.x[real], pa.y[real], pa.z[real], centre)
        counts += [np.count_nonzero(bad(r)), np.count_nonzero(real)]
    wrong_drop, n_drop, wrong_matrix, n_matrix = total(counts)
    return float((wrong_drop + wrong_matrix) / (n_drop + n_matrix))


App = StaticDrop
