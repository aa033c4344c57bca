"""PySPH merges generated code by Equation class name: no mpsph name may repeat a PySPH one."""
import importlib
import inspect
import pkgutil

import pysph
from pysph.sph.equation import Equation
from pysph.sph.integrator_step import IntegratorStep

import mpsph


def classes_in(package, base):
    found, failed = {}, []
    for mod in pkgutil.walk_packages(package.__path__, package.__name__ + '.'):
        if '.tests' in mod.name or mod.name.endswith(('.setup', 'conftest')):
            continue
        try:
            m = importlib.import_module(mod.name)
        except Exception:  # optional dependencies (mpi4py, pyzoltan, ...)
            failed.append(mod.name)
            continue
        for name, obj in inspect.getmembers(m, inspect.isclass):
            if issubclass(obj, base) and obj.__module__ == m.__name__:
                found.setdefault(name, set()).add(obj.__module__)
    return found, failed


def test_no_equation_name_repeats_a_pysph_name():
    ours, failed = classes_in(mpsph, (Equation, IntegratorStep))
    assert not failed, failed
    theirs, _ = classes_in(pysph, (Equation, IntegratorStep))
    assert len(theirs) > 100  # the walk really found PySPH's equations
    assert len(ours) >= 15
    clash = sorted(set(ours) & set(theirs))
    assert not clash, f'mpsph reuses PySPH class names: {clash}'
    dup = {k: v for k, v in ours.items() if len(v) > 1}
    assert not dup, f'mpsph defines a class name twice: {dup}'
