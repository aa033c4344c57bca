"""More scheme variants on every backend, outside CI (``pytest -m slow``): each is one
more equation set to compile (~20 s cold) for a path the CI tier already reaches."""
import numpy as np
import pytest

from tests.cases.test_cases_run import assert_backends_agree, run_small
from tests.conftest import opencl_available, OPENCL_MISSING

pytestmark = pytest.mark.slow


def test_cavity_ghost_walls_with_the_single_correction_run(tmp_path):
    res, _ = run_small('cavity', tmp_path, ['--openmp', '--walls', 'ghost', '--correction',
                                            'single'])
    assert res['steps'] == 5 and all(np.isfinite(v) for v in res['errors'].values())
    assert res['metrics']['ppe_iterations_mean'] >= 1


@pytest.mark.opencl
@pytest.mark.skipif(not opencl_available(), reason=OPENCL_MISSING)
@pytest.mark.parametrize('case, args, names', [
    ('static_drop', ['--nx', '6', '--max-steps', '50', '--curvature-smoothing'],
     ('drop', 'matrix')),
    ('sessile_drop', ['--nx', '8', '--max-steps', '50', '--no-gas'], ('liquid',))])
def test_opencl_matches_openmp_on_more_variants(case, args, names, tmp_path):
    assert_backends_agree(case, args, names, tmp_path)
