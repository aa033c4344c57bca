"""The validation report: rows run with a previous model of the case are marked; one
row run again replaces its old one."""
import pytest

from mpsph import validation as V


def row(variant, nx, params):
    res = {'case': 'sessile_drop', 'parameters': params, 'particles': {'liquid': 10},
           'steps': 5, 'time_per_step_s': 0.01, 'metrics': {'theta_fit_error_deg': 1.0},
           'errors': {'height': 0.01}}
    return {'case': 'sessile_drop', 'variant': variant, 'nx': nx, 'result': res}


def test_rows_of_an_older_model_are_marked(tmp_path):
    now = {'wall_color_model': 'distance', 'normal_smoothing': True, 'shift': 2.0,
           'wetting_width_dx': 1.75}
    table = [row('theta 30', 10, dict(now, theta=30)),
             row('theta 30', 20, {'theta': 30})]
    V.write_report(table, str(tmp_path))
    text = (tmp_path / 'README.md').read_text()
    lines = [ln for ln in text.splitlines() if ln.startswith('| theta 30')]
    assert lines[0].startswith('| theta 30 | 10 |')
    assert lines[1].startswith('| theta 30 † | 20 |')
    assert ('†: run with a previous model, before the current normal_smoothing = True, '
            'shift = 2.0, wall_color_model = distance, wetting_width_dx = 1.75') in text
    V.write_report(table[:1], str(tmp_path))
    assert '†' not in (tmp_path / 'README.md').read_text()
    # a parameter only some variants have is not a model change
    other = [row('theta 30', 10, dict(now, theta=30, eo=1.0)), table[0]]
    V.write_report(other, str(tmp_path))
    assert '†' not in (tmp_path / 'README.md').read_text()
    # a model choice at another value than the current default is a previous model
    V.write_report([row('theta 30', 10, dict(now, theta=30, normal_smoothing=False))],
                   str(tmp_path))
    text = (tmp_path / 'README.md').read_text()
    assert '| theta 30 † | 10 |' in text
    assert 'before the current normal_smoothing = True (' in text


def test_one_row_run_again_replaces_its_old_row_in_place(tmp_path, monkeypatch, capsys):
    """``mpsph validate --variants LABEL --nx NX`` runs that row alone: the report keeps
    every other row where it was, and the new row's order is taken against the kept
    coarser row of its variant."""
    out = tmp_path / 'report'
    out.mkdir()
    table = [row('theta 50, Eo 1', 10, {}), row('theta 50, Eo 50', 10, {}),
             row('theta 50, Eo 50', 20, {}), row('theta 90', 10, {})]
    table[1]['result']['errors']['height'] = 0.04
    V.write_report(table, str(out))
    ran = []

    def run_one(case, nx, extra, workdir, reprocess=False, run_args=()):
        ran.append((case, nx, extra + list(run_args)))
        res = row('', nx, {})['result']
        res['errors'] = {'height': 0.01}
        res['backend'] = 'cuda' if '--cuda' in run_args else 'cython'
        return res, str(tmp_path)

    monkeypatch.setattr(V, 'run_one', run_one)
    V.main(['--out', str(out), '--work', str(tmp_path / 'runs'), '--cases', 'sessile_drop',
            '--variants', 'theta 50, Eo 50', '--nx', '20'])
    assert ran == [('sessile_drop', 20, ['--eo', '50'])]
    new = V.load_table(str(out))
    assert [(r['variant'], r['nx']) for r in new] == [(r['variant'], r['nx']) for r in table]
    assert new[2]['result']['errors'] == {'height': 0.01}
    assert new[2]['order']['height'] == 2.0          # log2(0.04 / 0.01)
    assert new[0] == table[0] and new[3] == table[3]
    # a row not yet in the report goes after its case's last row; a row run on another
    # backend (--run-args) is marked with it
    V.main(['--out', str(out), '--work', str(tmp_path / 'runs'), '--cases', 'sessile_drop',
            '--variants', 'theta 90', '--nx', '40', '--run-args', '--cuda --use-double'])
    assert ran[-1] == ('sessile_drop', 40, ['--theta', '90', '--cuda', '--use-double'])
    assert [(r['variant'], r['nx']) for r in V.load_table(str(out))][-1] == ('theta 90', 40)
    text = (out / 'README.md').read_text()
    assert '| theta 90 † [cuda] | 40 |' in text and '| theta 90 † | 10 |' in text
    with pytest.raises(SystemExit):
        V.main(['--out', str(out), '--cases', 'sessile_drop', '--variants', 'theta 45'])
    assert "--variants: ['theta 45'] are not variants of" in capsys.readouterr().err
