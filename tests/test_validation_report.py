"""The validation report marks rows run with a previous model of the case."""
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
