"""Benchmark scripts run at a tiny size (no timing is asserted)."""
import json
import os
import subprocess
import sys

from tests.conftest import ROOT


def test_peer_step_cost_runs(tmp_path):
    script = os.path.join(ROOT, 'benchmarks', 'peer_step_cost.py')
    proc = subprocess.run([sys.executable, script, '--steps', '2', '--repeat', '1',
                           '--schemes', 'adami', '--out', str(tmp_path)],
                          capture_output=True, text=True, cwd=str(tmp_path))
    assert proc.returncode == 0, proc.stderr[-2000:]
    with open(tmp_path / 'peer_step_cost_threads1.json') as f:
        res = json.load(f)['results']
    assert set(res) == {'mpsph', 'pysph-adami'}
    assert all(r['ms_per_step'] > 0 for r in res.values())
