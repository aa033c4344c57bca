"""Short coarse validation runs with stated tolerances (tier d); full runs: `mpsph validate`."""
from tests.helpers import run_cli


def test_static_drop_laplace_jump_within_5_percent_at_R_over_dx_10(tmp_path):
    res, _ = run_cli('static_drop', ['--nx', '10', '--t-end', '0.5'], tmp_path)
    assert res['errors']['laplace_dp'] < 0.05, res['errors']


def test_layered_poiseuille_within_3_percent_at_20_across(tmp_path):
    res, _ = run_cli('layered_poiseuille', ['--nx', '20'], tmp_path)
    assert res['errors']['linf'] < 0.03, res['errors']


def test_squircle_radius_within_3_percent(tmp_path):
    res, _ = run_cli('squircle', ['--nx', '16'], tmp_path)
    assert res['errors']['radius'] < 0.03, res['errors']
    assert res['errors']['S_contour'] < 0.03, res['errors']
