"""Spectrum, MultiSpectrum, SpectralShape and tristimulus.spectrum: colour-like
methods against colour-science, pickling, errors."""

import pickle
import warnings

import numpy as np
import pytest

import tristimulus as T

S = T.spectrum
colour = pytest.importorskip("colour")
warnings.filterwarnings("ignore")
pytestmark = pytest.mark.filterwarnings("ignore")

#: The same interpolation in another operation order: a few ulps.
SAME_ALGORITHM = 1e-12
PATCH = colour.SDS_COLOURCHECKERS["ColorChecker N Ohta"]["dark skin"]
D65 = colour.SDS_ILLUMINANTS["D65"]


def close(a, b, tol=SAME_ALGORITHM):
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert a.shape == b.shape
    np.testing.assert_allclose(a, b, rtol=tol, atol=tol * np.max(np.abs(b)))


def ours(sd, **kw):
    return T.Spectrum(sd.values, sd.wavelengths, **kw)


@pytest.mark.parametrize("shape", [colour.SpectralShape(360, 830, 1), (360, 830, 1),
                                   T.SpectralShape(360, 830, 1)])
def test_align_takes_any_shape_form(shape):
    got = ours(PATCH).align(shape)
    ref = PATCH.copy().align(colour.SpectralShape(360, 830, 1))
    close(got.wavelengths, ref.wavelengths, 0)
    close(got.values, ref.values)


def test_interpolators_by_name_and_class():
    from colour.algebra import CubicSplineInterpolator, LinearInterpolator

    shape = colour.SpectralShape(380, 780, 1)
    for cls, name in [(LinearInterpolator, "linear"), (CubicSplineInterpolator, "cubic")]:
        ref = PATCH.copy().interpolate(shape, interpolator=cls)
        close(ours(PATCH).interpolate(shape, interpolator=cls).values, ref.values)
        close(ours(PATCH).interpolate(shape, interpolator=name).values, ref.values)
    # An illuminant keeps its linear interpolator when aligned, as colour's.
    close(T.Spectrum.named("D65").align((360, 830, 1)).values,
          D65.copy().align(colour.SpectralShape(360, 830, 1)).values)


def test_extrapolate_kwargs_and_names():
    shape = colour.SpectralShape(300, 900, 5)
    for method in ["Constant", "Linear"]:
        kw = {"method": method, "left": None, "right": None}
        ref = PATCH.copy().extrapolate(shape, extrapolator_kwargs=kw)
        close(ours(PATCH).extrapolate(shape, extrapolator_kwargs=kw).values, ref.values)
        close(ours(PATCH).extrapolate(shape, extrapolator=method.lower()).values, ref.values)
    filled = ours(PATCH).extrapolate((300, 900, 5), extrapolator_kwargs={"left": 0, "right": 0})
    assert filled.values[0] == 0.0 and filled.values[-1] == 0.0


def test_sampling_call_getitem_and_shapes():
    s = ours(PATCH)
    at = np.array([[401.3, 555.0], [700.2, 390.0]])
    close(s[at], PATCH[at])
    close(s(at), PATCH[at])
    close(s.sample(at), PATCH[at])
    assert isinstance(s[555.5], float)
    assert s.value_at(555.5) == pytest.approx(float(PATCH[555.5]), rel=SAME_ALGORITHM)
    assert tuple(s.shape) == (380.0, 780.0, 5.0)
    assert s.shape == colour.SpectralShape(380, 780, 5)
    assert s.is_uniform() and s.regular_shape() == (380, 780, 5)
    assert s.peak() == (PATCH.wavelengths[np.argmax(PATCH.values)], PATCH.values.max())


def test_arithmetic_operators_and_arithmetical_operation():
    s = ours(PATCH)
    close((s + 1).values, PATCH.values + 1)
    close((1 - s).values, 1 - PATCH.values)
    close((s * 2).values, PATCH.values * 2)
    close((2 / s).values, 2 / PATCH.values)
    close((s ** 2).values, PATCH.values ** 2)
    close((-s).values, -PATCH.values)
    close((s * PATCH.values).values, PATCH.values ** 2)
    d65 = T.Spectrum.named("D65")
    product = s * d65
    # On the first operand's wavelengths within the second's range.
    close(product.wavelengths, PATCH.wavelengths, 0)
    close(product.values, PATCH.values * D65[PATCH.wavelengths])
    close(s.arithmetical_operation(d65, "*").values, product.values)
    with pytest.raises(ValueError, match="operation"):
        s.arithmetical_operation(2, "%")
    with pytest.raises(ValueError, match="do not overlap"):
        s + T.Spectrum([1, 1], [900, 950])
    with pytest.raises(ValueError, match="3 values for a spectrum of 81"):
        s + np.ones(3)


def test_multispectrum_methods():
    cmfs = colour.MSDS_CMFS["CIE 1931 2 Degree Standard Observer"]
    m = T.MultiSpectrum(cmfs.values, cmfs.wavelengths, labels=list(cmfs.labels))
    shape = colour.SpectralShape(400, 700, 5)
    for op in ["interpolate", "align", "trim"]:
        close(getattr(m, op)(shape).values, getattr(cmfs.copy(), op)(shape).values)
    close(m.normalise(1).values, cmfs.copy().normalise(1).values)
    close(m[[500.5, 600.0]], cmfs[[500.5, 600.0]])
    close(m.column("y_bar").values, cmfs.values[:, 1], 0)
    assert len(m.to_spectra()) == 3
    named = T.MultiSpectrum.named("CIE 1931 2 Degree Standard Observer")
    assert np.array_equal(named.values, cmfs.values)


def test_everything_pickles():
    objects = [ours(PATCH, interpolator="linear", extrapolator="linear"),
               T.Spectrum([1.0, 2.0], [400, 500], extrapolator={"left": 0.5, "right": 2.0}),
               T.MultiSpectrum.named("cie1931-2"), T.SpectralShape(360, 830, 0.5)]
    for o in objects:
        back = pickle.loads(pickle.dumps(o))
        assert back == o
        assert repr(back) == repr(o)
    for d in [S.WavelengthDensity.uniform(380, 780), S.WavelengthDensity.visible(),
              S.WavelengthDensity.tabulated(360, 830, 50, lambda l: 1 + np.sin(l / 30)),
              S.WavelengthDensity.tabulated(380, 780, 20, T.Spectrum.named("D65")),
              S.WavelengthDensity.visible().mixed_with(S.WavelengthDensity.uniform(400, 700),
                                                       0.3, 64)]:
        back = pickle.loads(pickle.dumps(d))
        u = np.linspace(0, 1, 101)
        assert np.array_equal(back.sample(u), d.sample(u))
        assert np.array_equal(back.pdf(u * 500 + 350), d.pdf(u * 500 + 350))


def test_densities_against_closed_forms():
    v = S.WavelengthDensity.visible()
    lam = np.linspace(360, 830, 11)
    close(v.pdf(lam), 0.0039398042 / np.cosh(0.0072 * (lam - 538)) ** 2)
    u = S.WavelengthDensity.uniform(400, 500)
    close(u.cdf([350, 425, 600]), [0, 0.25, 1])
    assert u.sample(0.5) == 450.0
    with pytest.raises(ValueError, match="zero over the whole range"):
        S.WavelengthDensity.tabulated(400, 500, 10, lambda l: 0.0)
    with pytest.raises(ZeroDivisionError):
        S.WavelengthDensity.tabulated(400, 500, 10, lambda l: 1 / 0)
    with pytest.raises(ValueError, match="range"):
        S.WavelengthDensity.uniform(500, 400)


def test_datasets_csv_and_helpers(tmp_path):
    d = S.dataset("D65")
    assert d["interpolator"] == "linear" and d["values"].shape == (len(d["wavelengths"]), 1)
    assert any(x["name"] == "cie1931-2" for x in S.datasets())
    with pytest.raises(ValueError, match="nonesuch"):
        S.dataset("nonesuch")
    m = S.parse_csv("nm,a,b\n400,1,2\n410,3,4\n")
    assert m.labels == ["a", "b"] and m.values.tolist() == [[1, 2], [3, 4]]
    with pytest.raises(ValueError, match="line 3"):
        S.parse_csv("nm,a\n400,1\n410,x\n", "bad.csv")
    path = tmp_path / "one.csv"
    path.write_text("400,0.5\n410,0.25\n")
    assert T.Spectrum.from_csv(str(path)).values.tolist() == [0.5, 0.25]
    x, w = S.gauss_legendre(5)
    close(x, np.polynomial.legendre.leggauss(5)[0], 1e-14)
    assert S.cie167_interpolator([400, 410, 420, 430, 440, 450]) == "sprague"
    assert S.wien_peak_nm(5000) == pytest.approx(1.4388e-2 / (4.965114231744276 * 5000) * 1e9,
                                                 rel=1e-15)


@pytest.mark.parametrize("call, says", [
    (lambda: T.Spectrum([1, np.nan], [400, 500]), "NaN|not finite"),
    (lambda: T.Spectrum([1, 2], [500, 400]), "increas|ascend|order"),
    (lambda: T.Spectrum([1, 2], [400, 500], interpolator="akima"), "akima"),
    (lambda: ours(PATCH).align((400, 700)), "shape"),
    (lambda: ours(PATCH).align((700, 400, 1)), "below start"),
    (lambda: ours(PATCH).interpolate((400, 700, 1), interpolator_kwargs={"x": 1}),
     "interpolator_kwargs"),
])
def test_errors_name_what_is_wrong(call, says):
    with pytest.raises(ValueError, match=says):
        call()
