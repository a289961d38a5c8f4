"""Nothing panics across the boundary: every function of the package, called
with hostile arguments (NaN, infinities, empty and zero-size arrays, huge
numbers, wrong shapes, wrong types, unknown names), either answers or raises
ValueError or TypeError with a message (or OverflowError, Python's own
error for an integer too large for the machine type of a count). A Rust panic would surface as
pyo3's PanicException (a BaseException); a crash would kill the test run."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

import tristimulus

SUBMODULES = ["chromaticity", "radiometry", "brdf", "recovery", "render", "spectrum"]

NAN3 = [np.nan, np.nan, np.nan]
HOSTILE = [
    np.nan, np.inf, -np.inf, 0.0, -1.0, 1e308, -1e308, 5e-324, 2**63,
    NAN3, [np.inf, 0.0, 1.0], [1e308, 1e308, 1e308], [0.0, 0.0, 0.0], [-1.0, -1.0, -1.0],
    [np.nan, np.nan], [0.0, 0.0], [1e308, -1e308],
    np.zeros((0, 3)), np.zeros((0, 2)), np.zeros(0), np.zeros((2, 0)), np.zeros((3, 3, 0)),
    np.full((4, 3), np.nan), np.full((2, 2), np.inf), np.zeros((2, 5)),
    "", "bogus", "D65", "sRGB", "CIE 2000", None, object(), [[1.0, 2.0], [3.0]], ["a", "b", "c"],
    (np.array([400.0, 500.0]), np.array([np.nan, 1.0])),
    (np.array([500.0, 400.0]), np.array([1.0, 1.0])),
    (np.array([]), np.array([])),
]
#: Argument lists of one, two and three hostile values (a sample of the
#: product, so the test stays fast).
ARGUMENTS = ([(a,) for a in HOSTILE]
             + list(itertools.islice(itertools.product(HOSTILE[:24], repeat=2), 0, None, 7))
             + list(itertools.islice(itertools.product(HOSTILE[9:20], repeat=3), 0, None, 13)))


def functions():
    out = []
    for name in tristimulus.__all__:
        obj = getattr(tristimulus, name)
        if callable(obj):
            out.append((name, obj))
    for sub in SUBMODULES:
        module = getattr(tristimulus, sub)
        for name in getattr(module, "__all__", [n for n in dir(module) if not n.startswith("_")]):
            obj = getattr(module, name)
            if callable(obj):
                out.append((f"{sub}.{name}", obj))
    return out


#: Functions that would do legitimate long work on some hostile input
#: (rendering a scene file) are called only on what is cheap to refuse.
SLOW = {"render.render"}


@pytest.mark.parametrize("name,function", functions())
def test_hostile_arguments_answer_or_raise_value_or_type_errors(name, function):
    for args in ARGUMENTS:
        if name in SLOW and not all(isinstance(a, (str, type(None), float)) for a in args):
            continue
        try:
            function(*args)
        except (ValueError, TypeError, OverflowError) as e:
            assert str(e), f"{name}{args!r}: {type(e).__name__} without a message"
        except BaseException as e:  # noqa: BLE001 - a PanicException lands here
            pytest.fail(f"{name}{args!r} raised {type(e).__module__}.{type(e).__name__}: {e}")
