"""A case's documented range is where it was measured to meet its goals: every point of
the committed ratio sweep (``docs/benchmarks/ratio_sweep/ratio_sweep.json``) that meets
them runs, every other is refused by the case's measured limits, before the code
generation."""
import json
import os

import pytest

from tests.benchmarks.test_doc_tables import script
from tests.conftest import ROOT

DATA = os.path.join(ROOT, 'docs', 'benchmarks', 'ratio_sweep', 'ratio_sweep.json')


def rows():
    with open(DATA) as f:
        return json.load(f)['rows']


def test_the_sweep_covers_every_point_of_every_case():
    mod = script('ratio_sweep')
    have = {(r['case'], r['density_ratio'], r['viscosity_ratio']) for r in rows()}
    for key in mod.CASES:
        ratios, viscosity_ratios = mod.grid(key)
        for r in ratios:
            for m in viscosity_ratios:
                assert (key, r, m) in have, (key, r, m)


def test_the_cases_read_the_measured_ranges_of_the_sweep():
    """``mpsph/measured_ranges.json`` is what the committed sweep says."""
    mod = script('ratio_sweep')
    with open(DATA) as f:
        data = json.load(f)
    with open(os.path.join(ROOT, 'mpsph', 'measured_ranges.json')) as f:
        assert json.load(f) == mod.measured_ranges(data['rows'], data['budget_s'])


def test_each_point_is_classified_by_the_goals_as_they_are():
    mod = script('ratio_sweep')
    for row in rows():
        assert mod.classify(dict(row))['state'] == row['state'], row


@pytest.mark.parametrize('case', sorted({r['case'] for r in rows()}))
def test_a_case_refuses_exactly_the_points_where_it_misses_its_goals(case, tmp_path):
    """``refusal`` sets the case up in this process with the point's options and stops at
    the code generation: None where the case would run them."""
    mod = script('ratio_sweep')
    for row in rows():
        if row['case'] != case or row['state'] == 'refused':
            continue
        why = mod.refusal(case, row['args'], str(tmp_path))
        point = (row['density_ratio'], row['viscosity_ratio'], row['state'], row.get('why'))
        if row['state'] == 'meets':
            assert why is None, (point, why)
        else:
            assert why is not None and '--outside-measured-range' in why, point
        assert row.get('refused') == why, 'the JSON is not marked: ratio_sweep.py limits'


def test_each_sweep_is_the_one_its_case_names_and_has_data(tmp_path):
    """A sweep's runs report their own sweep (a misnamed one would refuse nothing)."""
    from tests.cases.test_cases_run import configured_case
    mod = script('ratio_sweep')
    with open(os.path.join(ROOT, 'mpsph', 'measured_ranges.json')) as f:
        ranges = json.load(f)
    for key, (label, base, options, goals) in mod.CASES.items():
        r, m = mod.grid(key)[0][0], mod.grid(key)[1][0]
        app = configured_case(mod.case_name(key), base + options(r, m) +
                              ['--outside-measured-range'], tmp_path)
        sweep, r_app, m_app, names = app.sweep_point()
        assert sweep == key and sweep in ranges, key
        assert (r_app, m_app) == (pytest.approx(r, rel=1e-12), m), key


def test_every_default_and_validation_variant_is_within_its_measured_range(tmp_path):
    """The cases' defaults and the plan's variants run without the override, but those
    that name it (the rows that show a form where it fails)."""
    from mpsph.plan import PLAN
    mod = script('ratio_sweep')
    for case, (variants, resolutions, keys) in sorted(PLAN.items()):
        for label, extra in [('defaults', [])] + list(variants):
            args = ['--nx', str(resolutions[0])] + list(extra)
            why = mod.refusal(case, [a for a in args if a != '--outside-measured-range'],
                              str(tmp_path))
            if '--outside-measured-range' in extra:
                assert why is not None, (case, label)
            else:
                assert why is None, (case, label, why)
