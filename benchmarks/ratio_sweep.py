"""Every two-phase case over its density and viscosity ratios, against its own goal.

Each case runs at a coarse resolution over density ratio {1, 10, 100, 1000} × viscosity
ratio {1, 10, 100, 1000} (the case's own options; heavy or liquid phase first), and every
point is classified by numbers:

* ``meets``: the run finished and every goal of the case holds (``GOALS`` below: the
  case's reference where it has one, its coarse test's tolerance);
* ``misses``: it finished and a goal fails (the failing goal is recorded);
* ``unstable``: mpsph's blow-up guard stopped it (exit code 3) or PySPH crashed;
* ``refused``: the case refused the options up front even with
  ``--outside-measured-range`` (``mpsph: error``: the message is recorded);
* ``over budget``: a probe of its first 200 steps estimates more than ``--budget``
  seconds to its end (its stepping time × t_end over the time it reached; the explicit
  step shrinks with the light phase's sound speed and the larger kinematic viscosity).

Every point runs with ``--outside-measured-range``; beside its state each row records
whether the case refuses it without (``refused``: its measured limits,
``MpsphCase.measured_limits``), so the data show each limit to be where the case stops
meeting its goals: a case's documented range is where it meets them, the rest refused
(``tests/benchmarks/test_ratio_sweep.py``).

Usage::

    python benchmarks/ratio_sweep.py run [--cases ...] [--resume] [--budget 300] [--jobs 2]
    python benchmarks/ratio_sweep.py limits      # mark the refusals again (no run)
    python benchmarks/ratio_sweep.py tables      # the page's table and chart from the JSON
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import doc_tables  # noqa: E402

RATIOS = [1, 10, 100, 1000]
VISCOSITY_RATIOS = [1, 10, 100, 1000]
PAGE = os.path.join(doc_tables.DOCS, 'ratio_sweep.md')
FOLDER = 'ratio_sweep'


def layered_options(r, m):
    # the lower layer (ρ1 = μ1 = 1) is the heavy, more viscous one
    return ['--rho2', f'{1 / r:g}', '--mu2', f'{1 / m:g}']


def ratio_options(r, m):
    return ['--density-ratio', f'{r:g}', '--viscosity-ratio', f'{m:g}']


def drop_options(r, m):
    # WCSPH: the light phase at equal stiffness ρ0c0² (c0 √ratio)
    return ratio_options(r, m) + ['--c-ratio', repr(math.sqrt(r))]


def rt_options(r, m):
    # the case's own parameters: Atwood number and kinematic viscosity ratio ν_h/ν_l
    return ['--atwood', repr((r - 1) / (r + 1)), '--viscosity-ratio', f'{m:g}']


def area_drift(res, hist):
    """|area at the end / area at the start − 1| of the c = 0.5 contour(s) (at the start
    itself a few % off πr² at d/Δx 5 to 10: the lattice's share, not the run's)."""
    return abs(hist[-1]['area'] / hist[0]['area'] - 1.0)


def umax_over_rise(res, hist):
    """max particle speed over the run / the largest |V_c| of the bubble(s)."""
    vc = np.abs(np.asarray(res['metrics'].get('V_c') or [0.0], float))
    umax = max(h['umax'] for h in hist)
    return umax / vc.max() if vc.max() > 0 else math.inf


# case: (label, base options, options of (ratio, μ ratio), goals), a goal being
# (name, value of (results, history), bound, applies to (ratio, μ ratio) or None: always)
CASES = {
    'layered_poiseuille': (
        'layered channel, profile against the exact one', ['--nx', '20'], layered_options,
        [('L∞ error / u_max', lambda res, h: res['errors']['linf'], 0.03, None)]),
    'hydrostatic_tank wcsph': (
        'tank at rest, WCSPH (Θ form)', ['--nx', '10', '--t-end', '5', '--scheme', 'wcsph'],
        ratio_options,
        [('max|u|/√(gH) after t = 2', lambda res, h: res['metrics']['velocity_after_t2'],
          1e-3, None),
         ('pressure noise', lambda res, h: res['errors']['pressure_noise'], 0.01, None),
         ('mixing', lambda res, h: res['errors']['mixing'], 0.0, None)]),
    'hydrostatic_tank': (
        'tank at rest, ISPH (exact projection)',
        ['--nx', '10', '--t-end', '5', '--scheme', 'isph'], ratio_options,
        [('max|u|/√(gH) after t = 2', lambda res, h: res['metrics']['velocity_after_t2'],
          1e-3, None),
         ('pressure noise', lambda res, h: res['errors']['pressure_noise'], 0.01, None),
         ('mixing', lambda res, h: res['errors']['mixing'], 0.0, None)]),
    'static_drop': (
        'static drop, WCSPH, Laplace jump', ['--nx', '10', '--t-end', '0.5'], drop_options,
        [('Laplace error', lambda res, h: res['errors']['laplace_dp'], 0.01,
          lambda r, m: r == 1),
         ('Laplace error', lambda res, h: res['errors']['laplace_dp'], 0.02,
          lambda r, m: r > 1)]),
    'static_drop isph': (
        'static drop, ISPH, Laplace jump', ['--nx', '10', '--t-end', '0.5', '--scheme', 'isph'],
        ratio_options,
        [('Laplace error', lambda res, h: res['errors']['laplace_dp'], 0.01,
          lambda r, m: r == 1),
         ('Laplace error', lambda res, h: res['errors']['laplace_dp'], 0.02,
          lambda r, m: r > 1)]),
    'rayleigh_taylor': (
        'Rayleigh–Taylor, linear growth rate (ratio: (1+A)/(1−A), μ: ν_h/ν_l)',
        ['--linear', '--nx', '32'], rt_options,
        [('growth-rate error', lambda res, h: res['errors']['growth_rate'], 0.20, None)]),
    'sessile_drop': (
        'sessile drop, 50°, shape at t = 10', ['--nx', '10', '--t-end', '10'], ratio_options,
        [('|θ − θ_D| (°)', lambda res, h: abs(res['metrics']['theta_fit'] - 50.0), 2.0, None),
         ('height error', lambda res, h: res['errors']['height'], 0.02, None)]),
    'rising_bubble': (
        'rising bubble (Hysing 1 Eo, Re), to t = 1.5',
        ['--nx', '20', '--t-end', '1.5', '--mach-factor', '10'], ratio_options,
        [('V_c,max error (Hysing 1)', lambda res, h: res['errors']['V_c_max_filtered'], 0.03,
          lambda r, m: (r, m) == (10, 10)),
         ('area drift', area_drift, 0.03, None)]),
    'coalescing_bubbles': (
        'coalescing bubbles (Eo 16, Mo 2e-4), to t = 3', ['--nx', '20'], ratio_options,
        [('area drift', area_drift, 0.03, None)]),
}
# measured and shown beside a point's state, not a goal of the case's: the light phase's
# particle speeds against the flow's (issue's 'light phase' goal: a few times at most)
LIGHT_PHASE = ('max|u| / max V_c', umax_over_rise, 5.0, lambda r, m: r > 1)
REPORTED = {'rising_bubble': [LIGHT_PHASE], 'coalescing_bubbles': [LIGHT_PHASE]}


# the resolution each sweep ran at, as the refusals name it
RESOLUTION = {'layered_poiseuille': 'H/Δx 20', 'hydrostatic_tank wcsph': 'H/Δx 10',
              'hydrostatic_tank': 'H/Δx 10', 'static_drop': 'R/Δx 10',
              'static_drop isph': 'R/Δx 10', 'rayleigh_taylor': 'W/Δx 32',
              'sessile_drop': 'R0/Δx 10', 'rising_bubble': 'd/Δx 10',
              'coalescing_bubbles': 'd/Δx 5'}
# a sweep's own grid where the common one does not apply: Rayleigh–Taylor needs A > 0
# (ratio 1.8: its default A = 0.286) and takes A ≤ 0.99 and ν_h/ν_l ≤ 100
GRID = {'rayleigh_taylor': ([1.8, 10, 100], [1, 10, 100])}


def grid(key):
    return GRID.get(key, (RATIOS, VISCOSITY_RATIOS))


def case_name(key):
    """The case a sweep runs: a sweep is named after its case, and after the scheme where
    that is not the case's default (``static_drop isph``)."""
    return key.split()[0]


PROBE_STEPS = 200
OVERRIDE = '--outside-measured-range'


def estimated_wall(out, args):
    """Seconds to t_end from a probe of ``PROBE_STEPS`` steps: its stepping time × t_end
    over the time it reached (its mean step size held)."""
    with open(os.path.join(out, 'results.json')) as f:
        res = json.load(f)
    with open(os.path.join(out, 'history.json')) as f:
        t = json.load(f)['history'][-1]['t']
    t_end = res['parameters'].get('t_end') or float(args[args.index('--t-end') + 1])
    return res['wall_time_s'] * t_end / t


def run_point(key, r, m, budget, tmp):
    """One run: its row (state, the goals' values, cost). A probe of ``PROBE_STEPS``
    steps first: a run estimated beyond ``budget`` is not started."""
    label, base, opts, goals = CASES[key]
    args = base + opts(r, m)
    out = os.path.join(tmp, f"{key.replace(' ', '_')}_{r}_{m}")
    case = [sys.executable, '-m', 'mpsph.cli', 'run', case_name(key)] + args
    row = dict(case=key, density_ratio=r, viscosity_ratio=m, args=args)
    # outside the range the case was measured to hold in: measured all the same
    case.append(OVERRIDE)
    probe = ['--max-steps', str(PROBE_STEPS), '-d', out + '_probe', '-q']
    proc = subprocess.run(case + probe, capture_output=True, text=True)
    last = (proc.stderr.strip().splitlines() or ['failed'])[-1]
    if proc.returncode == 2 and last.startswith('mpsph: error'):
        return dict(row, state='refused', why=last)
    if proc.returncode == 3:                 # blew up within the probe
        return dict(row, state='unstable', why=last[:300])
    if proc.returncode == 0:
        row['estimated_s'] = round(estimated_wall(out + '_probe', args), 1)
        if row['estimated_s'] > budget:
            return dict(row, state='over budget')
    t0 = time.perf_counter()
    try:
        proc = subprocess.run(case + ['-d', out, '-q'], capture_output=True, text=True,
                              timeout=2 * budget)
    except subprocess.TimeoutExpired:
        return dict(row, state='over budget', wall_s=2 * budget)
    row['wall_s'] = round(time.perf_counter() - t0, 1)
    last = (proc.stderr.strip().splitlines() or ['failed'])[-1]
    if proc.returncode != 0:
        why = last if proc.returncode == 3 else f'exit code {proc.returncode}: {last}'
        return dict(row, state='unstable', why=why[:300])
    with open(os.path.join(out, 'results.json')) as f:
        res = json.load(f)
    with open(os.path.join(out, 'history.json')) as f:
        hist = json.load(f)['history']
    values = {}
    for name, value, bound, applies in goals + REPORTED.get(key, []):
        if applies is None or applies(r, m):
            try:
                values[name] = float(value(res, hist))
            except (KeyError, TypeError, ValueError, IndexError, ArithmeticError):
                values[name] = math.nan         # not measured: the goal fails
    row.update(values=values, steps=res.get('steps'), particles=res.get('particles'))
    return classify(row)


def classify(row):
    """A finished run's state from its goals' values ('meets' or 'misses', and why): the
    goals of ``CASES`` as they are now, so that a goal's bound moves no run."""
    if 'values' not in row:
        return row
    failed = []
    for name, value, bound, applies in CASES[row['case']][3]:
        if applies is not None and not applies(row['density_ratio'], row['viscosity_ratio']):
            continue
        v = row['values'].get(name, math.nan)
        if not v <= bound:
            failed.append(f'{name} {v:.3g} > {bound:g}')
    row.pop('why', None)
    if failed:
        return dict(row, state='misses', why='; '.join(failed))
    return dict(row, state='meets')


def refusal(key, args, tmp):
    """The case's own refusal of ``args`` without ``--outside-measured-range`` (its
    ``mpsph: error`` line), or None where its options pass: PySPH's command-line
    processing alone, in this process (the case consumes its options and checks its
    measured limits there; no particles, no code generation)."""
    from mpsph.cases import load_case
    from mpsph.checks import ParameterError
    from mpsph.cli import error_line
    app = load_case(case_name(key))()
    app.set_args(list(args) + ['-d', tmp, '-q'])
    try:
        app._parse_command_line(force=True)
        app._process_command_line()
    except ParameterError as exc:
        return error_line(exc)
    return None


RANGES = os.path.join(os.path.dirname(os.path.dirname(doc_tables.DOCS)), 'mpsph',
                      'measured_ranges.json')     # this checkout's (mpsph.measured.PATH)


def point_why(row, budget):
    """What a point that does not meet its goals measured, as a refusal says it."""
    if row['state'] == 'over budget':
        return (f"est. {row['estimated_s']:.0f} s to its end on one core (the sweep's "
                f"budget {budget:.0f} s)" if 'estimated_s' in row else
                f"not finished in {row.get('wall_s', budget):.0f} s")
    if row['state'] == 'unstable':
        return row['why'].split('. Last good output')[0].replace('mpsph: ', '')
    return row['why']


def measured_ranges(rows, budget):
    """``{sweep: {ratios, viscosity_ratios, resolution, points}}`` for
    ``mpsph/measured_ranges.json`` (``mpsph.measured``)."""
    from mpsph.measured import point_key
    out = {}
    for k in CASES:
        rs, ms = grid(k)
        points = {}
        for row in rows:
            if row['case'] == k and row['density_ratio'] in rs and row['viscosity_ratio'] in ms:
                p = {'state': row['state']}
                if row['state'] != 'meets':
                    p['why'] = point_why(row, budget)
                points[point_key(row['density_ratio'], row['viscosity_ratio'])] = p
        if points:
            out[k] = {'ratios': rs, 'viscosity_ratios': ms, 'resolution': RESOLUTION[k],
                      'points': points}
    return out


def write_ranges(rows, budget, path=RANGES):
    with open(path, 'w') as f:
        json.dump(measured_ranges(rows, budget), f, indent=1, ensure_ascii=False)
        f.write('\n')


def mark_refusals(rows):
    """Each row classified by the goals as they are now, and each measured row's
    ``refused``: the case's refusal of it (its measured limits)."""
    rows = [classify(row) for row in rows]
    with tempfile.TemporaryDirectory() as tmp:
        for row in rows:
            row.pop('refused', None)
            if row['state'] != 'refused':
                why = refusal(row['case'], row['args'], tmp)
                if why is not None:
                    row['refused'] = why
    return rows


def data_path(out):
    return os.path.join(out, 'ratio_sweep.json')


def load(out):
    if not os.path.exists(data_path(out)):
        return []
    with open(data_path(out)) as f:
        return json.load(f)['rows']


def save(out, rows, budget):
    order = {k: i for i, k in enumerate(CASES)}
    rows = sorted(rows, key=lambda r: (order.get(r['case'], 99), r['density_ratio'],
                                       r['viscosity_ratio']))
    with open(data_path(out), 'w') as f:
        json.dump({'budget_s': budget, 'rows': rows}, f, indent=1)


def study_run(a):
    os.makedirs(a.out, exist_ok=True)
    # the other points stay: a run of some cases or ratios replaces those alone
    rows = load(a.out) if os.path.exists(data_path(a.out)) else []
    done = {(r['case'], r['density_ratio'], r['viscosity_ratio']) for r in rows} \
        if a.resume else set()
    points = [(k, r, m) for k in a.cases for r in grid(k)[0] for m in grid(k)[1]
              if (a.ratios is None or r in a.ratios) and (a.viscosity_ratios is None or
                                                          m in a.viscosity_ratios)
              and (k, r, m) not in done]
    # the cheap points first: the explicit step shrinks with the ratios
    points.sort(key=lambda p: (p[1] * p[2], list(CASES).index(p[0])))
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ThreadPoolExecutor(a.jobs) as pool:
        futures = {pool.submit(run_point, k, r, m, a.budget, tmp): (k, r, m)
                   for k, r, m in points}
        for fut in concurrent.futures.as_completed(futures):
            row = fut.result()
            rows = [r for r in rows if (r['case'], r['density_ratio'], r['viscosity_ratio'])
                    != futures[fut]] + [row]
            save(a.out, rows, a.budget)
            print(f"{row['case']:24s} ratio {row['density_ratio']:5g} "
                  f"μ {row['viscosity_ratio']:5g}"
                  f" {row['state']:11s} {row.get('wall_s', '')} s {row.get('why', '')}",
                  flush=True)
    finish(a.out, rows, a.budget)


def finish(out, rows, budget):
    """Classify the rows by the goals as they are, write the measured ranges the cases
    read (from the page's own data only), mark the rows each case refuses, draw."""
    rows = [classify(r) for r in rows]
    page = doc_tables.is_page_data(out, FOLDER)
    if page:
        write_ranges(rows, budget)
    save(out, mark_refusals(rows), budget)
    if page:
        write_page(out)


def study_limits(a):
    """The measured ranges and the rows' ``refused`` from the data as it is (no run)."""
    with open(data_path(a.out)) as f:
        budget = json.load(f)['budget_s']
    finish(a.out, load(a.out), budget)


STATES = ['meets', 'misses', 'unstable', 'refused', 'over budget']
SHORT = {'meets': '✓', 'misses': '✗', 'unstable': 'blow-up', 'refused': 'refused',
         'over budget': '> budget'}


def first_value(row):
    """The value of the first of the case's goals that applies to the row."""
    for name, *_ in CASES[row['case']][3]:
        if name in row.get('values', {}):
            return row['values'][name]
    return None


def cell(row):
    if row is None:
        return '·'
    s = SHORT[row['state']]
    if first_value(row) is not None:
        s += f' {first_value(row):.2g}'
    for name, _, bound, _ in REPORTED.get(row['case'], []):
        if name in row.get('values', {}):
            s += f" · light phase {row['values'][name]:.2g} ×"
    if row.get('refused'):
        s += ' (refused)'
    return s


def sweep_table(data):
    """One row per case and density ratio, a column per viscosity ratio: ✓ meets its goals,
    ✗ misses (the first goal's value shown), blow-up, refused, over the time budget;
    "(refused)": outside the case's measured limits, measured with the override."""
    rows = data['rows']
    by = {(r['case'], r['density_ratio'], r['viscosity_ratio']): r for r in rows}
    cases = [k for k in CASES if any(r['case'] == k for r in rows)]
    out = []
    for k in cases:
        rs, ms = grid(k)
        for i, r in enumerate(rs):
            out.append([CASES[k][0] if i == 0 else '', f'{r:g}'] +
                       [cell(by.get((k, r, m))) if m in ms else '' for m in VISCOSITY_RATIOS])
    return doc_tables.markdown(['case (first goal)', 'density ratio'] +
                               [f'μ ratio {m:g}' for m in VISCOSITY_RATIOS], out)


def chart(rows, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap
    cases = [k for k in CASES if any(r['case'] == k for r in rows)]
    cmap = ListedColormap(['#4caf50', '#fdd835', '#e53935', '#9e9e9e', '#90caf9'])
    ncol = 3
    nrow = (len(cases) + ncol - 1) // ncol
    fig, axes = plt.subplots(nrow, ncol, squeeze=False, figsize=(4.0 * ncol, 3.2 * nrow + 0.6))
    for ax in axes.flat[len(cases):]:
        ax.axis('off')
    for ax, k in zip(axes.flat, cases):
        rs, ms = grid(k)
        cells = np.full((len(rs), len(ms)), np.nan)
        for row in rows:
            if row['case'] == k and row['density_ratio'] in rs and row['viscosity_ratio'] in ms:
                i, j = rs.index(row['density_ratio']), ms.index(row['viscosity_ratio'])
                cells[i, j] = STATES.index(row['state'])
                text = '' if first_value(row) is None else f'{first_value(row):.2g}'
                text += '\nrefused' if row.get('refused') else ''
                ax.text(j, i, text.strip(), ha='center', va='center', fontsize=7)
        ax.imshow(cells, cmap=cmap, vmin=0, vmax=len(STATES) - 1, origin='lower', aspect='auto')
        ax.set_yticks(range(len(rs)), [f'{r:g}' for r in rs])
        ax.set_xticks(range(len(ms)), [f'{m:g}' for m in ms])
        ax.set_title(k, fontsize=9)
        ax.set_ylabel('density ratio', fontsize=8)
        ax.set_xlabel('viscosity ratio', fontsize=8)
    fig.suptitle('green meets its goal · yellow misses · red blow-up · '
                 'grey refused up front · '
                 'blue over the time budget (number: the first goal\'s value)', fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def write_page(out, page=PAGE):
    with open(data_path(out)) as f:
        data = json.load(f)
    rows = data['rows']
    doc_tables.write(page, 'ratio_sweep', 'ratio_sweep', sweep_table(data))
    chart(rows, os.path.join(out, 'ratio_sweep.png'))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('study', choices=['run', 'limits', 'tables'],
                    help="limits: mark the rows the cases' measured limits refuse; "
                         "tables: the page's table and chart from the JSON")
    ap.add_argument('--cases', nargs='*', default=list(CASES), choices=list(CASES))
    ap.add_argument('--ratios', type=float, nargs='*', default=None,
                    help='only these density ratios of each sweep\'s grid')
    ap.add_argument('--viscosity-ratios', type=float, nargs='*', default=None,
                    dest='viscosity_ratios', help='only these viscosity ratios')
    ap.add_argument('--budget', type=float, default=300.0,
                    help='seconds per run (estimated from a probe of its first steps)')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--resume', action='store_true',
                    help='skip the points already in the JSON (else they are run again)')
    ap.add_argument('--out', default=os.path.join(doc_tables.DOCS, FOLDER))
    a = ap.parse_args(argv)
    {'run': study_run, 'limits': study_limits,
     'tables': lambda a: write_page(a.out)}[a.study](a)


if __name__ == '__main__':
    sys.exit(main())
