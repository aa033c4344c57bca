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


def test_hydrostatic_tank_stays_at_rest_and_the_theta_pressure_form_does_not(tmp_path):
    """Density ratio 10, nx = 10, t = 0.5. Measured: density-weighted pressure
    max|u| = 4.3e-3 sqrt(gH), pressure noise 2.4 % of ρ1gH; the lecture's Θ form
    0.36 sqrt(gH) and 55 % (its smoothed heavy-side gradient acts on light particles)."""
    args = ['--nx', '10', '--t-end', '0.5']
    ok, _ = run_cli('hydrostatic_tank', args, tmp_path / 'dw')
    assert ok['parameters']['pressure'] == 'density_weighted'
    assert ok['errors']['velocity'] < 0.02 and ok['errors']['pressure_noise'] < 0.05
    assert ok['errors']['mixing'] == 0.0
    bad, _ = run_cli('hydrostatic_tank', args + ['--pressure-form', 'theta'], tmp_path / 'th')
    assert bad['errors']['velocity'] > 0.1 and bad['errors']['pressure_noise'] > 0.2
