"""Where each two-phase case was measured to meet its goals over its density and viscosity
ratios: ``measured_ranges.json``, written by ``benchmarks/ratio_sweep.py`` from its runs
(``docs/benchmarks/ratio_sweep.md``), read by the cases before their code generation.

For each sweep (a case, or a case with a scheme that is not its default: ``static_drop
isph``) the file holds the measured grid of density ratios × viscosity ratios and, per
point, whether the run met every goal, and if not the goal it missed. A point between the
measured ones holds only where every measured corner of its grid cell holds (the grid
points themselves are their own cell); outside the grid nothing was measured.
"""
import bisect
import json
import os

# the ratio options' help: their range is the case's measured one
MEASURED_HELP = ('; where the case was not measured to meet its goals it refuses them '
                 '(--outside-measured-range; docs/benchmarks/ratio_sweep.md).')

PATH = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'measured_ranges.json')


def load(path=PATH):
    with open(path) as f:
        return json.load(f)


def _around(grid, x):
    """The measured values bracketing ``x`` (one if ``x`` is on the grid), or None
    outside it. On the grid to a relative 1e-9 (ρ_h/ρ_l from an Atwood number: 1.8000…03)."""
    for g in grid:
        if abs(x - g) <= 1e-9 * g:
            return [g]
    i = bisect.bisect(grid, x)
    if i == 0 or i == len(grid):
        return None
    return [grid[i - 1], grid[i]]


def point_key(r, m):
    return f'{r:g},{m:g}'


def ratio_limit(sweep, r, m, names=('density ratio', 'viscosity ratio'), data=None):
    """``(holds, why)`` of density ratio ``r`` and viscosity ratio ``m`` in ``sweep``:
    ``why`` names the limit and the measurement beyond it (None where it holds, or where
    the sweep has no data: a case not swept yet is not refused)."""
    data = load() if data is None else data
    if sweep not in data:
        return True, None
    s = data[sweep]
    rs, ms = _around(s['ratios'], r), _around(s['viscosity_ratios'], m)
    rn, mn = names
    where = f"{rn} {r:g}, {mn} {m:g}"
    if rs is None or ms is None:
        lo_r, hi_r = s['ratios'][0], s['ratios'][-1]
        lo_m, hi_m = s['viscosity_ratios'][0], s['viscosity_ratios'][-1]
        return False, (f"{where} is outside the measured grid ({rn} {lo_r:g}..{hi_r:g}, "
                       f"{mn} {lo_m:g}..{hi_m:g} at {s['resolution']}, "
                       f"docs/benchmarks/ratio_sweep.md)")
    for rc in rs:
        for mc in ms:
            p = s['points'].get(point_key(rc, mc))
            if p is None or p['state'] != 'meets':
                at = ('' if (len(rs), len(ms)) == (1, 1) else
                      f" (measured at {rn} {rc:g}, {mn} {mc:g})")
                what = 'not measured' if p is None else p['why']
                return False, (f"{where} is outside the range measured to meet the case's "
                               f"goals{at}: {what} at {s['resolution']} "
                               f"(docs/benchmarks/ratio_sweep.md)")
    return True, None
