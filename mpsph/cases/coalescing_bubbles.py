"""Two bubbles rising in line and merging: time to merge and interface length against resolution.

The lecture's in-line pair (Szewc 2014, compared there with the lattice-Boltzmann runs
of Cheng et al., Comput. Fluids 39 (2010) 260): two equal bubbles of diameter d, the
trailing one ``--separation`` × d below the leading one on the same vertical line, in a
closed box (no slip at the bottom and top, free slip at the sides). The trailing
bubble is drawn into the leading one's wake, catches up and merges. Defaults: the
lecture's ratios ρ_l/ρ_g = 1000, μ_l/μ_g = 100, Eo = ρ_l g d²/σ = 16, Mo = g μ_l⁴/(ρ_l σ³)
= 2e-4 (Re of order 10–30, where in-line pairs coalesce), d = 0.5 in a 4d × 8d box,
separation 1.5 d, gas sound speed 10 × the liquid's (``--c-ratio``; equal stiffness
would be √1000 = 31.6 ×, a 3 × smaller time step). Cheng et al.'s parameters and curves are not in
``shared/reference``: the comparison is self-convergence (``mpsph validate`` runs three
resolutions) of the merge time t_m (the first output at which the c = 0.5 contour has
one closed piece) and of the interface length S(t) (contour and SPH Σ|n|m/ρ).

Everything else (options, scheme, numerics) is the rising-bubble case's
(``mpsph run rising_bubble -h``); ``--nx`` is particles across the width.
"""
import math

import numpy as np

from mpsph.case import subplots
from mpsph.cases.rising_bubble import RisingBubble
from mpsph.checks import ParameterError, check_range

DEFAULTS = dict(eo=16.0, mo=2e-4, density_ratio=1000.0, viscosity_ratio=100.0,
                width=2.0, height=4.0, yc=0.75, t_end=3.0, c_ratio=10.0)


class CoalescingBubbles(RisingBubble):
    case_name = 'coalescing_bubbles'
    title = 'Two bubbles rising in line and merging: merge time, S(t) (walls, 2D)'
    nx_default = 40
    # measured with the harmonic-mean viscous term alone (the transpose term is
    # validated on Hysing's bubble only): --viscous-transpose switches it on
    scheme_defaults = {}

    def add_case_options(self, group):
        super().add_case_options(group)
        group.add_argument('--separation', type=float, default=1.5,
                           help='Initial centre distance / d, 1.1..10 (trailing bubble below).')
        group.set_defaults(**DEFAULTS)

    def consume_case_options(self):
        super().consume_case_options()
        self.separation = check_range('separation', self.options.separation, lo=1.1, hi=10.0)
        top = self.yc0 + 2 * self.radius * self.separation + self.radius
        if top >= self.H:
            raise ParameterError(
                f"mpsph: the leading bubble would reach y = {top:g}, above the height "
                f"{self.H:g}: lower --separation or --centre-y, or raise --height")

    def bubble_centres(self):
        x = 0.5 * self.width
        return [(x, self.yc0), (x, self.yc0 + 2 * self.radius * self.separation)]

    def sweep_point(self):
        # swept with its own Eo and Mo (the defaults)
        return (self.case_name, self.ratio, self.mu_ratio,
                ('--density-ratio', '--viscosity-ratio'))

    def case_parameters(self):
        return dict(super().case_parameters(), separation=self.separation)

    def is_hysing_case1(self, p):
        return False

    def evaluate(self, run, last):
        p = run['parameters']
        hist = [r for r in run['history'] if 'yc' in r]
        shapes = self.shape_series(p)
        ts = np.array([s['t'] for s in shapes])
        pieces = np.array([s['pieces'] for s in shapes])
        merged = np.flatnonzero((pieces == 1) & (np.cumsum(pieces >= 2) > 0))
        d = 2 * p['radius']
        t_unit = math.sqrt(d / p['g'])
        metrics = {
            't_merge': float(ts[merged[0]]) if merged.size else None,
            't_merge_over_sqrt_d_g': float(ts[merged[0]] / t_unit) if merged.size else None,
            'S_contour': [s['S'] for s in shapes], 'pieces': pieces.tolist(),
            't_shape': ts.tolist(), 't': [r['t'] for r in hist], 'S_sph': [r['S'] for r in hist],
            'y_c': [r['yc'] for r in hist], 'V_c': [r['vc'] for r in hist],
            'area_change': float(hist[-1]['area'] / (2 * math.pi * p['radius'] ** 2) - 1.0),
            'S_initial': 2 * 2 * math.pi * p['radius'],
        }
        if merged.size:
            after = shapes[merged[0]:]
            metrics['circularity_end'] = after[-1]['circularity']
            metrics['aspect_ratio_end'] = after[-1]['aspect_ratio']
        reference = {'source': "none in shared/reference (Cheng et al. 2010's curves are not "
                               "public): self-convergence of t_merge across resolutions"}
        self._plot_pair(p, shapes, hist, metrics)
        return metrics, reference, {}

    def _plot_pair(self, p, shapes, hist, m):
        fig, ax = subplots(1, 3, figsize=(14, 5), gridspec_kw={'width_ratios': [1, 1.3, 1.3]})
        from mpsph.postprocess.interface import snapshots
        pick = snapshots(shapes)
        for s in pick:
            col = ax[0].plot([], [])[0].get_color()
            for ln in s['lines']:
                ax[0].plot(ln[:, 0], ln[:, 1], '-', color=col, lw=1)
            ax[0].plot([], [], '-', color=col, label=f"t = {s['t']:.2f}")
        ax[0].set_xlim(0, p['width'])
        ax[0].set_ylim(0, p['height'])
        ax[0].set_aspect('equal')
        ax[0].legend(fontsize=6, loc='lower right')
        ax[1].plot(m['t_shape'], m['S_contour'], label='c = 0.5 contour')
        ax[1].plot(m['t'], m['S_sph'], label='SPH Σ|n| m/ρ')
        ax[1].axhline(m['S_initial'], color='k', ls=':', lw=1, label='two circles')
        if m['t_merge'] is not None:
            ax[1].axvline(m['t_merge'], color='r', ls='--', lw=1, label='merged (one contour)')
        ax[1].set_xlabel('t')
        ax[1].set_ylabel('interface length S')
        ax[1].legend()
        ax[2].plot(m['t'], m['y_c'])
        ax[2].set_xlabel('t')
        ax[2].set_ylabel('centroid of the bubble phase y_c')
        self.save_figure(fig)


App = CoalescingBubbles
