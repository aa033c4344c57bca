"""The measured range of a case's ratios (``mpsph.measured``): a point holds where every
measured corner of its grid cell met the goals, nowhere outside the grid."""
from mpsph.measured import ratio_limit

DATA = {'s': {'ratios': [1, 10, 100], 'viscosity_ratios': [1, 10], 'resolution': 'R/Δx 10',
              'points': {'1,1': {'state': 'meets'}, '1,10': {'state': 'meets'},
                         '10,1': {'state': 'meets'},
                         '10,10': {'state': 'misses', 'why': 'Laplace error 0.03 > 0.02'},
                         '100,1': {'state': 'over budget', 'why': 'est. 900 s'}}}}


def limit(r, m):
    return ratio_limit('s', r, m, ('--density-ratio', '--viscosity-ratio'), data=DATA)


def test_a_measured_point_holds_where_it_met_the_goals():
    assert limit(1, 1) == (True, None) and limit(10, 1) == (True, None)
    holds, why = limit(10, 10)
    assert not holds and why.startswith('--density-ratio 10, --viscosity-ratio 10 is outside')
    assert 'Laplace error 0.03 > 0.02 at R/Δx 10' in why and 'measured at' not in why


def test_between_points_every_corner_must_hold():
    assert limit(5, 1) == (True, None)           # between (1, 1) and (10, 1)
    assert limit(1, 3.5) == (True, None)
    holds, why = limit(5, 5)                     # the cell's corner (10, 10) misses
    assert not holds and '(measured at --density-ratio 10, --viscosity-ratio 10)' in why
    holds, why = limit(30, 1)                    # (100, 1) over budget
    assert not holds and 'est. 900 s' in why
    holds, why = limit(100, 10)                  # on a grid point never measured
    assert not holds and why.endswith('not measured at R/Δx 10 '
                                      '(docs/benchmarks/ratio_sweep.md)')
    holds, why = limit(30, 5)                    # the cell's corner (10, 10) misses first
    assert not holds and 'Laplace error 0.03' in why


def test_outside_the_grid_nothing_was_measured():
    for r, m in ((0.5, 1), (200, 1), (1, 20), (1, 0.1)):
        holds, why = limit(r, m)
        assert not holds and 'outside the measured grid (--density-ratio 1..100, ' in why


def test_a_sweep_without_data_refuses_nothing():
    assert ratio_limit('none', 1e4, 1e4, data=DATA) == (True, None)
