"""Cost per step of mpsph's squircle against PySPH's square droplet, same particles.

Both scenes: 6400 particles (80 × 80) in a periodic unit-aspect box, surface
tension, double precision, serial Cython backend (OMP_NUM_THREADS=1 unless
--threads is given). Runs are interleaved (A B A B ...) in one session and each
reports its own solve time (PySPH's info file `cpu_time`), so machine noise
affects both; the script prints the ratios. Usage::

    python benchmarks/peer_step_cost.py --steps 200 --repeat 2 [--openmp --threads 2]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

PYSPH_SCHEMES = ['adami', 'morris', 'adami_stress', 'tvf', 'shadloo']


def timed(cmd, out, env):
    subprocess.run(cmd + ['-d', out, '-q'], check=True, env=env,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    info = [f for f in os.listdir(out) if f.endswith('.info')][0]
    with open(os.path.join(out, info)) as f:
        return json.load(f)['cpu_time']


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--steps', type=int, default=200)
    ap.add_argument('--repeat', type=int, default=2)
    ap.add_argument('--threads', type=int, default=1)
    ap.add_argument('--openmp', action='store_true')
    ap.add_argument('--schemes', nargs='*', default=PYSPH_SCHEMES)
    ap.add_argument('--out', default='docs/benchmarks')
    a = ap.parse_args()
    env = dict(os.environ, OMP_NUM_THREADS=str(a.threads))
    common = ['--max-steps', str(a.steps)] + (['--openmp'] if a.openmp else [])
    # mpsph writes only the first and last step anyway (its post-processing needs them)
    runs = {'mpsph': [sys.executable, '-m', 'mpsph.cli', 'run', 'squircle', '--nx', '40']}
    for s in a.schemes:
        runs[f'pysph-{s}'] = [sys.executable, '-m', 'pysph.tools.cli', 'run',
                              'surface_tension.square_droplet', '--scheme', s,
                              '--disable-output']
    times = {k: [] for k in runs}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeat):
            for k, cmd in runs.items():
                t = timed(cmd + common, os.path.join(tmp, f'{k}_{r}'), env)
                times[k].append(t / a.steps)
                print(f'{k:22s} run {r}: {1e3 * t / a.steps:8.2f} ms/step', flush=True)
    best = {k: min(v) for k, v in times.items()}
    fastest_peer = min((v, k) for k, v in best.items() if k != 'mpsph')
    rows = {k: {'ms_per_step': 1e3 * v, 'us_per_particle_step': 1e6 * v / 6400,
                'ratio_to_mpsph': v / best['mpsph']} for k, v in best.items()}
    print(f"\nmpsph / fastest PySPH ({fastest_peer[1]}): {best['mpsph'] / fastest_peer[0]:.3f}")
    for k, r in rows.items():
        print(f"{k:22s} {r['ms_per_step']:8.2f} ms/step {r['us_per_particle_step']:6.2f} "
              f"us/particle-step  x{r['ratio_to_mpsph']:.2f} of mpsph")
    os.makedirs(a.out, exist_ok=True)
    tag = f"threads{a.threads}{'_omp' if a.openmp else ''}"
    with open(os.path.join(a.out, f'peer_step_cost_{tag}.json'), 'w') as f:
        json.dump({'steps': a.steps, 'repeat': a.repeat, 'threads': a.threads,
                   'openmp': a.openmp, 'particles': 6400, 'results': rows}, f, indent=1)


if __name__ == '__main__':
    main()
