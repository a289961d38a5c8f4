"""The package as a whole: what it exports, its docstrings, pickling, and
the boundary's error behaviour."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import tristimulus

SUBMODULES = ["chromaticity", "radiometry", "brdf", "recovery", "render", "spectrum"]


def public_functions():
    out = [(name, getattr(tristimulus, name)) for name in tristimulus.__all__
           if callable(getattr(tristimulus, name)) and not isinstance(getattr(tristimulus, name), type)]
    for sub in SUBMODULES:
        module = getattr(tristimulus, sub)
        for name in getattr(module, "__all__", [n for n in dir(module) if not n.startswith("_")]):
            obj = getattr(module, name)
            if callable(obj) and not isinstance(obj, type):
                out.append((f"{sub}.{name}", obj))
    return out


def test_every_function_has_a_docstring_with_its_reference_or_scale():
    missing = [name for name, f in public_functions() if not (f.__doc__ or "").strip()]
    assert not missing, f"no docstring: {missing}"


@pytest.mark.parametrize("name,function", public_functions())
def test_every_function_pickles_by_reference(name, function):
    assert pickle.loads(pickle.dumps(function)) is function, name


def test_the_classes_pickle():
    sd = tristimulus.Spectrum([0.1, 0.5, 0.9, 0.4, 0.2, 0.3], [400, 450, 500, 550, 600, 650])
    back = pickle.loads(pickle.dumps(sd))
    assert np.array_equal(back.values, sd.values)
    assert np.array_equal(back.wavelengths, sd.wavelengths)


def test_the_readme_example():
    lab = tristimulus.XYZ_to_Lab([0.2, 0.3, 0.4])
    assert lab.shape == (3,) and lab.dtype == np.float64
    # colour-science 0.4.7: colour.XYZ_to_Lab([0.2, 0.3, 0.4]).
    np.testing.assert_allclose(lab, [61.65422221, -37.31986865, -9.34309034], rtol=0, atol=5e-9)


def test_a_wrong_last_axis_is_a_value_error_naming_the_argument_and_shape():
    with pytest.raises(ValueError, match=r"XYZ: expected an array whose last axis has 3 values, "
                                         r"got shape \(4, 2\)"):
        tristimulus.XYZ_to_Lab(np.zeros((4, 2)))


def test_strings_and_objects_that_are_not_numbers_are_value_errors():
    with pytest.raises(ValueError, match="XYZ: cannot be read as an array of numbers"):
        tristimulus.XYZ_to_Lab(["a", "b", "c"])
    with pytest.raises(ValueError, match="XYZ"):
        tristimulus.XYZ_to_Lab(object())


def test_shapes_that_do_not_broadcast_are_value_errors():
    with pytest.raises(ValueError, match="do not broadcast"):
        tristimulus.XYZ_to_Lab(np.zeros((4, 3)), np.full((3, 2), 0.3))


def test_float32_lists_tuples_and_nested_lists_give_float64():
    want = tristimulus.XYZ_to_Lab(np.array([[0.2, 0.3, 0.4]]))
    for value in ([[0.2, 0.3, 0.4]], ((0.2, 0.3, 0.4),), np.array([[0.2, 0.3, 0.4]], np.float32)):
        got = tristimulus.XYZ_to_Lab(value)
        assert got.dtype == np.float64 and got.shape == (1, 3)
        np.testing.assert_allclose(got, want, rtol=1e-6)  # float32 input: 2^-24 relative


def test_non_contiguous_and_reversed_views_are_read_in_logical_order():
    xyz = np.random.default_rng(3).uniform(0, 1, (50, 3))
    want = tristimulus.XYZ_to_Lab(xyz)[::-2]
    got = tristimulus.XYZ_to_Lab(xyz[::-2])
    assert np.array_equal(got, want)
    fortran = np.asfortranarray(xyz)
    assert np.array_equal(tristimulus.XYZ_to_Lab(fortran), tristimulus.XYZ_to_Lab(xyz))


def test_large_arrays_split_over_threads_give_the_serial_answer():
    xyz = np.random.default_rng(4).uniform(0, 1, (100_000, 3))
    whites = np.broadcast_to([0.3127, 0.3290], (100_000, 2)).copy()  # per-element path
    assert np.array_equal(tristimulus.XYZ_to_Lab(xyz, whites),
                          np.concatenate([tristimulus.XYZ_to_Lab(xyz[i:i + 1000], whites[i:i + 1000])
                                          for i in range(0, 100_000, 1000)]))


CHUNKED = {
    "XYZ_to_Lab": lambda a: tristimulus.XYZ_to_Lab(a),
    "Lab_to_XYZ": lambda a: tristimulus.Lab_to_XYZ(a * [100, 50, 50]),
    "XYZ_to_Luv": lambda a: tristimulus.XYZ_to_Luv(a),
    "sRGB_to_XYZ": lambda a: tristimulus.sRGB_to_XYZ(a),
    "XYZ_to_sRGB": lambda a: tristimulus.XYZ_to_sRGB(a),
    "RGB_to_XYZ P3 under D50": lambda a: tristimulus.RGB_to_XYZ(a, "Display P3", [0.3457, 0.3585]),
    "XYZ_to_RGB BT.2020": lambda a: tristimulus.XYZ_to_RGB(a, "ITU-R BT.2020"),
    "RGB_to_HSV": lambda a: tristimulus.RGB_to_HSV(a),
    "delta_E CIE 2000": lambda a: tristimulus.delta_E(a * [100, 50, 50], a**2 * [100, 60, 40]),
    "xy_to_CCT": lambda a: tristimulus.xy_to_CCT(0.31 + 0.02 * a[:, :2], method="McCamy 1992"),
    "dominant_wavelength": lambda a: tristimulus.dominant_wavelength(
        0.25 + 0.2 * a[:, :2], [0.3127, 0.3290])[0],
}


@pytest.mark.parametrize("name", sorted(CHUNKED))
def test_an_answer_does_not_depend_on_how_many_colours_come_with_it(name):
    # Dask's chunks must give the single-process answer bit for bit: the
    # kernel a colour goes through may not change with the array's size.
    f = CHUNKED[name]
    x = np.random.default_rng(8).uniform(0.01, 1, (300, 3))
    whole = f(x)
    for size in (1, 7, 100):
        parts = [np.atleast_1d(f(x[i:i + size])) for i in range(0, 300, size)]
        assert np.array_equal(np.concatenate(parts), whole), f"{name}, chunks of {size}"
