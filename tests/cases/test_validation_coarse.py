"""Short coarse validation runs with stated tolerances (tier d); full runs: `mpsph validate`."""
import pytest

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


def test_hydrostatic_tank_at_rest_and_where_the_theta_pressure_form_fails(tmp_path):
    """Measured (nx = 10, t = 2 unless said): ratio 1 stays at rest (max|u| <= 5e-4
    sqrt(gH)); at ratio 10 the density-weighted pressure with background pressure
    10 ρ1gH stays at rest (2.4e-3, pressure noise 0.65 %) while the lecture's Θ form
    leaves rest by t = 0.5 (0.36 sqrt(gH)): the failure this test pins down. (At nx = 20
    both forms reach ~0.19 sqrt(gH) by t = 2: docs/validation.)"""
    rest, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--density-ratio', '1'],
                      tmp_path / 'r1')
    assert rest['errors']['velocity'] < 2e-3 and rest['errors']['pressure_noise'] < 0.02
    dw, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--pressure-form', 'density_weighted',
                                         '--background-pressure', '10'], tmp_path / 'dw')
    assert dw['errors']['velocity'] < 1e-2 and dw['errors']['pressure_noise'] < 0.02
    assert dw['errors']['mixing'] == 0.0
    theta, _ = run_cli('hydrostatic_tank', ['--nx', '10', '--t-end', '0.5',
                                            '--background-pressure', '10'], tmp_path / 'th')
    assert theta['parameters']['pressure'] == 'theta'
    assert theta['errors']['velocity'] > 1e-2


def test_cavity_re100_within_2_percent_and_where_the_lecture_scheme_falls_short(tmp_path):
    """Re 100, 20 × 20, ISPH, double density correction, t = 10. Measured: with the
    case's Fickian shifting (A = 2) the centreline RMS error against Ghia et al. is
    1.27 % of U and the density r.m.s. stays below 1.3 %; without it (the lecture's
    scheme) 4.1 %. With the divergence-free projection alone the density drifts (r.m.s.
    4 % at t = 0.6, 16 % at 1.2, 20 % at 1.9) and the run blows up at t = 2.6: the
    lecture's reason for the second correction (shifting does not replace it: the
    single correction with shifting blows up at t = 1.9)."""
    import json
    import subprocess
    import sys
    res, hist = run_cli('cavity', ['--nx', '20'], tmp_path / 'double')
    assert res['parameters']['shift'] == 2.0
    assert res['errors']['rms'] < 0.02, res['errors']
    assert max(h['rho_rms'] for h in hist['history']) < 0.02
    lecture, _ = run_cli('cavity', ['--nx', '20', '--shift', '0'], tmp_path / 'lecture')
    assert lecture['errors']['rms'] > 2 * res['errors']['rms'], lecture['errors']
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'cavity', '--nx', '20', '--correction',
           'single', '--shift', '0', '--t-end', '10', '-d', str(tmp_path / 'single'), '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 3 and 'blew up' in proc.stderr, proc.stderr[-1500:]
    with open(tmp_path / 'single' / 'history.json') as f:
        single = json.load(f)['history']
    assert single[-1]['rho_rms'] > 0.15, single[-1]


def test_heated_cavity_ra1e5_at_40_across(tmp_path):
    """Ra 1e5, Pr 0.71, Boussinesq, 40 × 40, t = 60, the case's Fickian shifting (A = 2).
    Measured: mean Nu 4.480 (de Vahl Davis 4.519: −0.76 %), v_max 66.05 α/L (68.59:
    −3.7 %), u_max 36.10 (34.73: +3.9 %); the hot and cold walls' heat flows agree to
    0.22 %; mean density − ρ0 = −1.2e-4. Without shifting (the lecture's scheme, in
    docs/validation) the particles pair, the summation density sits +2.8 % above ρ0
    and Nu is −8.3 %, u_max −19 %. Coarse: the goals (1 %, 2 %) are for nx 80."""
    res, _ = run_cli('heated_cavity', ['--nx', '40'], tmp_path)
    e = res['errors']
    assert res['parameters']['shift'] == 2.0
    assert e['nu_avg'] < 0.02 and e['v_max'] < 0.06 and e['u_max'] < 0.06, e
    assert res['metrics']['nu_imbalance'] < 0.01
    assert abs(res['metrics']['density_excess']) < 0.005, res['metrics']


def test_heated_cavity_with_wcsph_at_20_across(tmp_path):
    """The same cavity with the Θ WCSPH scheme (c0 = 10 u_ref, 14 400 steps to t = 60),
    20 × 20: measured Nu +5.7 %, u_max −2.0 %, v_max −17 % (ISPH with shifting at this
    resolution: +2.7, +3.6, −12 %). Coarse bounds; the resolution study is in
    docs/validation."""
    res, _ = run_cli('heated_cavity', ['--scheme', 'wcsph', '--nx', '20'], tmp_path)
    e = res['errors']
    assert res['parameters']['scheme'] == 'wcsph' and res['steps'] == 14400
    assert e['nu_avg'] < 0.08 and e['u_max'] < 0.05 and e['v_max'] < 0.25, e
    assert res['metrics']['nu_imbalance'] < 0.01


def test_rising_bubble_first_rise_velocity_peak_within_3_percent_at_nx_20(tmp_path):
    """Hysing et al. (2009) case 1 at 5 particles per radius, to t = 1.5 (the peak is at
    t = 0.92), at c0 = 10 √(gH): at this resolution the default 20 √(gH) lets the lowest
    acoustic mode grow between t = 1 and 1.5 (V_c,max +9.0 %; the default is for nx >= 40,
    where it meets Hysing's goals). Measured (full stress, bulk viscosity 1, the case's
    defaults): V_c,max = 0.2417 (+0.02 %); averaged over the lowest acoustic period
    2H/c0, against the reference averaged alike, −2.2 %; full run to t = 3: y_c(3) −0.92 %. Without the
    bulk viscosity the raw peak is a crest of the acoustic ringing (+1.5 %, averaged
    −2.1 %); with the harmonic-mean term alone +4.2 % (averaged +0.8 %). The averaged
    peak is bounded at 3 %: at this resolution it is 2.1–2.2 % low with every bulk
    viscosity tried (0 to 3), so it is the flow, not the ringing."""
    res, _ = run_cli('rising_bubble', ['--nx', '20', '--t-end', '1.5', '--mach-factor', '10'],
                     tmp_path)
    assert res['parameters']['viscous_transpose']
    assert res['parameters']['bulk_viscosity'] == 1.0
    assert res['errors']['V_c_max'] < 0.02, res['errors']
    assert res['errors']['V_c_max_filtered'] < 0.03, res['errors']
    assert 0.75 < res['metrics']['t_V_c_max_filtered'] < 1.15
    assert abs(res['metrics']['area_change']) < 0.03


def test_rayleigh_taylor_linear_growth_within_20_percent_at_nx_32(tmp_path):
    """Growth rate against the exact viscous theory (n = 1.1446). Measured: −16 % at
    nx 32, −3.3 % at 64, −3.5 % at 128 (the smoothed density jump at coarse resolution)."""
    res, _ = run_cli('rayleigh_taylor', ['--linear', '--nx', '32'], tmp_path)
    assert res['errors']['growth_rate'] < 0.20, res['errors']
    assert res['metrics']['growth_rate'] < res['reference']['growth_rate']
    # the displaced-particle start is an exact sine of amplitude 0.005 W
    assert res['metrics']['amplitude'][0] == pytest.approx(0.005, rel=0.01)


def test_sessile_drop_angle_at_nx_10_from_both_sides_and_its_symmetry(tmp_path):
    """θ_D = 50°, no gravity, R0/Δx = 10, free-slip substrate, to t = 10, started from the
    half-disc (90°: the drop spreads) and from a 30° cap of the same area (it recedes,
    overshoots and comes back). Measured (the case's defaults: density-weighted pressure,
    the wall colour from the distance to the interface continued at θ_D, smoothed
    curvature and normals, the particle shift, the axis between two lattice columns, the
    normal turned over δ = 1.75 Δx; to t = 10): 50.2° from 90° (height +0.5 %), 49.0° from
    30° (+1.0 %); with δ = 2.5 Δx (stop 24) 51.3° (+1.4 %) and 50.0° (+0.1 %); to t = 20
    before the shift (stop 22) 51.5° (+1.6 %) and 49.9° (−0.1 %), with the stop-18 wall
    colour (extension) 52.0° (+2.1 %) and 49.9° (+0.0 %): where the contact line stops
    depends on the way there by a fraction of Δx per side at this resolution. Asserted:
    the goals (2°, 2 %) from 90°, 1.5° and 2 % from 30°; the symmetry to round-off (drift
    and angle difference ≤ 3e-12 measured)."""
    res, _ = run_cli('sessile_drop', ['--nx', '10', '--t-end', '10'], tmp_path / 'from90')
    m = res['metrics']
    assert res['parameters']['curvature_smoothing'] and res['parameters']['normal_smoothing']
    assert res['parameters']['pressure'] == 'density_weighted'
    assert res['parameters']['shift'] == 2.0
    assert res['parameters']['wetting_width_dx'] == 1.75
    assert abs(m['theta_fit'] - 50.0) < 2.0, m['theta_fit']
    assert res['errors']['height'] < 0.02, res['errors']
    # a symmetric start stays symmetric
    assert m['centroid_drift'] < 1e-6 and m['angle_asymmetry'] < 1e-3
    res, _ = run_cli('sessile_drop', ['--nx', '10', '--t-end', '10', '--initial-angle', '30'],
                     tmp_path / 'from30')
    m = res['metrics']
    assert abs(m['theta_fit_t'][0] - 30.0) < 2.0, m['theta_fit_t'][0]
    assert abs(m['theta_fit'] - 50.0) < 1.5, m['theta_fit']
    assert res['errors']['height'] < 0.02, res['errors']


def test_sessile_drop_without_gas_holds_90_and_50_degrees_and_jumps_off_at_150(tmp_path):
    """The gas-free drop (``--no-gas``: the free surface's CSF with its surface detection,
    the continuity density, the shift off in the wetting band, the wall's pressure term
    lifting the liquid only where its colour is, no κ where the band's tangential moment
    is below 0.1), R0/Δx = 10, to t = 20. Measured: 90° 91.8° (spread 0.9°; height
    +0.4 %, base −1.9 %), 50° 52.5° (spread 0.2°; height +1.8 %, base −3.1 %), each in
    5 340 steps of 158 particles (16 s, against 195 s for 1 250 with the gas): 90° within
    both goals, 50° 2.5° steep. Retracting to 150° the drop jumps off the wall at
    t = 1.5, stopping with the blow-up message. Asserted: the goals at 90° (2°, 2 %), what
    was measured at 50° (within 1°; height within 2 %), at rest, that a drop split in two
    is reported as broken up, and the stop at 150°."""
    import json
    import subprocess
    import sys
    for theta, expect, tol in ((90, 90.0, 2.0), (50, 52.5, 1.0)):
        res, _ = run_cli('sessile_drop', ['--nx', '10', '--theta', str(theta), '--no-gas'],
                         tmp_path / f'g{theta}')
        p, m = res['parameters'], res['metrics']
        assert not p['gas'] and p['density'] == 'continuity' and p['shift'] == 2.0
        assert res['particles'] == {'liquid': 158, 'substrate': 300 if theta == 90 else 372}
        assert abs(m['theta_fit'] - expect) < tol, (theta, m['theta_fit'])
        assert res['errors']['height'] < 0.02, res['errors']
        assert m['umax_end'] < 0.05 and m['angle_asymmetry'] < 1e-3
        assert m['pieces'] == 1 and m['largest_piece_share'] == 1.0
    # a drop split in two (its right half moved 10 Δx away in the last output) is
    # reported as broken up, not measured as a cap
    import glob
    import h5py
    import numpy as np
    from mpsph.case import ResultError
    from mpsph.cli import load_case
    out = tmp_path / 'g90'
    last = sorted(glob.glob(str(out / '*.hdf5')))[-1]
    with h5py.File(last, 'r+') as f:
        x = f['particles/liquid/arrays/x']
        xs = x[...]
        xs[xs > np.median(xs)] += 1.0
        x[...] = xs
    with pytest.raises(ResultError,
                       match=r'broke up by t = 20: 2 pieces, the largest \d+\.\d %'):
        load_case('sessile_drop')().post_process(glob.glob(str(out / '*.info'))[0])
    with open(out / 'results.json') as f:
        assert 'broke up' in json.load(f)['metrics']['failure']
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', 'sessile_drop', '--nx', '10',
           '--theta', '150', '--no-gas', '-d', str(tmp_path / 'g150'), '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True)
    assert proc.returncode == 3 and 'blew up' in proc.stderr, proc.stderr[-1500:]
    with open(tmp_path / 'g150' / 'history.json') as f:
        hist = json.load(f)
    assert 'blew up' in hist['blew_up'] and 0.5 < hist['history'][-1]['t'] < 20.0
