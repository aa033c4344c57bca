"""Each generated table of the benchmark pages is what its script writes from its
committed data (``benchmarks/doc_tables.py``), not a copy that can go stale."""
import importlib.util
import json
import os
import sys

import pytest

from tests.conftest import ROOT

BENCH = os.path.join(ROOT, 'benchmarks')
DOCS = os.path.join(ROOT, 'docs', 'benchmarks')
# (script, table, its data, the function that writes it, the page)
TABLES = [('stability', 'tank_noise', 'stability/tank_noise.json', 'noise_table',
           'stability.md'),
          ('stability', 'isph_tank', 'stability/isph_tank.json', 'isph_tank_table',
           'stability.md'),
          ('stability', 'clustering', 'stability/clustering.json', 'clustering_table',
           'stability.md'),
          ('stability', 'isph_drop', 'stability/isph_drop.json', 'isph_drop_table',
           'stability.md'),
          ('ratio_sweep', 'ratio_sweep', 'ratio_sweep/ratio_sweep.json', 'sweep_table',
           'ratio_sweep.md'),
          ('scaling', 'scaling', 'scaling/scaling.json', 'scaling_table', 'scaling.md'),
          ('mpi_scaling', 'mpi', 'mpi/mpi_scaling.json', 'mpi_table', 'scaling.md')]


def script(name):
    if BENCH not in sys.path:
        sys.path.insert(0, BENCH)
    spec = importlib.util.spec_from_file_location(name, os.path.join(BENCH, f'{name}.py'))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def validation_tables():
    mod = script('validation_tables')
    return mod, [(name, page, fn.__name__, kind) for name, page, fn, kind in mod.TABLES]


@pytest.mark.parametrize('table, page, fn, kind', validation_tables()[1],
                         ids=[f'{t[1]}:{t[0]}' for t in validation_tables()[1]])
def test_the_validation_table_is_the_generated_one(table, page, fn, kind):
    """The tables cut from docs/validation/validation.json and the bench.json files."""
    mod = validation_tables()[0]
    import doc_tables
    lines = getattr(mod, fn)(mod.data(kind))
    shown = doc_tables.current(os.path.join(DOCS, page), table, 'validation_tables')
    assert shown == doc_tables.block(table, 'validation_tables', lines)


def test_a_changed_run_changes_its_table():
    """The tables read the data: a run's error raised by a tenth moves its cell, and only that one."""
    mod = validation_tables()[0]
    data = mod.load_validation()
    before = mod.lid_driven_table(data)
    for r in data:
        if (r['case'], r['variant'], r['nx']) == ('cavity', 'Re 100, ISPH double', 100):
            r['result']['errors']['rms'] *= 1.1
    after = mod.lid_driven_table(data)
    assert [i for i, (a, b) in enumerate(zip(before, after)) if a != b] == [2]
    assert '**0.44 %**' in after[2]


@pytest.mark.parametrize('name, table, data, fn, page', TABLES,
                         ids=[f'{t[4]}:{t[1]}' for t in TABLES])
def test_the_table_is_the_generated_one(name, table, data, fn, page):
    mod = script(name)
    import doc_tables
    with open(os.path.join(DOCS, data)) as f:
        lines = getattr(mod, fn)(json.load(f))
    shown = doc_tables.current(os.path.join(DOCS, page), table, name)
    assert shown == doc_tables.block(table, name, lines)


def test_a_changed_number_is_seen(tmp_path):
    """The comparison can fail: one digit off in the page is a difference."""
    mod = script('scaling')
    import doc_tables
    with open(os.path.join(DOCS, 'scaling', 'scaling.json')) as f:
        data = json.load(f)
    page = tmp_path / 'scaling.md'
    page.write_text(open(os.path.join(DOCS, 'scaling.md'), encoding='utf-8').read()
                    .replace('| 2.08 |', '| 2.09 |'), encoding='utf-8')
    assert doc_tables.current(str(page), 'scaling', 'scaling') != doc_tables.block(
        'scaling', 'scaling', mod.scaling_table(data))
    doc_tables.write(str(page), 'scaling', 'scaling', mod.scaling_table(data))
    assert '| 2.08 |' in page.read_text(encoding='utf-8')
