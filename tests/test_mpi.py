"""2 MPI ranks (PySPH's Zoltan parallel manager) against the serial run.

Needs the MPI extra (``.ci/install_mpi``: OpenMPI, Zoltan, mpi4py, pyzoltan and
PySPH rebuilt with its parallel module); skipped without it. CI installs it.
"""
import glob
import json
import os
import shutil
import subprocess
import sys

import numpy as np
import pytest

from mpsph.postprocess import load_last, output_steps


def _have_parallel():
    if shutil.which('mpirun') is None:
        return False
    try:
        import pysph.parallel.parallel_manager  # noqa: F401
        import mpi4py  # noqa: F401
    except ImportError:
        return False
    return True


pytestmark = [pytest.mark.mpi, pytest.mark.smoke,
              pytest.mark.skipif(not _have_parallel(),
                                 reason='no MPI-enabled PySPH (run .ci/install_mpi)')]

MPIRUN = ['mpirun', '-n', '2', '--oversubscribe'] + (
    ['--allow-run-as-root'] if hasattr(os, 'geteuid') and os.geteuid() == 0 else [])


def run(case, args, out, ranks=1):
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', case] + args + ['-d', str(out), '-q']
    env = dict(os.environ, OMP_NUM_THREADS='1')
    proc = subprocess.run((MPIRUN if ranks == 2 else []) + cmd, capture_output=True,
                          text=True, env=env, timeout=600)
    return proc


def fields(out):
    """{array: {prop: values sorted by gid}} of the last step (ranks merged)."""
    data = load_last(glob.glob(os.path.join(str(out), '*.hdf5')))
    res = {}
    for name, pa in data['arrays'].items():
        real = pa.tag == 0
        order = np.argsort(pa.gid[real])
        res[name] = {p: pa.get(p)[real][order] for p in
                     ('gid', 'x', 'y', 'u', 'v', 'p', 'rho') if p in pa.properties}
    return res


def assert_same(a, b, tol=1e-8):
    assert a.keys() == b.keys()
    for name in a:
        assert np.array_equal(a[name]['gid'], b[name]['gid']), name
        for prop, va in a[name].items():
            scale = max(np.abs(va).max(), 1e-300)
            err = np.abs(va - b[name][prop]).max() / scale
            assert err <= tol, f'{name}.{prop}: {err:.3g}'


@pytest.mark.parametrize('case,args', [
    ('static_drop', ['--walls', '--nx', '6', '--max-steps', '20']),
    ('squircle', ['--walls', '--nx', '8', '--max-steps', '20']),
    ('hydrostatic_tank', ['--scheme', 'wcsph', '--closed', '--nx', '10', '--density-ratio', '1',
                          '--max-steps', '20']),
])
def test_two_ranks_match_serial(tmp_path, case, args):
    serial = run(case, args, tmp_path / 's')
    assert serial.returncode == 0, serial.stderr[-2000:]
    par = run(case, args + ['--parallel-output-mode', 'distributed'], tmp_path / 'p', ranks=2)
    assert par.returncode == 0, par.stderr[-2000:]
    # distributed output: one file per rank, each with part of the particles
    last = output_steps(glob.glob(str(tmp_path / 'p' / '*.hdf5')))
    files = last[max(last)]
    assert len(files) == 2
    from pysph.solver.utils import load
    for f in files:
        assert sum(int((pa.tag == 0).sum()) for pa in load(f)['arrays'].values()) > 0
    assert_same(fields(tmp_path / 's'), fields(tmp_path / 'p'))
    rs, rp = (json.load(open(tmp_path / d / 'results.json')) for d in 'sp')
    assert rp['ranks'] == 2 and rs['ranks'] == 1
    for key in ('case', 'parameters', 'particles', 'steps'):
        assert rs[key] == rp[key], key
    for key, v in rs['errors'].items():
        assert rp['errors'][key] == pytest.approx(v, rel=1e-8, abs=1e-12), key


@pytest.mark.parametrize('case,fix,extra', [('static_drop', '--walls', []),
                                            ('hydrostatic_tank', '--closed',
                                             ['--scheme', 'wcsph', '--density-ratio', '1']),
                                            ('layered_poiseuille', 'serially', [])])
def test_periodic_case_on_two_ranks_says_why(tmp_path, case, fix, extra):
    proc = run(case, ['--nx', '6', '--max-steps', '2'] + extra, tmp_path, ranks=2)
    assert proc.returncode != 0
    assert 'makes no periodic ghosts' in proc.stderr and fix in proc.stderr


def test_mpi_scaling_script_runs(tmp_path):
    script = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                          'benchmarks', 'mpi_scaling.py')
    proc = subprocess.run([sys.executable, script, '--nx', '6', '--steps', '2',
                           '--out', str(tmp_path)], capture_output=True, text=True,
                          env=dict(os.environ, OMP_NUM_THREADS='1'), timeout=600)
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = json.load(open(tmp_path / 'mpi_scaling.json'))['rows']
    assert [r['ranks'] for r in rows] == [1, 2]
    assert rows[1]['particles'] == rows[0]['particles']
    assert all(n > 0 for n in rows[1]['remote_particles_per_rank'])


@pytest.mark.parametrize('case,args', [('cavity', ['--nx', '10']),
                                       ('heated_cavity', ['--nx', '10'])])
def test_isph_case_on_two_ranks_says_why(tmp_path, case, args):
    proc = run(case, args + ['--max-steps', '2'], tmp_path, ranks=2)
    assert proc.returncode != 0
    assert 'runs serially or on a GPU' in proc.stderr, proc.stderr[-1500:]
