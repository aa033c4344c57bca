"""A change of structure changes no result: every run of ``plan.runs()`` reproduces the
recorded fields (``fields/*.npz``, written by ``python -m tests.regression.record``) to
``TOLERANCE`` of each field's largest value, on the backend it was recorded on.

OpenMP on one thread is deterministic: a rerun on one machine gives the same fields bit
for bit. Across machines of the CI kind the CPU may differ (and with it numpy's
SIMD-dispatched arithmetic in the set-up): measured, the 10:1 WCSPH tank's defaults
differ by 1.3e-12 of ``light/u`` after 20 steps, at the recorded commit too; hence
``TOLERANCE``, which is far below any change of a formulation. On
OpenCL the order of the particles within a cell is not: PySPH's Z-order GPU neighbour
search counts them with ``atomic_inc`` (``pysph/base/z_order_gpu_nnps_kernels.py``,
``count_cells``), so the neighbour sums may add up in another order from run to run.
Measured over the 77 OpenCL records run again: 0 in 76, 1.04e-11 in one (the static
drop at 1000:1, ``matrix/u``, where three further reruns agreed with each other to 0);
hence ``OPENCL_TOLERANCE``.

Each case's defaults on OpenMP are smoke tests; the variants and OpenCL are slow. A
change that is meant to change results records the runs again and says so."""
import json
import os

import numpy as np
import pytest

from tests.conftest import opencl_available, OPENCL_MISSING
from tests.regression.plan import (BACKENDS, FIELDS, MANIFEST, SMALL_NX, STEPS, fields,
                                   runs, worst_difference)
from tests.regression.record import run

TOLERANCE = 1e-10
OPENCL_TOLERANCE = 1e-10


def recorded():
    with open(MANIFEST) as f:
        return json.load(f)


def params():
    out = []
    for m in recorded()['runs']:
        for backend in m['backends']:
            marks = []
            if not (backend == 'openmp' and m['label'] == 'defaults'):
                marks.append(pytest.mark.slow)
            if backend == 'opencl':
                marks += [pytest.mark.opencl, pytest.mark.skipif(
                    not opencl_available(), reason=OPENCL_MISSING)]
            out.append(pytest.param(m, backend, marks=marks or [pytest.mark.smoke],
                                    id=f"{m['id']}.{backend}"))
    return out


def test_the_record_covers_every_run_of_the_plan():
    """Every case with its defaults and every variant of the plan has a record, on both
    backends (the ghost walls on OpenMP alone), of ``STEPS`` steps with the plan's
    arguments."""
    rec = recorded()
    assert rec['steps'] == STEPS
    have = {m['id']: m for m in rec['runs']}
    plan = runs()
    assert {case for _, case, _, _ in plan} == set(SMALL_NX)
    for rid, case, label, args in plan:
        assert rid in have, f'{rid} has no record'
        assert have[rid]['args'] == args and have[rid]['case'] == case
        assert 'openmp' in have[rid]['backends'], rid
        for backend in have[rid]['backends']:
            assert backend in BACKENDS
            assert os.path.exists(os.path.join(FIELDS, f'{rid}.{backend}.npz'))


def test_worst_difference_sees_a_change_in_any_field():
    a = {'fluid/x': np.array([1.0, 2.0]), 'fluid/u': np.array([0.0, 0.0])}
    assert worst_difference(a, {k: v.copy() for k, v in a.items()}) == (0.0, None)
    b = {k: v.copy() for k, v in a.items()}
    b['fluid/x'][1] *= 1 + 1e-11
    diff, key = worst_difference(a, b)
    assert key == 'fluid/x' and diff == pytest.approx(1e-11, rel=1e-3)
    b['fluid/u'][0] = 2e-15          # velocities scaled by at least 1e-3
    assert worst_difference(a, b)[1] == 'fluid/x'
    assert worst_difference(a, {'fluid/x': a['fluid/x']})[0] == float('inf')
    assert worst_difference(a, {**a, 'fluid/x': a['fluid/x'][:1]})[0] == float('inf')


@pytest.mark.parametrize('entry, backend', params())
def test_fields_as_recorded(entry, backend, tmp_path):
    failed = run(entry['case'], entry['args'] + BACKENDS[backend], str(tmp_path))
    assert not failed, failed
    with np.load(os.path.join(FIELDS, f"{entry['id']}.{backend}.npz")) as f:
        before = dict(f)
    diff, key = worst_difference(before, fields(str(tmp_path)))
    bound = OPENCL_TOLERANCE if backend == 'opencl' else TOLERANCE
    report = os.environ.get('MPSPH_REGRESSION_REPORT')
    if report:                  # one line per run: what the closing notes quote
        with open(report, 'a') as f:
            f.write(json.dumps({'id': entry['id'], 'backend': backend, 'difference': diff,
                                'field': key}) + '\n')
    assert diff <= bound, f'{key} differs by {diff:.3g} of its largest value'
