"""The runs whose fields a change of structure must reproduce: every case with its
defaults and every variant of ``mpsph validate``'s plan, ``STEPS`` steps at the small
resolution of the smoke runs, on OpenMP (one thread: the serial Cython fields, bit for
bit) and on OpenCL in double precision.

``python -m tests.regression.record`` writes the fields (``fields/*.npz``) and the list
of runs (``manifest.json``); ``test_no_behaviour_change`` runs them again and compares.
"""
import os
import re

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
FIELDS = os.path.join(HERE, 'fields')
MANIFEST = os.path.join(HERE, 'manifest.json')
STEPS = 20
PROPS = ('x', 'y', 'z', 'u', 'v', 'w', 'p', 'rho', 'T')
BACKENDS = {'openmp': ['--openmp'], 'opencl': ['--opencl', '--use-double']}
# the cases' smoke resolution, where a variant's geometry allows it
SMALL_NX = {'static_drop': 6, 'squircle': 8, 'layered_poiseuille': 8, 'hydrostatic_tank': 8,
            'cavity': 10, 'heated_cavity': 10, 'rising_bubble': 10, 'rayleigh_taylor': 8,
            'coalescing_bubbles': 10, 'sessile_drop': 8, 'droplet_in_airflow': 6}
# CPU only: the ghost walls (PySPH's mirror domain manager), ISPH's periodic ghosts (the
# tank's periodic ISPH rows, the static drop's ISPH)
CPU_ONLY = re.compile(r'ghost walls|ISPH, periodic|^scheme isph$')


def cpu_only(case, label):
    """Whether a run is recorded on OpenMP alone: ``CPU_ONLY``'s labels and the tank's
    defaults (ISPH, periodic)."""
    return bool(CPU_ONLY.search(label)) or (case, label) == ('hydrostatic_tank', 'defaults')


def slug(case, label):
    text = re.sub(r'[^a-z0-9]+', '_', f'{case} {label}'.lower().replace('θ', 'theta')
                  .replace('√', 'sqrt'))
    return text.strip('_')


# scheme and case options outside the validation plan that select other equations
OPTIONS = {
    'static_drop': [['--density', 'continuity', '--delta', '0.1'], ['--density', 'mass'],
                    ['--curvature-smoothing', '--normal-smoothing'], ['--shift', '2'],
                    ['--pressure-form', 'density_weighted'], ['--walls'], ['--dim', '3'],
                    ['--kernel', 'QuinticSpline', '--hdx', '1.0'], ['--scheme', 'isph']],
    'squircle': [['--walls']],
    'hydrostatic_tank': [['--scheme', 'wcsph', '--closed'],
                         ['--scheme', 'wcsph', '--density', 'continuity', '--delta', '0.1'],
                         ['--scheme', 'isph', '--closed', '--density-ratio', '1000'],
                         ['--scheme', 'isph', '--closed', '--density-ratio', '1000',
                          '--projection', 'approximate']],
    'rising_bubble': [['--side-walls', 'no_slip']],
    'rayleigh_taylor': [['--re-length', 'height']],
    'sessile_drop': [['--eo', '5', '--substrate', 'no_slip'], ['--no-wall-color'],
                     ['--wall-color-model', 'extension']],
}


def runs():
    """``[(id, case, label, args)]``: each case's defaults, its validation variants, then
    the options of ``OPTIONS``."""
    from mpsph.plan import PLAN
    out = []
    for case in sorted(SMALL_NX):
        variants = [('defaults', [])] + [(label, extra) for label, extra in PLAN[case][0]
                                        if extra]
        variants += [(' '.join(o).replace('--', ''), o) for o in OPTIONS.get(case, [])]
        for label, extra in variants:
            args = ['--nx', str(SMALL_NX[case]), '--max-steps', str(STEPS)] + list(extra)
            out.append((slug(case, label), case, label, args))
    return out


def fields(out_dir):
    """``{'array/prop': values}`` of the last output in ``out_dir``: real particles in
    the order of their gid, the properties of ``PROPS`` each array has."""
    import glob
    from mpsph.postprocess import load_last
    data = load_last(glob.glob(os.path.join(out_dir, '*.hdf5')))
    res = {}
    for name, pa in data['arrays'].items():
        real = pa.tag == 0
        order = np.argsort(pa.gid[real])
        for prop in PROPS:
            if prop in pa.properties:
                res[f'{name}/{prop}'] = pa.get(prop)[real][order]
    return res


def worst_difference(a, b):
    """The largest difference of two ``fields`` relative to each field's largest value
    (velocities at least 1e-3): ``(difference, 'array/prop')``; ``inf`` where the arrays,
    properties or particle counts differ."""
    if a.keys() != b.keys():
        return float('inf'), f'fields {sorted(set(a) ^ set(b))}'
    worst = (0.0, None)
    for key, va in a.items():
        vb = b[key]
        if va.shape != vb.shape:
            return float('inf'), f'{key}: {va.shape} against {vb.shape} particles'
        if not va.size:
            continue
        scale = max(float(np.abs(va).max()), 1e-3 if key.split('/')[1] in 'uvw' else 1e-30)
        diff = float(np.abs(va - vb).max()) / scale
        if not diff <= worst[0]:
            worst = (diff, key)
    return worst


def equation_classes(case, args):
    """The names of the Equation classes a run of ``case`` with ``args`` evaluates (its
    options consumed and its scheme configured; no particles, no code generation)."""
    import tempfile
    from pysph.sph.equation import Group, MultiStageEquations
    from mpsph.cases import load_case

    def names(groups):
        if isinstance(groups, MultiStageEquations):
            return set().union(*(names(stage) for stage in groups.groups))
        out = set()
        for g in groups:
            out |= names(g.equations) if isinstance(g, Group) else {type(g).__name__}
        return out
    app = load_case(case)()
    with tempfile.TemporaryDirectory() as tmp:
        app.set_args(list(args) + ['--outside-measured-range', '-d', tmp, '-q'])
        app._parse_command_line(force=True)
        app._process_command_line()
        return names(app.create_equations())
