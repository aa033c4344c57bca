"""Names for PySPH groups that were given none.

PySPH names an unnamed ``Group`` ``Group_N`` from a process-wide counter and writes
that name into the generated code, which is cached by its hash: the same equations
then compile again whenever a different number of groups was made before them in the
process (another scheme, another test). A name from the group's place in its list
makes the generated code depend on the equations alone: :func:`name_groups` for
groups built before they are handed to PySPH, :func:`groups_numbered_afresh` around
PySPH tools that build their own (the Interpolator).
"""
import re
from contextlib import contextmanager

import pysph.sph.equation as pysph_equation
from pysph.sph.equation import Group, MultiStageEquations

_AUTO = re.compile(r'Group_\d+$')


def name_groups(groups, prefix='group'):
    """Give every auto-named group in ``groups`` (a list of groups, nested groups
    included, or a ``MultiStageEquations``) the name ``{prefix}_{place}``, its place
    in the list and stage (``group_1_0``: stage 1, group 0; nested: ``group_2_1``).
    Named groups keep their names. Returns ``groups``."""
    if isinstance(groups, MultiStageEquations):
        for k, stage in enumerate(groups.groups):
            name_groups(stage, f'{prefix}_{k}')
        return groups
    for i, g in enumerate(groups):
        if isinstance(g, Group):
            if _AUTO.match(g.name):
                g.name = f'{prefix}_{i}'
            if g.has_subgroups:
                name_groups(g.equations, g.name)
    return groups


@contextmanager
def groups_numbered_afresh():
    """Within the block PySPH numbers its unnamed groups from 0 again (``Group_0``, …),
    so that a tool which builds its groups itself (``Interpolator``) generates the same
    code whatever ran before it in the process; the process's count resumes after."""
    saved = pysph_equation.group_counter
    pysph_equation.group_counter = pysph_equation._counter()
    try:
        yield
    finally:
        pysph_equation.group_counter = saved
