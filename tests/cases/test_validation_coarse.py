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


def test_hydrostatic_tank_at_rest_ratio_1_and_the_known_failures_at_ratio_10(tmp_path):
    """Measured (nx = 10): ratio 1 stays at rest to t = 2 (max|u| <= 5e-4 sqrt(gH));
    at ratio 10 the Θ pressure form leaves rest by t = 0.5 (0.36 sqrt(gH)); the
    density-weighted form holds (3e-3) to t ~ 0.75, then an interface instability
    grows (8.9 sqrt(gH) at t = 2). The last two are limitations this test pins down."""
    rest, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--density-ratio', '1'],
                      tmp_path / 'r1')
    assert rest['errors']['velocity'] < 2e-3 and rest['errors']['pressure_noise'] < 0.02
    theta, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--t-end', '0.5'], tmp_path / 'th')
    assert theta['parameters']['pressure'] == 'theta'
    assert theta['errors']['velocity'] > 0.1
    dw, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--pressure-form', 'density_weighted'],
                    tmp_path / 'dw')
    vel = dw['metrics']['velocity']
    t = dw['metrics']['velocity_t']
    early = max(v for v, tt in zip(vel, t) if tt <= 0.5)
    assert early < 0.02 and vel[-1] > 1.0, (early, vel[-1])
