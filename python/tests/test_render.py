"""tristimulus.render against the CLI's EXR output of the same scene and seed."""

from __future__ import annotations

import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))
from _exr import read_exr  # noqa: E402

from tristimulus import render  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, "python-check", "scenes")
POINT = os.path.join(SCENES, "features", "point-light.xml")
CORNELL = os.path.join(SCENES, "cornell-box.xml")
#: A film small enough to render in milliseconds.
RES = 12


@pytest.fixture(scope="module")
def tristim():
    binary = os.environ.get("TRISTIM") or os.path.join(ROOT, "target", "release", "tristim")
    if not os.path.exists(binary):
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "tristim"], cwd=ROOT, check=True)
    return binary


def cli(tristim, tmp_path, scene, defines, *extra, spectral=False):
    """The CLI's channels for ``scene`` at 4 spp, seed 7."""
    out = str(tmp_path / "out.exr")
    cmd = [tristim, "render", scene, "-o", out, "--spp", "4", "--seed", "7", "--xyz", "-q", *extra]
    for k, v in defines.items():
        cmd += ["-D", f"{k}={v}"]
    if spectral:
        cmd += ["--spectral-exr", str(tmp_path / "spectral.exr")]
    subprocess.run(cmd, check=True, capture_output=True)
    channels = read_exr(out)
    if spectral:
        channels.update(read_exr(str(tmp_path / "spectral.exr")))
    return channels


def f32_equal(ours, theirs):
    """Our float64 rounded to float32 equals the EXR's float32, bit for bit: the
    CLI writes 32-bit float channels from the same f64 film."""
    return np.array_equal(ours.astype(np.float32).astype(np.float64), theirs)


@pytest.mark.parametrize("scene,defines,shape", [(POINT, {"res": RES}, (RES, RES)),
                                                (CORNELL, {"resx": RES, "resy": 10}, (10, RES))])
def test_rgb_and_xyz_equal_the_cli_bit_for_bit(tristim, tmp_path, scene, defines, shape):
    ch = cli(tristim, tmp_path, scene, defines)
    rgb = render.render(scene, spp=4, seed=7, defines=defines)
    assert rgb.shape == (*shape, 3) and rgb.dtype == np.float64
    assert f32_equal(rgb, np.stack([ch["R"], ch["G"], ch["B"]], -1))
    assert rgb.max() > 0
    xyz = render.render(scene, 4, 7, defines=defines, output="xyz")
    assert f32_equal(xyz, np.stack([ch["X"], ch["Y"], ch["Z"]], -1))


def test_spectral_bins_equal_the_cli(tristim, tmp_path):
    ch = cli(tristim, tmp_path, POINT, {"res": RES}, "--spectral-bins", "400:700:6", spectral=True)
    image, wl = render.render(POINT, spp=4, seed=7, output="spectral", spectral_bins=(400, 700, 6),
                              defines={"res": RES})
    assert image.shape == (RES, RES, 6) and wl.tolist() == [425.0, 475.0, 525.0, 575.0, 625.0, 675.0]
    theirs = np.stack([ch["S0.%snm" % f"{w:.6f}".replace(".", ",")] for w in wl], -1)
    assert f32_equal(image, theirs)
    default, wl = render.render(POINT, spp=1, output="spectral", defines={"res": 4})
    assert default.shape == (4, 4, 47) and wl[0] == 365.0 and wl[-1] == 825.0


def test_fixed_wavelengths_rgb_transport_and_threads(tristim, tmp_path):
    ch = cli(tristim, tmp_path, POINT, {"res": RES}, "--wavelengths", "4", "--density", "emission")
    rgb = render.render(POINT, 4, 7, defines={"res": RES}, wavelengths=4, density="emission")
    assert f32_equal(rgb, np.stack([ch["R"], ch["G"], ch["B"]], -1))
    ch = cli(tristim, tmp_path, POINT, {"res": RES}, "--wavelengths", "rgb")
    rgb = render.render(POINT, 4, 7, defines={"res": RES}, wavelengths="rgb")
    assert f32_equal(rgb, np.stack([ch["R"], ch["G"], ch["B"]], -1))
    one = render.render(POINT, 4, 7, threads=1, defines={"res": RES})
    two = render.render(POINT, 4, 7, threads=2, defines={"res": RES})
    assert np.array_equal(one, two)


def test_errors(tmp_path):
    for kwargs, message in [
        (dict(spp=0), "spp 0"),
        (dict(spp=2 ** 21), "expected 1 to 1048576"),
        (dict(threads=0), "threads 0"),
        (dict(output="png"), "output \"png\""),
        (dict(spectral_bins=(400, 700, 3)), "bins are for output=\"spectral\""),
        (dict(output="spectral", spectral_bins=(700, 400, 3)), "spectral_bins"),
        (dict(wavelengths=3), "wavelengths 3"),
        (dict(wavelengths="rgb", output="spectral"), "RGB render has no spectrum"),
        (dict(density="emission"), "give wavelengths=N"),
        (dict(seed=-1), "seed"),
        (dict(max_film_memory=1000), "the limit is"),
    ]:
        with pytest.raises(ValueError, match=message):
            render.render(POINT, defines={"res": 4}, **kwargs)
    with pytest.raises(ValueError, match="cannot read"):
        render.render(str(tmp_path / "missing.xml"))
    bad = tmp_path / "hair.xml"
    bad.write_text('<scene version="3.0.0">\n<bsdf type="hair"/>\n</scene>\n')
    with pytest.raises(ValueError, match=r"line 2: <bsdf type=\"hair\"> is not supported"):
        render.render(bad)


def test_loader_warnings_reach_python():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        render.render(POINT, spp=1, defines={"res": 4, "unused_knob": 1})
    messages = [str(w.message) for w in caught]
    assert any("unused_knob\" was passed in but the file never uses" in m for m in messages), messages
