"""Droplet on a wall in a channel air flow, hydrophilic (30°) or hydrophobic (150°), at 1000:1.

The lecture's air-driven droplet ("Wetting phenomena in SPH (cntd.)"): a 2D drop, started
as a half-disc of radius R0 on the bottom wall of a channel of height H (no slip at both
walls, periodic in x over L), is pushed by the air flow of a mean pressure gradient G
(a force per unit volume on both phases). Capillary number Ca = μ_G U/σ = 1 (lecture),
with U = G H²/(8 μ_G) the centreline speed of the channel flow without the drop;
ρ_L/ρ_G = 1000 and μ_L/μ_G = 100 (lecture); θ_D = 30° (``--theta``; the lecture also
runs 150°) through the Olejnik & Pozorski contact-angle normal.

No reference solution exists: the case reports its measurements over time (from the c =
0.5 contour at every output, :mod:`mpsph.postprocess.wetting`): the shape sequence, the
drop's centroid velocity u_c = ∫u dA/A and position x_c(0) + ∫u_c dt (the mean
displacement: defined also once the drop is drawn into a film over the periodic channel,
where a centroid of the positions is not), the advancing (downstream) and receding
(upstream) contact-line positions and local contact angles, and whether the drop stays on
the wall. What it must show is that the run is stable at that density ratio.

Defaults: R0 = 1, σ = 1, ρ_L = 1, Oh = μ_L/√(ρ_L σ R0) = 1, so μ_G = 0.01, U = 100 and
the air's Reynolds number U H ρ_G/μ_G = 30; H = 3 R0, L = 8 R0. The air starts from the
channel's Poiseuille profile (the drop at rest); c0 of the air is 10 U (``--mach-factor``)
and the liquid's c0 × √(ρ_G/ρ_L) of it (equal stiffness); t_end = 2 μ_L R0/σ. ``--nx`` is
R0/Δx.
"""
import math

import numpy as np

from mpsph.case import subplots
from mpsph.cases.sessile_drop import SessileDrop
from mpsph.checks import ParameterError, check_range


class DropletInAirflow(SessileDrop):
    case_name = 'droplet_in_airflow'
    title = 'Air-driven droplet on a wall, theta 30/150 deg, Ca = 1, 1000:1 (2D)'
    nx_default = 10
    nx_range = (4, 200)
    history_every = 100
    defaults = dict(theta=30.0, ohnesorge=1.0, density_ratio=1000.0, viscosity_ratio=100.0,
                    substrate='no_slip', wetting_width_dx=None)
    # the raw curvature: the smoothing lowers the surface tension of a strongly deformed
    # interface a few h across (Hysing's bubble) and raises the static drop's spurious
    # currents at 1000:1 (docs/benchmarks/wetting.md)
    scheme_defaults = {}

    def add_case_options(self, group):
        super().add_case_options(group)
        group.add_argument('--ca', type=float, default=1.0,
                           help='Capillary number μ_G U/σ of the air flow, 1e-3..100.')

    def consume_case_options(self):
        o = self.options
        if o.eo:
            raise ParameterError("mpsph: droplet_in_airflow has no gravity (--eo must be 0)")
        if not o.gas:
            raise ParameterError("mpsph: droplet_in_airflow is driven by its gas (--no-gas "
                                 "is the sessile drop's)")
        # the box: H = 3 R0, L = 8 R0 unless given
        o.width = 8.0 * o.radius if o.width is None else o.width
        o.height = 3.0 * o.radius if o.height is None else o.height
        o.t_end = (2.0 * o.ohnesorge * math.sqrt(o.rho_liquid * o.radius ** 3 / o.sigma)
                   if o.t_end is None else o.t_end)
        super().consume_case_options()
        self.ca = check_range('ca', o.ca, lo=1e-3, hi=100.0)
        self.mu_g = self.mu_l / self.mu_ratio
        self.U = self.ca * self.sigma / self.mu_g
        self.G = 8.0 * self.mu_g * self.U / self.H ** 2
        # the air's c0 is mach × U; the liquid's is that over c_ratio
        self.c0 = self.mach_factor * self.U / self.c_ratio

    swept = False            # not in the ratio sweep (the sessile drop's range is not its)

    def sweep_point(self):
        return None

    def case_parameters(self):
        p = super().case_parameters()
        p.update(ca=self.ca, U=self.U, pressure_gradient=self.G,
                 reynolds_air=self.rho_g * self.U * self.H / self.mu_g)
        return p

    def pressure_gradient(self):
        return (self.G, 0.0, 0.0)

    def initial_velocity(self, name, y):
        if name != 'gas':
            return {}
        return {'u': 4.0 * self.U * y * (self.H - y) / self.H ** 2}

    def evaluate(self, run, last):
        from mpsph.postprocess.wetting import integrated_position
        p = run['parameters']
        hist = run['history']
        t = [r['t'] for r in hist]
        # the liquid's mean displacement, ∫ u_c dt from its centroid at the start: the
        # circular mean of the positions runs backwards once the drop is drawn into a
        # film over much of the periodic channel (150°, nx 12, t = 2: 0.8 R0 against
        # 3.3 R0 travelled at a positive u_c)
        xc = integrated_position(t, [r['uc'] for r in hist], hist[0]['xc'])
        shapes = self.shape_series(p, centre=lambda s: float(np.interp(s, t, xc)))
        metrics = {
            't': t, 'x_c': xc.tolist(), 'u_c': [r['uc'] for r in hist],
            'y_c': [r['yc'] for r in hist],
            'area_change': hist[-1]['area'] / hist[0]['area'] - 1.0,
            't_shape': [s['t'] for s in shapes],
            'x_receding': [s['x_left'] for s in shapes],
            'x_advancing': [s['x_right'] for s in shapes],
            'theta_receding': [s['theta_left'] for s in shapes],
            'theta_advancing': [s['theta_right'] for s in shapes],
            'height_t': [s['height'] for s in shapes],
            'u_c_end': hist[-1]['uc'], 'x_c_travel': float(xc[-1] - xc[0]),
            'theta_advancing_end': shapes[-1]['theta_right'],
            'theta_receding_end': shapes[-1]['theta_left'],
            'on_wall_end': bool(np.isfinite(shapes[-1]['x_left'])),
            'blew_up': run.get('blew_up'),
        }
        self._plot_airflow(shapes, metrics, p)
        return metrics, {}, {}

    def _plot_airflow(self, shapes, m, p):
        from mpsph.postprocess.interface import snapshots
        fig, ax = subplots(1, 3, figsize=(16, 4.2))
        for s in snapshots(shapes, 5):
            ax[0].plot(s['line'][:, 0], s['line'][:, 1], lw=1, label=f"t = {s['t']:.3g}")
        ax[0].set_xlim(m['x_c'][0] - 0.5 * p['width'],
                       max(s['line'][:, 0].max() for s in shapes) + 0.5)
        ax[0].set_ylim(0, p['height'])
        ax[0].set_aspect('equal')
        ax[0].set_title(f"θ_D = {p['theta']:g}°, Ca = {p['ca']:g}: shape sequence")
        ax[0].legend(fontsize=6)
        ax[1].plot(m['t_shape'], m['x_advancing'], label='advancing contact line')
        ax[1].plot(m['t_shape'], m['x_receding'], label='receding contact line')
        ax[1].plot(m['t'], m['x_c'], label='centroid')
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('x')
        ax[1].legend(fontsize=7)
        ax[2].plot(m['t_shape'], m['theta_advancing'], label='advancing')
        ax[2].plot(m['t_shape'], m['theta_receding'], label='receding')
        ax[2].axhline(p['theta'], color='k', ls='--', lw=1, label='θ_D')
        ax[2].set_xlabel('t')
        ax[2].set_ylabel('local contact angle [deg]')
        ax[2].legend(fontsize=7)
        self.save_figure(fig)

App = DropletInAirflow
