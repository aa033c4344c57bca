"""Where the standard density forms fail: stability maps, pressure noise, particle clustering.

``map``: the static drop and the two-layer hydrostatic tank over density ratio
× c0/U_ref × time-step factor (a fraction of the scheme's own dt limit), for
three density forms: Θ summation (mpsph, ``--density summation``), plain mass
summation ρ = Σ m_b W_ab (``--density mass``) and continuity + δ-SPH
(``--density continuity``, δ = 0.1). c0 is the heavy phase's sound speed
(U_ref: the capillary velocity √(σ/(ρR)) for the drop, √(gH) for the tank); the
light phase has equal stiffness ρ0c0² (c0 √ratio), μ ratio = min(ratio, 100).
Every point is classified by numbers:

* ``unstable``: the run stopped (non-finite velocity or max|u| > c0: mpsph's
  blow-up guard, exit code 3) or a particle left the fluid domain (tank: y < 0
  or y > H);
* ``mixing``: at some recorded time more than 1 % of the particles were more
  than 2h on the wrong side of the initial interface;
* ``disturbed``: neither, but max|u| exceeded U_ref: the state at rest is lost
  (a burst of single particles, or a start-up transient of that size);
* ``stable`` otherwise (max|u|/U_ref is recorded as well).

``noise``: tank at rest, pressure noise rms(p − p_hydrostatic)/(ρ1 g H) and
max|u|/√(gH), continuity with δ = 0.1 against δ = 0, summation for reference.

``isph_tank``: the two-layer ISPH tank at rest (``--scheme isph``) over density ratio ×
H/Δx × t_end, μ ratio 100 (and 1 at ratio 1), and air over water in a 1 cm tank,
from the lattice and from a start jittered by ±0.1Δx (times in √(H/g)), with the exact
and/or the approximate projection (``--tank-projection``; rows merged into the JSON):
max|u|/√(gH) over the run, from t = 2 on and at its end, pressure noise, mixing, cost.

``isph_drop``: the static drop (Laplace jump, spurious Ca in the second half of the run)
side by side: WCSPH (the Θ scheme, raw and smoothed κ) against two-phase ISPH (the exact
projection with the CSF force in the projection gradient's form, raw and smoothed κ, and
with Brackbill's σκn/⟨ρ⟩), at 1:1 and 1000:1 (μ ratio 100, t_end 0.2 as the validation
plan's row); ``--drop-nx`` resolutions, rows merged into the JSON by run.

``clustering``: nearest inter-particle distance (in Δx) after a static-drop run
with the cubic spline against the Wendland C2 and quintic kernels (the
pairing/subkernel effect; Szewc, Pozorski & Minier 2012).

Usage::

    python benchmarks/stability.py map [--quick]
    python benchmarks/stability.py noise
    python benchmarks/stability.py isph_tank
    python benchmarks/stability.py isph_drop [--drop-nx 10 20]
    python benchmarks/stability.py clustering
"""
import argparse
import itertools
import json
import math
import os
import sys
import tempfile
import time

import numpy as np

METHODS = {'theta': ['--density', 'summation'], 'rho': ['--density', 'mass'],
           'continuity': ['--density', 'continuity']}
RATIOS = [1, 10, 100, 1000]
MACH = [10, 20, 40]
DT_FACTORS = [0.5, 1.0, 1.5]
SCENES = {
    # case, fixed options, t_end
    'static_drop': ('static_drop', ['--nx', '6'], 0.05),
    'tank': ('hydrostatic_tank', ['--nx', '10', '--scheme', 'wcsph'], 0.5),
}
MIXING_LIMIT = 0.01


def run_outside_measured_range(case, args, out):
    """``mpsph run`` in a fresh process with ``--outside-measured-range``: these studies
    measure the forms where they fail, which the cases refuse otherwise."""
    from mpsph.cli import run_in_subprocess
    return run_in_subprocess(case, list(args) + ['--outside-measured-range'], out)


def scene_options(scene, ratio, mach, dt_factor):
    opts = ['--density-ratio', str(ratio), '--viscosity-ratio', str(min(ratio, 100)),
            '--mach-factor', str(mach), '--dt-factor', str(dt_factor)]
    if scene == 'static_drop':
        opts += ['--c-ratio', repr(math.sqrt(ratio))]   # the tank sets equal stiffness itself
    return opts


def classify(res, proc):
    """('stable' | 'mixing' | 'unstable', details) of one run."""
    if res is None:
        why = (proc.stderr.strip().splitlines() or ['failed'])[-1]
        if proc.returncode != 3:     # not mpsph's blow-up guard: a crash inside PySPH
            why = f'exit code {proc.returncode}: {why}'
        return 'unstable', {'why': why}
    m = res['metrics']
    umax = max(m.get('velocity', m.get('capillary_number', [0.0])))
    if res['case'] == 'static_drop':
        # capillary number = max|u| μ/σ: back to max|u|/U_ref
        p = res['parameters']
        umax = umax * p['sigma'] / p['mu'] / math.sqrt(p['sigma'] / (p['rho'] * p['radius']))
    d = {'umax_over_uref': float(umax), 'mixing_max': m['mixing_max']}
    if m.get('escaped_particles', 0) > 0:
        return 'unstable', dict(d, why=f"{m['escaped_particles']} particles left the domain")
    if m['mixing_max'] > MIXING_LIMIT:
        return 'mixing', d
    if umax > 1.0:
        return 'disturbed', d
    return 'stable', d


def study_map(a):
    ratios, machs, dts = (RATIOS, MACH, DT_FACTORS) if not a.quick else ([1, 1000], [10], [1.0])
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, 'stability_map.json')
    key = ('scene', 'method', 'density_ratio', 'mach', 'dt_factor')
    done = {}
    if a.resume and os.path.exists(path):
        with open(path) as fh:
            done = {tuple(r[k] for k in key): r for r in json.load(fh)['rows']}
    rows = []

    def save():
        with open(path, 'w') as fh:
            json.dump({'t_end': {s: SCENES[s][2] * a.t_scale for s in a.scenes},
                       'options': {s: SCENES[s][1] for s in a.scenes},
                       'mixing_limit': MIXING_LIMIT, 'rows': rows}, fh, indent=1)

    with tempfile.TemporaryDirectory() as tmp:
        for scene in a.scenes:
            case, fixed, t_end = SCENES[scene]
            for method, r, mach, f in itertools.product(METHODS, ratios, machs, dts):
                if (scene, method, r, mach, f) in done:
                    rows.append(done[(scene, method, r, mach, f)])
                    continue
                opts = fixed + METHODS[method] + scene_options(scene, r, mach, f) + [
                    '--t-end', str(t_end * a.t_scale)]
                out = os.path.join(tmp, f'{scene}_{method}_{r}_{mach}_{f}')
                t0 = time.perf_counter()
                res, proc = run_outside_measured_range(case, opts, out)
                state, d = classify(res, proc)
                rows.append(dict(scene=scene, method=method, density_ratio=r, mach=mach,
                                 dt_factor=f, state=state,
                                 wall_s=round(time.perf_counter() - t0, 1), **d))
                save()
                print(f'{scene:11s} {method:10s} ratio {r:5d} c0/U {mach:3d} dt x{f:<4} '
                      f'{state:9s} {d}', flush=True)
    save()
    chart_map(rows, a.scenes, ratios, machs, dts, os.path.join(a.out, 'stability_map.png'))
    return rows


def chart_map(rows, scenes, ratios, machs, dts, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    code = {'stable': 0, 'disturbed': 1, 'mixing': 2, 'unstable': 3}
    cmap = ListedColormap(['#4caf50', '#fdd835', '#ff9800', '#e53935'])
    fig, axes = plt.subplots(len(scenes), len(METHODS), squeeze=False,
                             figsize=(4.2 * len(METHODS), 2.6 * len(scenes) + 0.6))
    cols = list(itertools.product(machs, dts))
    for i, scene in enumerate(scenes):
        for j, method in enumerate(METHODS):
            ax = axes[i][j]
            grid = np.full((len(ratios), len(cols)), np.nan)
            for row in rows:
                if row['scene'] == scene and row['method'] == method:
                    grid[ratios.index(row['density_ratio']),
                         cols.index((row['mach'], row['dt_factor']))] = code[row['state']]
            ax.imshow(grid, cmap=cmap, vmin=0, vmax=3, origin='lower', aspect='auto')
            ax.set_yticks(range(len(ratios)), [str(r) for r in ratios])
            ax.set_xticks(range(len(cols)), [f'{m}\n×{f}' for m, f in cols], fontsize=7)
            ax.set_title(f'{scene}: {method}', fontsize=10)
            if j == 0:
                ax.set_ylabel('density ratio')
            if i == len(scenes) - 1:
                ax.set_xlabel('c0/U_ref, dt factor')
    fig.suptitle('green stable · yellow disturbed (max|u| > U_ref) · orange interface mixing '
                 '(> 1 % beyond 2h) · red unstable (blow-up or escape)',
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


PAGE = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'docs', 'benchmarks',
                    'stability.md')
KERNEL_NAMES = {'Wendland C2, h = 1.5Δx': "Wendland C2 (PySPH's `WendlandQuintic`), h = 1.5Δx"}


def noise_table(rows):
    """The page's table of ``tank_noise.json``."""
    import doc_tables
    return doc_tables.markdown(
        ['density form', 'ratio', 'pressure noise', 'max\\|u\\|/√(gH)'],
        [[r['variant'], str(r['density_ratio'])] +
         ([f"{100 * r['pressure_noise']:.2f} %", f"{r['velocity_max']:.2g}"]
          if r['state'] == 'ran' else [r['state'], '']) for r in rows])


def clustering_table(rows):
    """The page's table of ``clustering.json``."""
    import doc_tables
    return doc_tables.markdown(
        ['kernel', 'min distance / Δx', '1st percentile', 'fraction below Δx/2',
         'Laplace Δp error'],
        [[KERNEL_NAMES.get(r['kernel'], r['kernel'])] +
         ([f"{r['nearest_min']:.2f}", f"{r['nearest_p01']:.2f}",
           f"{100 * r['fraction_below_half_dx']:.2f} %",
           f"{100 * r['laplace_dp_error']:.2f} %"] if r['state'] == 'ran'
          else [r['state'], '', '', '']) for r in rows])


def isph_tank_table(rows):
    """The page's table of ``isph_tank.json``."""
    import doc_tables
    out = []
    for r in rows:
        head = [str(r['density_ratio']), str(r['viscosity_ratio']), str(r['nx']),
                f"{r['jitter']:g}", f"{r['t_end']:g}", r.get('projection', 'approximate')]
        if r['state'] != 'ran':
            out.append(head + [r['state'], '', '', '', '', '', ''])
            continue
        late = r['velocity_after_t2']
        out.append(head + [f"{r['dt']:.2g}", f"{r['velocity_max']:.2g}",
                           '' if late is None else f"{late:.2g}",
                           f"{r['velocity_final']:.2g}",
                           f"{100 * r['pressure_noise']:.2g} %", f"{100 * r['mixing']:.1f} %",
                           f"{r['wall_time_s']:.0f} s"])
    return doc_tables.markdown(
        ['density ratio', 'μ ratio', 'H/Δx', 'start jitter / Δx', 't_end', 'projection', 'δt',
         'max\\|u\\|/√(gH)', 'from t = 2', 'at t_end', 'pressure noise', 'mixing',
         'wall time'], out)


def isph_drop_table(rows):
    """The page's table of ``isph_drop.json``."""
    import doc_tables
    out = []
    for r in sorted(rows, key=lambda r: (r['density_ratio'], r['nx'], r['t_end'],
                                         r['order'])):
        head = [str(r['density_ratio']), r['variant'], str(r['nx']), f"{r['t_end']:g}"]
        if r['state'] != 'ran':
            out.append(head + [r['state'], '', '', '', '', '', ''])
            continue
        iters = r.get('ppe_iterations_mean')
        out.append(head + [f"{100 * r['laplace_error']:.2f} %", f"{r['ca_late']:.2g}",
                           f"{r['ca_max']:.2g}", str(r['steps']),
                           '' if iters is None else f"{iters:.0f}",
                           f"{1e3 * r['wall_time_s'] / r['steps']:.0f} ms",
                           f"{r['wall_time_s']:.0f} s"])
    return doc_tables.markdown(
        ['density ratio', 'scheme', 'R/Δx', 't_end', 'Laplace Δp error',
         'spurious Ca (2nd half)', 'Ca max', 'steps', 'PCG iterations / step',
         'wall time / step', 'to t_end'], out)


TABLES = {'tank_noise': noise_table, 'isph_tank': isph_tank_table,
          'clustering': clustering_table, 'isph_drop': isph_drop_table}


def write_tables(out, page=PAGE):
    """Rewrite the page's tables from the JSON in ``out``."""
    import doc_tables
    if not doc_tables.is_page_data(out, 'stability'):
        return
    for name, table in TABLES.items():
        path = os.path.join(out, f'{name}.json')
        if os.path.exists(path):
            with open(path) as fh:
                doc_tables.write(page, name, 'stability', table(json.load(fh)))


def save_rows(out, name, rows):
    """Write a study's rows to ``out/NAME.json`` and the page's tables from them."""
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, f'{name}.json'), 'w') as fh:
        json.dump(rows, fh, indent=1)
    write_tables(out)


def study_tables(a):
    write_tables(a.out)


def study_noise(a):
    variants = {'continuity, δ = 0.1': ['--density', 'continuity', '--delta', '0.1'],
                'continuity, δ = 0': ['--density', 'continuity', '--delta', '0'],
                'Θ summation': ['--density', 'summation']}
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for ratio in a.ratios:
            for name, opts in variants.items():
                out = os.path.join(tmp, f'{ratio}_{len(rows)}')
                res, proc = run_outside_measured_range('hydrostatic_tank', [
                    '--nx', str(a.nx), '--scheme', 'wcsph', '--density-ratio', str(ratio),
                    '--viscosity-ratio', str(min(ratio, 100)),
                    '--t-end', str(2.0 * a.t_scale)] + opts, out)
                row = {'variant': name, 'density_ratio': ratio, 'nx': a.nx}
                if res is None:
                    row['state'] = 'unstable'
                else:
                    e = res['errors']
                    row.update(state='ran', pressure_noise=e['pressure_noise'],
                               velocity_max=e['velocity'], wall_time_s=res['wall_time_s'])
                rows.append(row)
                print(row, flush=True)
    save_rows(a.out, 'tank_noise', rows)
    return rows


# density ratio, μ ratio, H/Δx, t_end (√(H/g)), start jitter (Δx)
ISPH_TANK_RUNS = [(1000, 100, 20, 20.0, 0.0), (1000, 100, 40, 20.0, 0.0),
                  (100, 100, 20, 20.0, 0.0), (100, 100, 40, 20.0, 0.0),
                  (10, 100, 20, 20.0, 0.0), (10, 100, 40, 20.0, 0.0),
                  (1, 1, 20, 20.0, 0.0), (1, 100, 20, 20.0, 0.0),
                  (1000, 100, 20, 20.0, 0.1), (100, 100, 20, 20.0, 0.1),
                  (10, 100, 20, 20.0, 0.1), (10, 100, 40, 20.0, 0.1),
                  (1, 1, 20, 20.0, 0.1), (1, 100, 20, 20.0, 0.1),
                  ('air/water', 'air/water', 20, 20.0, 0.0),
                  ('air/water', 'air/water', 20, 20.0, 0.1)]
# air over water in a 1 cm tank: ρ 1000 / 1.2, μ 1e-3 / 1.8e-5, g 9.81 (t_end in √(H/g))
AIR_WATER = ['--rho1', '1000', '--density-ratio', str(1000 / 1.2), '--mu1', '1e-3',
             '--viscosity-ratio', str(1e-3 / 1.8e-5), '--g', '9.81', '--height', '0.01']


def study_isph_tank(a):
    """The runs of ``ISPH_TANK_RUNS`` with each projection of ``--tank-projection``,
    merged into ``isph_tank.json`` (a row replaces the one of the same run)."""
    path = os.path.join(a.out, 'isph_tank.json')
    rows = []
    if os.path.exists(path):
        with open(path) as fh:
            rows = json.load(fh)

    def key(r):
        return (r['density_ratio'], r['viscosity_ratio'], r['nx'], r['t_end'], r['jitter'],
                r.get('projection', 'approximate'))
    with tempfile.TemporaryDirectory() as tmp:
        for projection in a.tank_projection:
            for ratio, mu_ratio, nx, t_end, jitter in ISPH_TANK_RUNS:
                out = os.path.join(tmp, str(len(rows)))
                scale = 1.0
                fluids = ['--density-ratio', str(ratio), '--viscosity-ratio', str(mu_ratio)]
                if ratio == 'air/water':
                    scale, fluids = math.sqrt(0.01 / 9.81), AIR_WATER
                res, proc = run_outside_measured_range('hydrostatic_tank', [
                    '--scheme', 'isph', '--projection', projection, '--nx', str(nx),
                    '--t-end', str(t_end * a.t_scale * scale), '--jitter', str(jitter)]
                    + fluids, out)
                row = {'density_ratio': ratio, 'viscosity_ratio': mu_ratio, 'nx': nx,
                       't_end': t_end * a.t_scale, 'jitter': jitter, 'projection': projection}
                if res is None:
                    row['state'] = 'unstable'
                else:
                    m = res['metrics']
                    row.update(state='ran', dt=res['parameters']['dt'] / scale,
                               steps=res['steps'], velocity_max=m['velocity_max'],
                               velocity_after_t2=m['velocity_after_t2'],
                               velocity_final=m['velocity_final'],
                               pressure_noise=m['pressure_noise'], mixing=m['mixing_max'],
                               wall_time_s=res['wall_time_s'])
                rows = [r for r in rows if key(r) != key(row)] + [row]
                print(row, flush=True)
                save_rows(a.out, 'isph_tank', sorted(rows, key=lambda r: (
                    str(r['density_ratio']), r['jitter'], r['nx'],
                    r.get('projection', 'approximate'))))
    return rows


# (label, options) of the static-drop study, in the table's order
# the ISPH rows at PCG tolerance 1e-4 unless their label says otherwise
TOL_4 = ['--ppe-tolerance', '1e-4']
QUINTIC = ['--kernel', 'QuinticSpline', '--hdx', '1.0'] + TOL_4
WENDLAND_KERNEL = ['--kernel', 'WendlandQuintic', '--hdx', '1.5']
WENDLAND = WENDLAND_KERNEL + TOL_4
# the drop's ISPH smooths κ by default
ISPH_RAW = ['--scheme', 'isph', '--no-curvature-smoothing']
ISPH_DROP_VARIANTS = [
    ('WCSPH (Θ), raw κ', []),
    ('WCSPH (Θ), smoothed κ', ['--curvature-smoothing']),
    ('ISPH exact, balanced CSF, raw κ, quintic h = Δx', ISPH_RAW + QUINTIC),
    ('ISPH exact, balanced CSF, smoothed κ, quintic h = Δx',
     ['--scheme', 'isph', '--curvature-smoothing'] + QUINTIC),
    ('ISPH exact, Brackbill CSF, raw κ, quintic h = Δx',
     ISPH_RAW + ['--csf', 'brackbill'] + QUINTIC),
    ('ISPH exact, balanced CSF, raw κ, Wendland C2 h = 1.5Δx', ISPH_RAW + WENDLAND),
    ('ISPH exact, balanced CSF, smoothed κ, Wendland C2 h = 1.5Δx',
     ['--scheme', 'isph', '--curvature-smoothing'] + WENDLAND),
    ('ISPH exact, balanced CSF, smoothed κ, Wendland C2 h = 1.5Δx, PCG tolerance 1e-2',
     ['--scheme', 'isph', '--curvature-smoothing'] + WENDLAND_KERNEL
     + ['--ppe-tolerance', '1e-2'])]
# density ratio: (t_end, options)
DROP_RATIOS = {1: (0.5, []),
               1000: (0.2, ['--density-ratio', '1000', '--viscosity-ratio', '100'])}
# the WCSPH light phase's equal stiffness (the validation plan's row)
WCSPH_1000 = ['--c-ratio', '31.6228']
# ISPH at 1000:1 also to t = 0.5 (affordable there: its second half is past the start-up)
DROP_LONGER = [(1000, 2, 0.5), (1000, 3, 0.5), (1000, 5, 0.5), (1000, 6, 0.5), (1000, 7, 0.5)]


def study_isph_drop(a):
    path = os.path.join(a.out, 'isph_drop.json')
    rows = []
    if os.path.exists(path):
        with open(path) as fh:
            rows = json.load(fh)
    runs = [(ratio, order, t_end) for ratio, (t_end, _) in DROP_RATIOS.items()
            for order in range(len(ISPH_DROP_VARIANTS))] + DROP_LONGER
    if a.drop_longer_only:
        runs = DROP_LONGER
    if a.drop_variants is not None:
        runs = [r for r in runs if r[1] in a.drop_variants]
    if a.drop_ratios is not None:
        runs = [r for r in runs if r[0] in a.drop_ratios]
    with tempfile.TemporaryDirectory() as tmp:
        for nx in a.drop_nx:
            for ratio, order, t_end in runs:
                label, opts = ISPH_DROP_VARIANTS[order]
                args = ['--nx', str(nx), '--t-end', str(t_end)] + DROP_RATIOS[ratio][1] + opts
                if ratio == 1000 and 'isph' not in opts:
                    args += WCSPH_1000
                res, proc = run_outside_measured_range('static_drop', args,
                                              os.path.join(tmp, str(len(rows))))
                row = {'density_ratio': ratio, 'variant': label, 'order': order,
                       'nx': nx, 't_end': t_end, 'args': args}
                if res is None:
                    row['state'] = 'unstable'
                else:
                    m = res['metrics']
                    row.update(state='ran', steps=res['steps'],
                               laplace_error=res['errors']['laplace_dp'],
                               ca_late=m['capillary_number_late_max'],
                               ca_max=m['capillary_number_max'],
                               ppe_iterations_mean=m.get('ppe_iterations_mean'),
                               wall_time_s=res['wall_time_s'])
                rows = [r for r in rows if (r['density_ratio'], r['variant'], r['nx'],
                                            r['t_end']) != (ratio, label, nx, t_end)]
                rows.append(row)
                print(row, flush=True)
                save_rows(a.out, 'isph_drop', rows)
    return rows


def study_clustering(a):
    from pysph.solver.utils import get_files, load
    from mpsph.postprocess import nearest_distances
    kernels = {'cubic spline, h = 1.5Δx': ['--kernel', 'CubicSpline', '--hdx', '1.5'],
               'cubic spline, h = 2Δx': ['--kernel', 'CubicSpline', '--hdx', '2.0'],
               'quintic spline, h = 1.5Δx': ['--kernel', 'QuinticSpline', '--hdx', '1.5'],
               'Wendland C2, h = 1.5Δx': ['--kernel', 'WendlandQuintic', '--hdx', '1.5']}
    rows, hists = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, opts in kernels.items():
            out = os.path.join(tmp, str(len(rows)))
            res, proc = run_outside_measured_range('static_drop', [
                '--nx', str(a.nx), '--t-end', str(0.5 * a.t_scale)] + opts, out)
            if res is None:
                rows.append({'kernel': name, 'state': 'unstable'})
                continue
            last = load(get_files(out)[-1])
            dx = res['parameters']['radius'] / res['parameters']['nx']
            d = nearest_distances(list(last['arrays'].values())) / dx
            hists[name] = d
            rows.append({'kernel': name, 'state': 'ran', 'nearest_min': float(d.min()),
                         'nearest_p01': float(np.percentile(d, 1)),
                         'fraction_below_half_dx': float(np.mean(d < 0.5)),
                         'laplace_dp_error': res['errors']['laplace_dp']})
            print(rows[-1], flush=True)
    save_rows(a.out, 'clustering', rows)
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    bins = np.linspace(0, 1.5, 61)
    for name, d in hists.items():
        ax.hist(d, bins=bins, histtype='step', lw=1.5, label=name, density=True)
    ax.set_xlabel('nearest inter-particle distance / Δx')
    ax.set_ylabel('probability density')
    ax.set_yscale('log')        # the lattice peak at 1 would hide the pairs
    ax.set_title(f'static drop, R/Δx = {a.nx}, t = {0.5 * a.t_scale}')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'clustering.png'), dpi=110)
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('study', choices=['map', 'noise', 'isph_tank', 'isph_drop', 'clustering',
                                      'tables'],
                    help="tables: rewrite the page's tables from the JSON in --out")
    ap.add_argument('--quick', action='store_true', help='map: 2 ratios, one c0 and dt.')
    ap.add_argument('--resume', action='store_true',
                    help='map: keep the points already in the output JSON.')
    ap.add_argument('--scenes', nargs='*', default=list(SCENES), choices=list(SCENES))
    ap.add_argument('--ratios', type=int, nargs='*', default=[1, 10], help='noise: ratios.')
    ap.add_argument('--nx', type=int, default=20, help='noise, clustering: resolution.')
    ap.add_argument('--tank-projection', nargs='*', default=['exact'],
                    choices=['exact', 'approximate'], dest='tank_projection',
                    help='isph_tank: the projections to run.')
    ap.add_argument('--drop-variants', type=int, nargs='*', default=None,
                    dest='drop_variants',
                    help='isph_drop: the variants to run (indices of ISPH_DROP_VARIANTS).')
    ap.add_argument('--drop-ratios', type=int, nargs='*', default=None, dest='drop_ratios',
                    help='isph_drop: the density ratios to run (1, 1000).')
    ap.add_argument('--drop-nx', type=int, nargs='*', default=[10], dest='drop_nx',
                    help='isph_drop: resolutions R/Δx.')
    ap.add_argument('--drop-longer-only', action='store_true', dest='drop_longer_only',
                    help='isph_drop: only the 1000:1 ISPH runs to t = 0.5.')
    ap.add_argument('--t-scale', type=float, default=1.0, help='Multiply every t_end.')
    ap.add_argument('--out', default='docs/benchmarks/stability')
    a = ap.parse_args(argv)
    {'map': study_map, 'noise': study_noise, 'isph_tank': study_isph_tank,
     'isph_drop': study_isph_drop,
     'clustering': study_clustering,
     'tables': study_tables}[a.study](a)


if __name__ == '__main__':
    sys.exit(main())
