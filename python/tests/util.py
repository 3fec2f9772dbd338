"""Shared by the tests: the rideq command of the build under test, run with
--json, and an exact comparison of numbers.

RIDEQ names the command (tests/run.sh exports it); relative paths are
taken from the repository root, which is also where the tests run the
command so that the paths in its output match the package's."""
import json
import math
import os
import subprocess

import numpy as np

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
RIDEQ = os.environ.get("RIDEQ", "build/rideq")
if not os.path.isabs(RIDEQ):
    RIDEQ = os.path.join(ROOT, RIDEQ)
ENV = dict(os.environ, OPENBLAS_NUM_THREADS="1", NO_COLOR="1")


def path(*parts):
    return os.path.join(ROOT, *parts)


def cli(*args, check=True):
    """(exit status, stdout, stderr) of the rideq command, run from the
    repository root."""
    p = subprocess.run([RIDEQ] + [str(a) for a in args], cwd=ROOT, env=ENV, capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError("rideq %s: exit %d\n%s" % (" ".join(map(str, args)), p.returncode, p.stderr))
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args)[1])


def same(tc, a, b, where="value"):
    """Assert a (from Python) and b (from the command's JSON) are the same:
    numbers the same double (NaN never equal), sequences element by
    element, dicts key by key."""
    if isinstance(a, np.ndarray):
        a = a.tolist()
    if isinstance(a, dict):
        tc.assertIsInstance(b, dict, where)
        tc.assertEqual(sorted(a), sorted(b), where)
        for k in a:
            same(tc, a[k], b[k], "%s.%s" % (where, k))
    elif isinstance(a, (list, tuple)):
        tc.assertIsInstance(b, (list, tuple), where)
        tc.assertEqual(len(a), len(b), where)
        for i, (x, y) in enumerate(zip(a, b)):
            same(tc, x, y, "%s[%d]" % (where, i))
    elif isinstance(a, bool) or a is None or isinstance(a, str):
        tc.assertEqual(a, b, where)
    elif isinstance(a, (int, float, np.floating, np.integer)):
        tc.assertIsInstance(b, (int, float), where)
        tc.assertFalse(isinstance(b, bool), where)
        tc.assertTrue(float(a) == float(b) and not math.isnan(float(a)),
                      "%s: %r (Python) != %r (rideq)" % (where, float(a), b))
    else:
        raise TypeError("%s: cannot compare %r" % (where, a))


def cplx(tc, z, re, im, where="value"):
    """A complex array against the command's re and im lists, exactly."""
    z = np.asarray(z)
    same(tc, z.real, re, where + ".re")
    same(tc, z.imag, im, where + ".im")
