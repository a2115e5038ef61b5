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
