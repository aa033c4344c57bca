"""Benchmark scripts at the size their committed results have (outside CI: ``-m slow``)."""
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import ROOT, opencl_available, OPENCL_MISSING

pytestmark = pytest.mark.slow


def test_rayleigh_taylor_against_pysph_to_t_1(tmp_path):
    """PySPH's transport-velocity scheme and mpsph on the same 50 × 100 Rayleigh–Taylor
    scene to t = 1 (~11 min). Measured (docs/benchmarks/rayleigh_taylor): spike tips
    0.751 / 0.802, bubble tips 1.201 / 1.206 from 0.85 / 1.15 at t = 0."""
    script = os.path.join(ROOT, 'benchmarks', 'rayleigh_taylor_pysph.py')
    proc = subprocess.run([sys.executable, script, '--t-end', '1.0', '--out', str(tmp_path)],
                          capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    res = json.load(open(tmp_path / 'rayleigh_taylor_pysph.json'))
    for name in ('pysph_tvf', 'mpsph'):
        assert res[name]['t'] == pytest.approx(1.0)
        # both tips have left the initial sine (0.85, 1.15) by most of the measured way
        assert res[name]['spike_tip'] < 0.82 and res[name]['bubble_tip'] > 1.19, res[name]
    tvf, ours = res['pysph_tvf'], res['mpsph']
    assert abs(tvf['bubble_tip'] - ours['bubble_tip']) < 0.015
    assert abs(tvf['spike_tip'] - ours['spike_tip']) < 0.1
    assert (tmp_path / 'rayleigh_taylor_pysph.png').exists()


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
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
    for name, s in summary.items():
        # the summary's end value is the long run's last density r.m.s.
        with open(tmp_path / 'w' / (name.replace(' ', '_') + '_long') / 'history.json') as f:
            hist = json.load(f)['history']
        assert s['rho_rms_end'] == hist[-1]['rho_rms'] and s['t_end_reached'] == hist[-1]['t']
        assert s['rms_mean'] <= s['rms_max'] < 0.1 and s['mean_deviation_max'] < 0.1, (name, s)
    assert (tmp_path / 'o' / 'density_maps.png').exists()
    assert (tmp_path / 'o' / 'rho_rms_history.png').exists()
