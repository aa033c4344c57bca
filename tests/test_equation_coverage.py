"""The smoke runs compile every Equation class that any option of any case uses, on
OpenMP and on OpenCL: a variant that brings new equations must join them."""
import pytest

from tests.cases.test_cases_run import OPENCL_RUNS, OPENMP_RUNS, SMALL
from tests.regression.plan import cpu_only, equation_classes, runs


@pytest.fixture(scope='module')
def everything():
    """{run id: classes} of every run of the regression plan (each case's defaults, its
    validation variants and further scheme options)."""
    return {(case, label): equation_classes(case, args) for rid, case, label, args in runs()}


@pytest.mark.parametrize('backend, smoke', [('openmp', OPENMP_RUNS), ('opencl', OPENCL_RUNS)])
def test_smoke_runs_cover_every_equation_class(everything, backend, smoke):
    wanted = set().union(*(c for (case, label), c in everything.items()
                           if backend == 'openmp' or not cpu_only(case, label)))
    ran = set().union(*(equation_classes(name, SMALL[name] + extra)
                        for name, extra in smoke))
    assert ran == wanted, f'not run on {backend}: {sorted(wanted - ran)}'
