"""Benchmark scripts run at a tiny size (no timing is asserted)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import ROOT, opencl_available


def test_peer_comparison_runs(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'peer_comparison.py')
    proc = subprocess.run([sys.executable, script, '--steps', '2', '--repeat', '1',
                           '--schemes', 'adami', '--scenes', 'static_drop', '--accuracy',
                           '--t-scale', '0.004', '--out', str(tmp_path)],
                          capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    with open(tmp_path / 'peer_comparison_threads1.json') as f:
        rows = json.load(f)['rows']
    assert [(r['scene'], r['method']) for r in rows] == [('static_drop', 'mpsph'),
                                                         ('static_drop', 'adami')]
    for r in rows:
        assert r['ms_per_step'] > 0 and r['steps_to_t_end'] > 0
        assert set(r['errors']) >= {'laplace_dp', 'capillary_number'}
    assert (tmp_path / 'peer_comparison_threads1.png').exists()


def test_mpsph_bench_writes_table_and_chart(tmp_path):
    proc = subprocess.run([sys.executable, '-m', 'mpsph.cli', 'bench', 'static_drop',
                           '--nx', '6', '--variant', 'summation=--t-end 0.02',
                           '--variant', 'continuity=--density continuity --t-end 0.02',
                           '--error', 'laplace_dp', '--out', str(tmp_path / 'o'),
                           '--work', str(tmp_path / 'w')], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    with open(tmp_path / 'o' / 'bench.json') as f:
        rows = json.load(f)
    assert [r['variant'] for r in rows] == ['summation', 'continuity']
    assert all(r['error'] >= 0 and r['wall_time_s'] > 0 for r in rows)
    assert (tmp_path / 'o' / 'pareto.png').exists()


def test_bench_charts_a_metric_where_a_case_has_no_reference():
    from mpsph.bench import chart_value
    res = {'errors': {'laplace_dp': 0.01}, 'metrics': {'t_merge': 1.5, 'S': [1.0, 2.0]}}
    assert chart_value(res, 'laplace_dp') == 0.01
    assert chart_value(res, 't_merge') == 1.5
    assert chart_value(res, 'S') is None and chart_value(res, 'nope') is None
    assert chart_value({'errors': {}, 'metrics': {'t_merge': None}}, 't_merge') is None


def test_rayleigh_taylor_against_pysph_runs(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'rayleigh_taylor_pysph.py')
    proc = subprocess.run([sys.executable, script, '--t-end', '0.002', '--out', str(tmp_path)],
                          capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    res = json.load(open(tmp_path / 'rayleigh_taylor_pysph.json'))
    for name in ('pysph_tvf', 'mpsph'):
        # both start from the same interface: y = 1 - 0.15 sin(2 pi x)
        assert res[name]['steps'] > 0 and res[name]['wall_s'] > 0
        assert abs(res[name]['spike_tip'] - 0.85) < 0.02, res[name]
        assert abs(res[name]['bubble_tip'] - 1.15) < 0.02, res[name]
    assert (tmp_path / 'rayleigh_taylor_pysph.png').exists()


def test_pareto_front():
    from mpsph.bench import pareto
    pts = [(1.0, 0.5), (2.0, 0.1), (3.0, 0.2), (0.5, 0.9)]
    assert pareto(pts) == [0, 1, 3]


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason='no OpenCL platform (install pocl-binary-distribution)')
def test_gpu_backends_script_runs_and_agrees(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'gpu_backends.py')
    out = tmp_path / 'gpu.json'
    proc = subprocess.run([sys.executable, script, '--cases', 'static_drop', '--nx', '6',
                           '--steps', '5', '--backends', 'openmp1', 'opencl', '--out',
                           str(out)], capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = json.load(open(out))['rows']
    assert [r['backend'] for r in rows] == ['openmp1', 'opencl']
    assert rows[1]['max_rel_diff_vs_first'] < 1e-8


def test_scaling_script_runs(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'scaling.py')
    proc = subprocess.run([sys.executable, script, '--nx', '6', '8', '--steps', '2',
                           '--nx3d', '4', '--out', str(tmp_path)], capture_output=True,
                          text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    res = json.load(open(tmp_path / 'scaling.json'))
    assert [r['particles'] for r in res['rows']] == [144, 256]
    assert [r['particles'] for r in res['rows_3d']] == [16 ** 3]
    assert (tmp_path / 'scaling.png').exists()


def test_stability_map_runs_and_finds_the_mass_summation_failure(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'stability.py')
    proc = subprocess.run([sys.executable, script, 'map', '--quick', '--scenes', 'tank',
                           '--t-scale', '0.01', '--out', str(tmp_path)],
                          capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    rows = json.load(open(tmp_path / 'stability_map.json'))['rows']
    state = {(r['method'], r['density_ratio']): r['state'] for r in rows}
    assert len(state) == 6
    # ρ = Σ m_b W_ab smears 1000:1 across the interface: the light particles next to
    # it get a density far from their own and the first step explodes
    assert state[('rho', 1000)] == 'unstable'
    assert state[('theta', 1)] == 'stable'
    assert (tmp_path / 'stability_map.png').exists()


def test_nearest_distances_on_a_lattice():
    from mpsph.postprocess import nearest_distances
    from tests.helpers import lattice
    from pysph.base.utils import get_particle_array
    x, y = lattice(30, 0.1)
    half = x < 1.5
    arrays = [get_particle_array(name=n, x=x[s], y=y[s]) for n, s in (('a', half),
                                                                         ('b', ~half))]
    d = nearest_distances(arrays)
    assert d.shape == (900,) and np.allclose(d, 0.1)


def test_cavity_density_script_writes_maps(tmp_path):
    """The lecture's three incompressibility treatments and the shifted ISPH at a tiny
    size (the single correction's failure needs a longer run: that is the script's
    default, not this test)."""
    script = os.path.join(ROOT, 'benchmarks', 'cavity_density.py')
    proc = subprocess.run([sys.executable, script, '--nx', '10', '--t-end', '0.2',
                           '--t-long', '0.3', '--work', str(tmp_path / 'w'),
                           '--out', str(tmp_path / 'o')], capture_output=True, text=True,
                          cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-2000:]
    with open(tmp_path / 'o' / 'density.json') as f:
        summary = json.load(f)
    assert set(summary) == {'WCSPH', 'ISPH single', 'ISPH double', 'ISPH double + shifting'}
    for s in summary.values():
        assert s['rms_mean'] >= 0 and s['rho_rms_end'] >= 0
    assert (tmp_path / 'o' / 'density_maps.png').exists()
    assert (tmp_path / 'o' / 'rho_rms_history.png').exists()
