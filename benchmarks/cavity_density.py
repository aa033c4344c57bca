"""Density in the lid-driven cavity: WCSPH, ISPH single and double correction, and shifting.

The lecture's comparison (Szewc 2013; Szewc, Pozorski & Minier, IJNME 2012): the
Eulerian mean density and its r.m.s. (cells of the case's statistics grid, second
half of the run) for the three schemes at the same resolution and time, and the
particle density r.m.s. |ρ/ρ0 − 1| over time until the end or the blow-up. Runs
``mpsph run cavity`` in separate processes; writes ``density_maps.png``,
``rho_rms_history.png`` and ``density.json`` to ``--out``::

    python benchmarks/cavity_density.py --nx 30 --t-end 1.2 --t-long 10
"""
import argparse
import json
import os
import sys

import numpy as np

# the lecture's three schemes (ISPH without particle shifting), and the cavity's
# default ISPH (double correction + shifting)
VARIANTS = [('WCSPH', ['--scheme', 'wcsph']),
            ('ISPH single', ['--correction', 'single', '--shift', '0']),
            ('ISPH double', ['--correction', 'double', '--shift', '0']),
            ('ISPH double + shifting', ['--correction', 'double'])]


def run(args, out):
    from mpsph.cli import run_in_subprocess
    res, proc = run_in_subprocess('cavity', args, out)
    with open(os.path.join(out, 'history.json')) as f:
        hist = json.load(f)
    failed = None if res is not None else proc.stderr.strip().splitlines()[-1]
    return res, hist, failed


def stats(out):
    s = np.load(os.path.join(out, 'density_stats.npy'))
    n = np.maximum(s[0], 1)
    mean = s[1] / n
    rms = np.sqrt(np.maximum(s[2] / n - mean ** 2, 0.0))
    return np.where(s[0] > 0, mean, np.nan), np.where(s[0] > 0, rms, np.nan)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--nx', type=int, default=30)
    ap.add_argument('--t-end', type=float, default=1.2, dest='t_end',
                    help='End of the runs for the maps (the single correction must '
                         'survive it).')
    ap.add_argument('--t-long', type=float, default=10.0, dest='t_long',
                    help='End of the runs for the r.m.s. history (0: skip them).')
    ap.add_argument('--work', default='bench_runs/cavity_density')
    ap.add_argument('--out', default='docs/benchmarks/cavity')
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    summary = {}
    fig, axes = plt.subplots(2, len(VARIANTS), figsize=(4 * len(VARIANTS), 7.5))
    for col, (name, opts) in enumerate(VARIANTS):
        out = os.path.join(a.work, name.replace(' ', '_') + '_maps')
        res, hist, failed = run(['--nx', str(a.nx), '--t-end', str(a.t_end)] + opts, out)
        mean, rms = stats(out)
        summary[name] = {'maps_failed': failed,
                         'mean_deviation_max': float(np.nanmax(np.abs(mean - 1))),
                         'rms_mean': float(np.nanmean(rms)), 'rms_max': float(np.nanmax(rms)),
                         'wall_time_s': res['wall_time_s'] if res else None,
                         'errors': res['errors'] if res else None}
        for row, (field, label) in enumerate(((mean, 'mean ρ/ρ0'), (rms, 'ρ r.m.s./ρ0'))):
            ax = axes[row, col]
            im = ax.imshow(field.T, origin='lower', extent=(0, 1, 0, 1), cmap='viridis')
            fig.colorbar(im, ax=ax, shrink=0.8)
            ax.set_title(f'{name}: {label}')
        print(name, summary[name], flush=True)
    fig.suptitle(f'Lid-driven cavity Re 100, nx {a.nx}, statistics over '
                 f't = {a.t_end / 2:g}..{a.t_end:g}')
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'density_maps.png'), dpi=100)
    plt.close(fig)
    if a.t_long > 0:
        fig, ax = plt.subplots(figsize=(6, 4))
        for name, opts in VARIANTS:
            out = os.path.join(a.work, name.replace(' ', '_') + '_long')
            res, hist, failed = run(['--nx', str(a.nx), '--t-end', str(a.t_long)] + opts, out)
            t = [h['t'] for h in hist['history']]
            r = [h['rho_rms'] for h in hist['history']]
            ax.semilogy(t, r, label=name + (' (blew up)' if failed else ''))
            summary[name].update(long_failed=failed, rho_rms_end=r[-1], t_end_reached=t[-1],
                                 long_errors=res['errors'] if res else None,
                                 long_wall_time_s=res['wall_time_s'] if res else None)
            print(name, 'long:', failed or res['errors'], flush=True)
        ax.set_xlabel('t U/L')
        ax.set_ylabel('r.m.s. of ρ/ρ0 − 1 over the particles')
        ax.set_title(f'Cavity Re 100, nx {a.nx}')
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, 'rho_rms_history.png'), dpi=100)
        plt.close(fig)
    with open(os.path.join(a.out, 'density.json'), 'w') as f:
        json.dump(summary, f, indent=1)
    return 0


if __name__ == '__main__':
    sys.exit(main())
