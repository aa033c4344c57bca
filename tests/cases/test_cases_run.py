"""Every case runs a few steps on every CPU backend and writes results.json."""
import os

import numpy as np
import pytest

from mpsph.cases import case_modules, load_case
from tests.conftest import opencl_available, OPENCL_MISSING
from tests.helpers import on_openmp, run_cli

pytestmark = pytest.mark.smoke

SMALL = {'static_drop': ['--nx', '6'], 'squircle': ['--nx', '8'],
         'layered_poiseuille': ['--nx', '8'], 'hydrostatic_tank': ['--nx', '8'],
         'cavity': ['--nx', '10'], 'heated_cavity': ['--nx', '10'],
         'rising_bubble': ['--nx', '10'], 'rayleigh_taylor': ['--nx', '8'],
         'coalescing_bubbles': ['--nx', '10'], 'sessile_drop': ['--nx', '8'],
         'droplet_in_airflow': ['--nx', '6']}
KEYS = {'case', 'parameters', 'particles', 'steps', 'wall_time_s', 'backend',
        'metrics', 'reference', 'errors'}


def test_every_case_is_listed_and_has_a_small_setup():
    assert set(case_modules()) == set(SMALL)
    for name in case_modules():
        app = load_case(name)
        assert app.title and app.case_name == name


def run_small(name, tmp_path, extra=(), steps=5):
    out = tmp_path / name
    res, _ = run_cli(name, SMALL[name] + ['--max-steps', str(steps)] + list(extra), out)
    return res, out


# the scheme variants that, with every case's defaults, run every equation class the
# cases use (test_equation_coverage checks it against every option of tests/regression)
VARIANTS = [('static_drop', ['--density', 'mass']), ('heated_cavity', ['--ga', '0.2']),
            ('sessile_drop', ['--no-gas']),
            ('sessile_drop', ['--wall-color-model', 'extension']),
            ('hydrostatic_tank', ['--scheme', 'wcsph', '--outside-measured-range']),
            ('hydrostatic_tank', ['--scheme', 'isph', '--closed', '--density-ratio', '1000']),
            ('hydrostatic_tank', ['--scheme', 'isph', '--closed', '--density-ratio', '1000',
                                  '--projection', 'approximate'])]
# PySPH's mirror domain manager; ISPH's periodic ghosts (the tank's defaults)
CPU_ONLY = [('cavity', ['--walls', 'ghost']), ('static_drop', ['--scheme', 'isph'])]
CPU_ONLY_DEFAULTS = {'hydrostatic_tank'}
OPENMP_RUNS = [(n, []) for n in sorted(SMALL)] + VARIANTS + CPU_ONLY
OPENCL_RUNS = [(n, []) for n in sorted(SMALL) if n not in CPU_ONLY_DEFAULTS] + VARIANTS


@pytest.mark.parametrize('name, extra', OPENMP_RUNS)
def test_case_runs_on_openmp(name, extra, tmp_path):
    res, out = run_small(name, tmp_path, ['--openmp'] + extra)
    assert KEYS <= set(res)
    assert res['case'] == name and res['steps'] == 5 and res['backend'] == 'cython-openmp'
    assert all(np.isfinite(v) for v in res['errors'].values())
    assert any(f.endswith('.png') for f in os.listdir(out))
    if name == 'cavity':
        assert res['metrics']['ppe_iterations_mean'] >= 1


def test_cavity_ghost_walls_refuse_gpu_and_wcsph(tmp_path):
    import subprocess
    import sys
    for extra, words in ((['--opencl'], 'CPU backend'), (['--scheme', 'wcsph'], 'isph only')):
        cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'cavity', '--nx', '10', '--walls',
               'ghost', '--max-steps', '1', '-d', str(tmp_path), '-q'] + on_openmp(extra)
        proc = subprocess.run(cmd, capture_output=True, text=True)
        assert proc.returncode != 0 and words in proc.stderr, proc.stderr[-1500:]


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
@pytest.mark.parametrize('name, extra', OPENCL_RUNS)
def test_case_runs_on_opencl(name, extra, tmp_path):
    res, out = run_small(name, tmp_path, ['--opencl', '--use-double'] + extra)
    assert res['backend'] == 'opencl' and res['steps'] == 5
    assert all(np.isfinite(v) for v in res['errors'].values())


def real_sorted(pa):
    real = pa.tag == 0
    order = np.argsort(pa.gid[real])
    return {p: getattr(pa, p)[real][order] for p in ('x', 'y', 'u', 'v', 'p', 'rho')}


PARITY = [('static_drop', ['--nx', '6', '--max-steps', '50'], ('drop', 'matrix')),
          ('cavity', ['--nx', '10', '--max-steps', '20'], ('fluid',)),
          ('rising_bubble', ['--nx', '10', '--max-steps', '50'], ('bubble', 'liquid')),
          ('sessile_drop', ['--nx', '8', '--max-steps', '50'], ('liquid', 'gas')),
          ('hydrostatic_tank', ['--nx', '8', '--max-steps', '20', '--scheme', 'isph',
                                '--closed', '--density-ratio', '1000', '--projection',
                                'approximate'], ('fluid',))]


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
@pytest.mark.parametrize('case, args, names', PARITY)
def test_opencl_matches_openmp(case, args, names, tmp_path):
    """Same particles, double precision: fields agree after 50 steps (static drop, WCSPH;
    rising bubble: gravity, slip and no-slip walls, 10:1; sessile drop: wetting walls)
    and 20 steps (cavity, ISPH with both PCG solves: the iteration counts must agree
    too). Measured, relative to each field's largest value (|u| at least 1e-3): static
    drop 4.2e-13, cavity 2.7e-15, rising bubble 1.6e-12 (the bubble's u), sessile drop
    1.4e-12 (the gas's p): asserted at 5e-12."""
    assert_backends_agree(case, args, names, tmp_path)


def assert_backends_agree(case, args, names, tmp_path, tol=5e-12):
    from mpsph.postprocess import load_last
    runs = {}
    for label, extra in (('omp', ['--openmp']), ('ocl', ['--opencl', '--use-double'])):
        out = tmp_path / label
        run_cli(case, args + extra, out)
        runs[label] = load_last([str(out / f) for f in os.listdir(out)])['arrays']
    for name in names:
        a, b = real_sorted(runs['omp'][name]), real_sorted(runs['ocl'][name])
        assert a['x'].size == b['x'].size
        for prop in a:
            scale = max(np.max(np.abs(a[prop])), 1e-30)
            if prop in ('u', 'v'):
                scale = max(scale, 1e-3)
            diff = np.max(np.abs(a[prop] - b[prop])) / scale
            assert diff <= tol, (name, prop, diff)


def test_blow_up_stops_with_a_clear_message_and_keeps_output(tmp_path):
    """Density ratio 1000 with equal sound speeds is unstable (the light phase is
    1000 times softer): the run must stop with a message naming the last good file,
    not a newer-named one an earlier run left in the same directory, and draw it."""
    import subprocess
    import sys
    import time
    stale = tmp_path / 'zzz_99999.hdf5'
    stale.write_bytes(b'')
    os.utime(stale, (time.time() - 3600, time.time() - 3600))
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'static_drop', '--nx', '10',
           '--density-ratio', '1000', '--viscosity-ratio', '100', '--c-ratio', '1',
           '--outside-measured-range',
           '--t-end', '0.2', '--openmp', '-d', str(tmp_path), '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 3, proc.stderr[-2000:]
    msg = proc.stderr.strip().splitlines()[-1]
    assert 'blew up in step' in msg and 'Last good output' in msg
    last = msg.split('Last good output: ')[1]
    assert os.path.exists(last) and last != str(stale)
    from pysph.solver.utils import load
    arrays = load(last)['arrays']
    assert all(np.all(np.isfinite(pa.u)) for pa in arrays.values())
    # the figure shows that last good state
    assert (tmp_path / 'static_drop.png').exists()


def test_divergence_inside_pysph_is_reported_as_a_blow_up(tmp_path):
    """Plain mass summation at 1000:1 explodes within the first step, before any
    history check: PySPH's NNPS fails first and the case must still say why."""
    import subprocess
    import sys
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'static_drop', '--nx', '6',
           '--density', 'mass', '--density-ratio', '1000', '--viscosity-ratio', '100',
           '--c-ratio', '31.6', '--t-end', '0.01', '--outside-measured-range', '--openmp', '-d',
           str(tmp_path), '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 3, proc.stderr[-2000:]
    msg = proc.stderr.strip().splitlines()[-1]
    # the particles have left the initial box (grown by half its size each way)
    assert 'blew up' in msg and 'left the scene' in msg and 'NNPS' in msg


def test_static_drop_preset_laplace_starts_at_the_jump(tmp_path):
    from pysph.solver.utils import load
    from mpsph.cases.static_drop import laplace_jump_from_particles
    run_cli('static_drop', ['--nx', '10', '--max-steps', '1', '--preset-laplace'], tmp_path)
    files = sorted(f for f in os.listdir(tmp_path) if f.endswith('.hdf5'))
    arrays = load(str(tmp_path / files[-1]))['arrays']      # after one step
    dp = laplace_jump_from_particles(arrays['drop'], arrays['matrix'], (0.5, 0.5, 0.0), 0.25)
    assert abs(dp / 4.0 - 1.0) < 0.02, dp


def test_static_drop_carried_at_a_uniform_velocity_is_the_drop_at_rest(tmp_path):
    """Galilean invariance of the WCSPH scheme in the periodic box: carried at U = 1
    (half the capillary velocity), the drop keeps the Laplace jump and, in its own
    frame, the spurious velocity of the drop at rest (measured at R/Δx 10 to t = 0.5:
    0.2950 % and Ca 6.455e-3 both ways; here R/Δx 6, 100 steps: equal to 4e-14)."""
    import json
    hist = {}
    for U in ('0', '1'):
        run_cli('static_drop', ['--nx', '6', '--max-steps', '100', '--translate', U],
                tmp_path / U)
        with open(tmp_path / U / 'history.json') as fh:
            hist[U] = json.load(fh)['history']
    rest, moving = hist['0'][-1], hist['1'][-1]
    assert abs(moving['laplace_dp'] / rest['laplace_dp'] - 1) < 1e-9
    assert abs(moving['umax_relative'] / rest['umax'] - 1) < 1e-9


def configured_case(case, args, tmp_path):
    """The case's Application at R0/Δx = 10 with its options consumed and its scheme
    configured: no particles, no code generation."""
    from mpsph.cases import load_case
    app = load_case(case)()
    app.set_args(['--nx', '10', '-d', str(tmp_path), '-q'] + args)
    app._parse_command_line(force=True)
    app._process_command_line()
    return app


@pytest.mark.parametrize('args, columns', [(['--theta', '50'], 62), (['--theta', '90'], 50)])
def test_sessile_drop_axis_lies_between_lattice_columns(tmp_path, args, columns):
    """The box holds an even number of lattice columns (θ 50: 6.1 R0 would be 61), so
    the drop's axis lies mid-box between two of them and the box is mirror symmetric
    about it: a particle on the axis could only move along it (the run keeps the
    symmetry to round-off), and a drop spreading from the half-disc stacked that column
    into its apex (nx 20, 30°: height +3.9 %). Particles only: no code generation."""
    app = configured_case('sessile_drop', args, tmp_path)
    liquid = next(pa for pa in app.create_particles() if pa.name == 'liquid')
    dx = app.dx
    assert round(app.width / dx) == columns
    axis = liquid.x.mean()
    assert axis == pytest.approx(0.5 * app.width, abs=1e-12)
    assert np.abs(liquid.x - axis).min() == pytest.approx(0.5 * dx, rel=1e-9)
    left = np.sort(np.round((axis - liquid.x[liquid.x < axis]) / dx, 9) * 1e3 +
                   np.round(liquid.y[liquid.x < axis] / dx, 9))
    right = np.sort(np.round((liquid.x[liquid.x > axis] - axis) / dx, 9) * 1e3 +
                    np.round(liquid.y[liquid.x > axis] / dx, 9))
    assert len(left) + len(right) == liquid.get_number_of_particles()
    assert np.array_equal(left, right)


@pytest.mark.parametrize('case, args, width', [
    ('sessile_drop', [], 1.75), ('sessile_drop', ['--hdx', '1.0'], 1.5),
    ('sessile_drop', ['--wetting-width', '2.5'], 2.5), ('droplet_in_airflow', [], 2.5)])
def test_wetting_width_default_and_its_cap(tmp_path, case, args, width):
    """The sessile drop's blending width is 1.75 Δx (at R0/Δx = 20 the largest, 2.5 Δx,
    stops the 150° drop at 146.6°; docs/benchmarks/wetting.md), or the scheme's largest,
    2h − Δx/2, where that is smaller; ``--wetting-width`` decides; the air-driven droplet
    keeps the largest. Options only: no code generation."""
    app = configured_case(case, args, tmp_path)
    assert app.scheme.blending_width() / app.dx == pytest.approx(width, rel=1e-12)
    assert app.case_parameters()['wetting_width_dx'] == pytest.approx(width, rel=1e-12)
