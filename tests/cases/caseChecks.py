"""Shared checks of the case tests' embedded Python (tests/cases/*.sh):

    import sys, os; sys.path.insert(0, os.path.join(os.environ['PNEUBEND_DIR'], 'tests', 'cases'))
    from caseChecks import check, finish
    check(condition, 'what it shows')     # prints 'ok   ...' or 'FAIL ...'
    finish()                              # exits 0 if every check passed, 1 otherwise
"""
import sys

_failed = []


def check(condition, text):
    """Prints the check's verdict and remembers a failure."""
    print(('ok   ' if condition else 'FAIL ') + text)
    if not condition:
        _failed.append(text)
    return bool(condition)


def passed():
    return not _failed


def finish():
    """Exit status of the checks: 0 if all passed."""
    sys.exit(0 if not _failed else 1)


def vectors(path):
    """The vectors '(x y z)' of an ASCII field file (e.g. lagrangian/<cloud>/positions, U)."""
    import re
    text = open(path).read()
    return [tuple(float(v) for v in m) for m in re.findall(r'\((\S+) (\S+) (\S+)\)', text)]


def meanVector(vs):
    """Component-wise mean of a list of 3-vectors."""
    return [sum(v[k] for v in vs) / len(vs) for k in range(3)]


def checkCloudBalances(label, log, count):
    """A coupled run's log: no particle lost, the mass (injected = in domain + exited + lost +
    back through the inlet) balanced to round-off.  (The log's "momentum balance" compares the
    source with the impulses it was made from and cannot fail: the interphase momentum through
    the gas solution is checked by coupled_periodicDrag.sh.)"""
    import re
    lost = [int(x) for x in re.findall(r' (\d+) lost, \d+ back through the inlet;', log)]
    mass = [abs(float(m)) for m in re.findall(r'\(difference (\S+) kg\)', log)]
    return check(bool(lost) and lost[-1] == 0 and bool(mass) and max(mass) < 1e-15,
                 '%-11s %d particles, none lost, mass balance to round-off' % (label, count))


def stateParticles(paths):
    """The particle rows (id first, 12 columns: id, ..., position at 3:6, velocity at
    6:9) of one or more DEM restart states (<time>/uniform/demState; a decomposed run:
    one per processor), together, sorted by id."""
    import numpy as np
    rows = []
    for path in paths:
        lines = open(path).read().split('\n')
        k = [i for i, l in enumerate(lines) if l.startswith('particles ')][0]
        n = int(lines[k].split()[1])
        rows += [[float(x) for x in lines[k + 1 + i].split()[:12]] for i in range(n)]
    rows = np.array(rows).reshape(-1, 12)
    return rows[np.argsort(rows[:, 0])]


def compareStates(pathA, pathB):
    """Two DEM restart states (<time>/uniform/demState): the account lines and, if
    they hold the same particles, the largest position and velocity differences
    (inf otherwise).  Returns (accountA, accountB, sameParticles, dx [m], dv [m/s], count)."""
    import numpy as np

    def state(path):
        lines = open(path).read().split('\n')
        account = [l for l in lines if l.startswith('account ')][0]
        k = [i for i, l in enumerate(lines) if l.startswith('particles ')][0]
        n = int(lines[k].split()[1])
        rows = np.array([[float(x) for x in lines[k + 1 + i].split()[:12]] for i in range(n)])
        return account, rows[np.argsort(rows[:, 0])]

    aA, pA = state(pathA)
    aB, pB = state(pathB)
    same = aA == aB and pA.shape == pB.shape and np.array_equal(pA[:, 0], pB[:, 0])
    dx = dv = float('inf')
    if same:
        dx = np.abs(pA[:, 3:6] - pB[:, 3:6]).max()
        dv = np.abs(pA[:, 6:9] - pB[:, 6:9]).max()
    return aA, aB, same, dx, dv, len(pA)
