"""Record the fields of ``plan.runs()`` on every backend (before a change that must not
change behaviour): ``python -m tests.regression.record [--backends openmp opencl]
[--jobs 2] [--only ID ...]``. Writes ``fields/ID.BACKEND.npz`` and ``manifest.json``."""
import argparse
import concurrent.futures
import json
import os
import sys
import tempfile

import numpy as np

from tests.regression.plan import (BACKENDS, FIELDS, MANIFEST, STEPS, cpu_only, fields,
                                   runs)


def run(case, args, out):
    """``mpsph run`` in a fresh process (one OpenMP thread); '' or the failure's line.
    With ``--outside-measured-range``: the record is of fields, whatever a case's goals."""
    import subprocess
    cmd = [sys.executable, '-m', 'mpsph.cli', 'run', case] + args + [
        '--outside-measured-range', '-d', out, '-q']
    proc = subprocess.run(cmd, capture_output=True, text=True,
                          env=dict(os.environ, OMP_NUM_THREADS='1'))
    if proc.returncode not in (0, 4):      # 4: a finished run whose state is no case's
        return (proc.stderr.strip().splitlines() or ['failed'])[-1]
    return ''


def record_one(rid, case, label, args, backend, tmp):
    out = os.path.join(tmp, f'{rid}.{backend}')
    failed = run(case, args + BACKENDS[backend], out)
    if failed:
        return rid, backend, failed
    np.savez_compressed(os.path.join(FIELDS, f'{rid}.{backend}.npz'), **fields(out))
    return rid, backend, ''


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--backends', nargs='*', default=list(BACKENDS), choices=list(BACKENDS))
    ap.add_argument('--jobs', type=int, default=os.cpu_count())
    ap.add_argument('--only', nargs='*', default=None, help='Run ids (default: all).')
    a = ap.parse_args(argv)
    os.makedirs(FIELDS, exist_ok=True)
    plan = [r for r in runs() if a.only is None or r[0] in a.only]
    manifest = {}
    if os.path.exists(MANIFEST):
        with open(MANIFEST) as f:
            manifest = {m['id']: m for m in json.load(f)['runs']}
    jobs = [(rid, case, label, args, b) for rid, case, label, args in plan
            for b in a.backends if not (b != 'openmp' and cpu_only(case, label))]
    with tempfile.TemporaryDirectory() as tmp, \
            concurrent.futures.ProcessPoolExecutor(a.jobs) as pool:
        futures = [pool.submit(record_one, *job, tmp) for job in jobs]
        for fut in concurrent.futures.as_completed(futures):
            rid, backend, failed = fut.result()
            entry = next(r for r in plan if r[0] == rid)
            m = manifest.setdefault(rid, {'id': rid, 'case': entry[1], 'label': entry[2],
                                          'args': entry[3], 'backends': []})
            m['args'] = entry[3]
            if failed:
                print(f'{rid} [{backend}]: {failed}', flush=True)
                m['backends'] = [b for b in m['backends'] if b != backend]
            else:
                print(f'{rid} [{backend}]: recorded', flush=True)
                m['backends'] = sorted(set(m['backends']) | {backend})
    with open(MANIFEST, 'w') as f:
        json.dump({'steps': STEPS, 'runs': [manifest[k] for k in sorted(manifest)]}, f,
                  indent=1, ensure_ascii=False)
    return 0


if __name__ == '__main__':
    sys.exit(main())
