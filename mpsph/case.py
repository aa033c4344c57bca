"""Base class of mpsph validation cases: options, the run and its history, results.json
(the blow-up guard: :mod:`mpsph.guard`; restart: :mod:`mpsph.restart`; scene families
shared by cases: :mod:`mpsph.scenes`)."""
import json
import math
import os
import sys
import time

import numpy as np
from pysph.solver.application import Application

from mpsph.checks import ParameterError, check_range
from mpsph.guard import BlowUpError, BlowUpGuard
from mpsph.restart import Restart

__all__ = ['MpsphCase', 'BlowUpError', 'ResultError', 'backend_name', 'subplots']


class ResultError(RuntimeError):
    """The run finished but its final state is not the case's (a sessile drop that broke
    up): its errors against the reference measure nothing. results.json is written
    with the reason in ``metrics['failure']``."""


def backend_name():
    """The backend this process runs on, from compyle's configuration."""
    from compyle.config import get_config
    cfg = get_config()
    if cfg.use_cuda:
        return 'cuda'
    if cfg.use_opencl:
        return 'opencl'
    return 'cython-openmp' if cfg.use_openmp else 'cython'


def subplots(*args, **kw):
    """``matplotlib.pyplot.subplots`` on the non-interactive Agg backend."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    return plt.subplots(*args, **kw)


class MpsphCase(BlowUpGuard, Restart, Application):
    """A validation case.

    Subclasses set ``case_name``, ``title`` (``mpsph run --list`` adds the run time
    that ``mpsph validate`` measured, ``mpsph/runtimes.json``), ``nx_default``,
    ``nx_help`` and ``nx_range``, and implement ``create_scheme`` (the phases may
    wait for ``configure_scheme``, where the options are known) and
    ``create_particles``; optionally ``add_case_options`` / ``consume_case_options``
    (after ``--nx``: ``self.nx``), ``configure_scheme``, ``output_times`` (the end
    time by default) and ``evaluate(run, last)`` (``run``: the history of
    ``history.json``; ``last``: the final output), which returns ``(metrics,
    reference, errors)`` for ``results.json``. The solver is the scheme's, configured
    here unless the case configures it. The README's tank and the worked example of
    ``docs/adding_an_equation.md`` are complete cases.
    """

    case_name = None
    title = ''
    nx_default = 20
    nx_help = 'particles across the characteristic length'
    nx_range = (4, 2000)
    history_every = 10
    # whether the case's ratios are in benchmarks/ratio_sweep.py (their help says so)
    swept = False
    # scheme options the case sets where the command line leaves them unset
    # (``--[no-]OPTION`` still decides): {option: value}
    scheme_defaults = {}

    def __init__(self, fname=None, output_dir=None, domain=None):
        # outputs named after the case, however it was started (PySPH takes the
        # script's name: mpsph_*, cli_*, static_drop_*)
        super().__init__(fname or self.case_name, output_dir, domain)

    # -- options ---------------------------------------------------------
    def _setup_argparse(self):
        super()._setup_argparse()

        def error(message):
            # argparse's own errors (an unknown option, a value of the wrong type)
            # as mpsph's: one line, no usage block (``mpsph run``: exit status 2)
            raise ParameterError(message)
        self.arg_parse.error = error

    def initialize(self):
        # Reuse each step's neighbour lists in all groups (measured: -13 % time per
        # step on the 6400-particle squircle, serial); the GPU NNPS caches anyway.
        self.cache_nnps = True

    def add_user_options(self, group):
        group.add_argument('--nx', type=int, default=self.nx_default,
                           help=f'Resolution: {self.nx_help}.')
        group.add_argument('--outside-measured-range', action='store_true',
                           dest='outside_measured_range',
                           help='Run options outside the range where the case was measured '
                                'to meet its goals (docs/benchmarks/ratio_sweep.md), which '
                                'it refuses otherwise; the results record which limit.')
        group.add_argument('--history-every', type=int, default=None, dest='history_every',
                           help=f'Steps between history records (the blow-up check and '
                                f'the time series of results.json), 1..1e6 (default '
                                f'{self.history_every}).')
        self.add_case_options(group)

    def add_case_options(self, group):
        pass

    def consume_user_options(self):
        lo, hi = self.nx_range
        self.nx = int(check_range('nx', self.options.nx, lo=lo, hi=hi))
        if self.options.history_every is not None:
            self.history_every = int(check_range('history_every', self.options.history_every,
                                                 lo=1, hi=10 ** 6))
        # PySPH has let the scheme consume its own options first
        unset = {k: v for k, v in self.case_scheme_defaults().items()
                 if getattr(self.options, k, None) is None}
        if unset:
            self.scheme.configure(**unset)
        self.consume_case_options()
        self.outside_measured = [why for holds, why in self.measured_limits() if not holds]
        if self.outside_measured and not self.options.outside_measured_range:
            raise ParameterError(f'mpsph: {self.case_name}: {self.outside_measured[0]} '
                                 f'(--outside-measured-range runs it anyway)')
        for why in self.outside_measured if getattr(self, 'rank', 0) == 0 else ():
            print(f'mpsph: warning: outside the measured range: {why}', file=sys.stderr)

    def measured_limits(self):
        """``[(holds, why)]``: where the case was measured to meet its goals over its
        options; ``why`` names the option, its limit and what was measured beyond it. A
        run where one does not hold is refused before the code generation unless
        ``--outside-measured-range``. By default the ratios of ``sweep_point`` against
        ``mpsph/measured_ranges.json`` (``benchmarks/ratio_sweep.py``)."""
        point = self.sweep_point()
        if point is None:
            return []
        from mpsph.measured import ratio_limit
        return [ratio_limit(*point)]

    def sweep_point(self):
        """``(sweep, density ratio, viscosity ratio, (their names))`` of this run in the
        ratio sweep, or None (a case without ratios). A sweep is named after its case,
        and after the scheme where that is not the case's default."""
        return None

    def case_scheme_defaults(self):
        """The scheme options this run's case sets where the command line leaves them
        unset (``scheme_defaults``; a case may make them depend on its own options)."""
        return dict(self.scheme_defaults)

    def consume_case_options(self):
        pass

    def case_parameters(self):
        """Physical and numerical parameters written to results.json."""
        return {'nx': self.nx}

    # -- domain ----------------------------------------------------------
    mpi_hint = 'run it serially or on a GPU'

    def periodic_box(self):
        """``DomainManager`` keywords of a periodic case (None: no periodicity)."""
        return None

    def create_domain(self):
        box = self.periodic_box()
        if box is None:
            return None
        if self.parallel:
            raise ParameterError(
                f"mpsph: {self.case_name} is periodic, and PySPH's MPI parallel manager "
                "makes no periodic ghosts (pysph/parallel/parallel_manager.pyx): "
                f"{self.mpi_hint}")
        from mpsph.domain import domain_manager
        return domain_manager(**box)

    # -- running ---------------------------------------------------------
    def _history_arrays(self):
        return [pa for pa in self.particles if pa.name in self.scheme.fluids]

    def post_step(self, solver):
        # PySPH calls this before it increments solver.count
        step = solver.count + 1
        if step % self.history_every == 0:
            self.record_history(solver, step)
        elif self._host_arrays:
            # A diverging state can crash PySPH (NNPS overflow, segmentation fault)
            # within a few steps. On the CPU the check is cheap: 0.16 ms on the
            # 6 400-particle squircle (8 464 with ghosts), 1.3 % of its 12 ms step.
            why = self._diverged()
            if why:
                self._blow_up(solver, why)

    # -- MPI: every rank holds its own particles; these make the numbers global
    def refuse_mpi_for_isph(self):
        """ISPH's PCG iterations need the neighbours' search direction every
        iteration; PySPH's parallel manager exchanges remote particles only at the
        domain update, so an ISPH run on several ranks would solve a wrong system."""
        if self.parallel:
            raise ParameterError(
                f"mpsph: {self.case_name} with ISPH runs serially or on a GPU: PySPH's "
                "parallel manager updates remote particles only between steps, not "
                "between the pressure solver's iterations")

    def global_sum(self, values):
        """Element-wise sum of ``values`` over the MPI ranks (an array)."""
        values = np.asarray(values, dtype=float)
        return self.comm.allreduce(values) if self.parallel else values

    def global_max(self, value):
        if not self.parallel:
            return value
        from mpi4py import MPI
        return self.comm.allreduce(value, op=MPI.MAX)

    @property
    def _host_arrays(self):
        return all(pa.gpu is None for pa in self._history_arrays())

    def record_history(self, solver, step):
        why = self._diverged()
        if why:
            self._blow_up(solver, why)
        rec = {'t': float(solver.t), 'step': int(step)}
        umax = 0.0
        mom = np.zeros(3)
        mabs = 0.0
        S = 0.0
        for pa in self._history_arrays():
            if pa.gpu is not None:
                pa.gpu.pull('m')      # the rest was pulled by _diverged
            real = pa.tag == 0
            u, v, w, m = pa.u[real], pa.v[real], pa.w[real], pa.m[real]
            speed = np.sqrt(u * u + v * v + w * w)
            umax = max(umax, float(speed.max()) if speed.size else 0.0)
            mom += [np.sum(m * u), np.sum(m * v), np.sum(m * w)]
            mabs += float(np.sum(m * speed))
            if 'S' in pa.constants:
                S += float(pa.S[0])          # InterfaceLength reduces it over the ranks
        umax = self.global_max(umax)
        sums = self.global_sum(np.r_[mom, mabs])
        mom, mabs = sums[:3], float(sums[3])
        rec.update(umax=umax, momentum=mom.tolist(), momentum_abs=mabs, S=S)
        # on a GPU, x, y, z, u, v, w, tag and m are on the host now (pulled above):
        # extra_history pulls only what else it needs
        rec.update(self.extra_history(solver))
        self.history.append(rec)

    def extra_history(self, solver):
        return {}

    def particle_counts(self, solver):
        """``({array: real particles}, ghosts)`` over all ranks: PySPH's banner counts
        the arrays after the domain update, periodic ghosts included."""
        real = {pa.name: int(pa.num_real_particles) for pa in solver.particles}
        ghosts = sum(pa.get_number_of_particles() for pa in solver.particles) - sum(
            real.values())
        if getattr(self, 'num_procs', 1) > 1:
            from mpi4py import MPI
            real = {k: self.comm.allreduce(v, op=MPI.SUM) for k, v in real.items()}
            ghosts = self.comm.allreduce(ghosts, op=MPI.SUM)
        return real, ghosts

    def _log_solver_info(self, solver):
        """PySPH's set-up banner, with the real particles of every array (over all ranks)
        and the periodic ghosts and remote particles counted apart."""
        real, ghosts = self.particle_counts(solver)
        lines = [f'  {k}: {v}' for k, v in real.items()]
        lines.append(f'  Total: {sum(real.values())}' +
                     (f' (and {ghosts} periodic ghosts or remote particles)' if ghosts else ''))
        own = self._message

        def message(msg):
            if msg.lstrip('-\n').startswith('No of particles'):
                sep = '-' * 70
                msg = '\n'.join([sep, 'No of particles:'] + lines + [sep])
            own(msg)
        self._message = message
        try:
            super()._log_solver_info(solver)
        finally:
            del self._message

    def setup(self, argv=None):
        self.history = []
        self._box = None
        self._wall_before = 0.0       # a restarted run's time before its restart
        self._wall_at_output = {}
        self._t0 = time.perf_counter()
        # whole seconds: some file systems keep a file's time to the second
        self._started = math.floor(time.time())
        super().setup(argv)
        # history.json follows every output: a run stopped at any point can restart
        dump = self.solver.dump_output

        def dump_output():
            dump()
            self._wall_at_output[str(self.solver.count)] = (
                self._wall_before + time.perf_counter() - self._t0)
            self._save_history()
        self.solver.dump_output = dump_output

    def solve(self):
        t0 = self._t0 = time.perf_counter()
        try:
            super().solve()
        except BlowUpError:
            raise
        except Exception as exc:
            # A state that diverged between two history checks usually breaks
            # PySPH first (NNPS: "Number of cells is negative"): say so.
            bad = self._diverged()
            if bad is None:
                raise
            self._blow_up(self.solver, f'{bad} ({type(exc).__name__}: {exc})')
        self.wall_time = self._wall_before + time.perf_counter() - t0
        if not self.history or self.history[-1]['step'] != self.solver.count:
            self.record_history(self.solver, self.solver.count)
        self._save_history()

    def recorded_parameters(self):
        """``case_parameters()`` and, for a run outside the case's measured range, the
        limits it is outside (``outside_measured_range``)."""
        p = self.case_parameters()
        if getattr(self, 'outside_measured', None):
            p['outside_measured_range'] = self.outside_measured
        return p

    def _save_history(self):
        counts = self.global_sum([np.sum(pa.tag == 0) for pa in self.particles])
        if getattr(self, 'rank', 0) != 0:
            return
        info = {'history': self.history, 'steps': int(self.solver.count),
                'wall_time_s': getattr(self, 'wall_time', None),
                'dt': float(self.solver.dt),
                'wall_time_at_output': self._wall_at_output,
                'backend': backend_name(),
                'ranks': getattr(self, 'num_procs', 1),
                'particles': {pa.name: int(n) for pa, n in zip(self.particles, counts)},
                'parameters': self.recorded_parameters(),
                'blew_up': getattr(self, 'blew_up', None)}
        with open(os.path.join(self.output_dir, 'history.json'), 'w') as f:
            json.dump(info, f)

    # -- post-processing -------------------------------------------------
    def save_figure(self, fig):
        """Write ``fig`` as ``<case_name>.png`` in the output directory and close it."""
        import matplotlib.pyplot as plt
        fig.tight_layout()
        fig.savefig(os.path.join(self.output_dir, f'{self.case_name}.png'), dpi=100)
        plt.close(fig)

    def evaluate(self, run, last):
        """``(metrics, reference, errors)`` of the run (none by default)."""
        return {}, {}, {}

    # -- solver ----------------------------------------------------------
    def output_times(self):
        """The times the state is written at (the end time by default, which the last
        step then meets exactly; PySPH writes the last step too). ``--pfreq N`` adds
        every N-th step."""
        return [self._active_scheme().tf]

    def _active_scheme(self):
        # a SchemeChooser holds the scheme the command line chose
        return getattr(self.scheme, 'scheme', self.scheme)

    def create_solver(self):
        """The scheme's solver; configured here, with ``output_times`` and no periodic
        output, where the case has not configured it itself."""
        active = self._active_scheme()
        if active.solver is None:
            kw = {'output_at_times': self.output_times()}
            if active.pfreq is None:
                kw['pfreq'] = 10 ** 9
            active.configure_solver(**kw)
        return active.get_solver()

    def post_process(self, info_fname):
        self.read_info(info_fname)
        with open(os.path.join(self.output_dir, 'history.json')) as f:
            run = json.load(f)
        from mpsph.postprocess import load_last
        last = load_last(self.output_files)
        if last is None:
            print(f'{self.case_name}: no output files in {self.output_dir} '
                  '(--disable-output?), so no results.json: the errors need the final state.')
            return None
        # on the host whatever the run's backend: the loaded arrays are host arrays and
        # tools such as PySPH's Interpolator follow the process's configuration
        from compyle.config import use_config
        with use_config(use_double=True):
            metrics, reference, errors = self.evaluate(run, last)
        results = {
            'case': self.case_name,
            'parameters': run['parameters'],
            'particles': run['particles'],
            'steps': run['steps'],
            'wall_time_s': run['wall_time_s'],
            'time_per_step_s': (run['wall_time_s'] / max(run['steps'], 1)
                                if run['wall_time_s'] else None),
            'backend': run['backend'],
            'ranks': run.get('ranks', 1),
            'metrics': metrics,
            'reference': reference,
            'errors': errors,
        }
        path = os.path.join(self.output_dir, 'results.json')
        with open(path, 'w') as f:
            json.dump(results, f, indent=2)
        self.results = results
        if getattr(self, 'rank', 0) == 0:
            from mpsph.summary import end_of_run
            print('\n'.join(end_of_run(results, self.output_dir, self.output_files)))
        if metrics.get('failure'):
            raise ResultError(f"mpsph: {self.case_name}: {metrics['failure']}. "
                              f"Results kept: {path}")
        return results
