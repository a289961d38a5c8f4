#!/usr/bin/env python3
"""Validate tristimulus's renderer against Mitsuba 3: the same Mitsuba XML
scenes rendered by both, compared in colour against a converged Mitsuba image.

    python3 python-check/render_compare.py [--scenes cornell-box,cornell-box-spectral]
        [--spp 4,8,16,32,64,128] [--reference-spp 1024] [--threads N]
        [--tristim PATH] [--tristim-arg=--wavelengths=8 ...]
    python3 python-check/render_compare.py --features [--feature-spp 128] [--reference-spp 1024]
    python3 python-check/render_compare.py --from-csv [docs/charts/render-time-to-error.csv]

What is compared, and why. Mitsuba 3.9.1 (pip ``mitsuba``, pinned below; the
version the issue quotes), variant ``scalar_spectral``, is the reference
implementation of the scene format and of the plugins tristim reads. Both
renderers render the same file unchanged. Each image is compared pixel by
pixel with a Mitsuba render of the same scene at ``--reference-spp``
(cached in python-check/.render-cache/, see below), by colour-science's
CIEDE2000 (``colour.delta_E(..., method="CIE 2000")``) on CIELAB computed
from the linear Rec.709/sRGB values both renderers write: linear sRGB → XYZ
(colour-science's sRGB matrix, no transfer function) → L*a*b* with the
reference white D65, x, y = 0.3127, 0.3290, at Y = 1 (RGB 1, 1, 1 is
L* = 100). The figure is the mean ΔE00 over all pixels. Mitsuba's own
render at the same spp (another seed than the reference's) is the noise
floor: a renderer that agrees with Mitsuba shows the same ΔE00 at the same
spp, falling as 1/√spp; a bias shows as a floor that more samples do not
lower, and in the ratio of the images' mean RGB. The same ΔE00 is also
computed on both images averaged over ``--block`` × ``--block`` pixel tiles
(default 8 × 8), where noise is ``--block`` times smaller, so that a bias
stands out at sample counts where per-pixel noise still dominates (the
reference's own noise counts too: it is that of ``--reference-spp``).

Two modes:

- time-to-error (default): both renderers on each of ``--scenes`` at each
  of ``--spp``; wall time, mean ΔE00 against the reference, mean RGB, and the
  samples-per-second ratio tristim/Mitsuba at each spp. Written to
  docs/charts/render-time-to-error.csv and .svg (log–log, one line per
  renderer × scene) and printed as a table. The last spp's tristim ΔE00 is
  the "converged agreement" figure (the target: below 0.5).
- ``--features``: every python-check/scenes/features/*.xml (or those named
  by ``--scenes``) at ``--feature-spp``; mean ΔE00 of tristim and of
  Mitsuba against the reference, and tristim's mean RGB over the
  reference's. A scene tristim cannot render yet is reported with its
  error message; the mode fails only if Mitsuba fails.
- ``--from-csv [FILE]``: redraws the time-to-error chart (``--svg``) from
  a CSV this program wrote (default: the committed one), rendering nothing
  and without loading Mitsuba; seconds.

Timing. Mitsuba is timed around ``mi.render`` alone, in this process, the
scene loaded beforehand and one untimed 1-spp render done first; tristim
by the render time it reports on stderr (``rendered in … s``: its
wavelength plan, pilot render and paths, in a process that has loaded the
scene; not loading or writing the EXR), the same span; the whole command
(process start, loading and writing included) is shown beside it. With
``--threads N`` both use N threads (Dr.Jit's pool, ``tristim --threads``);
by default both use every core. ``--repeat K`` has the two take K turns,
alternating, and keeps each one's fastest.

``--variant scalar_rgb --tristim-arg=--wavelengths=rgb`` compares
tristim's RGB transport with Mitsuba's RGB variant the same way (the
reference is then Mitsuba's RGB render).

Not part of the test command: it installs Mitsuba into the harness's
environment (python-check/.venv) on first run and takes minutes.

Mitsuba semantics the scenes rely on (measured with 3.9.1 and 3.6.4, and in
Mitsuba's src/core/properties.cpp, ``get_texture_impl``): a ``<spectrum
value="λ:v, ...">`` or ``<spectrum filename=...>`` inside an emitter is used
as given, not divided by ∫ȳ (a constant-1 environment renders Y = 1.000),
and is zero outside its wavelength range; the film reads Y = ∫ L ȳ dλ ·
MI_CIE_Y_NORMALIZATION (1/106.7502594); ``<spectrum value="1">`` in an
emitter is equal-energy, ``<float>``/``<rgb>`` are D65-based; ``blackbody``
is Planck's law in W·m⁻²·sr⁻¹·nm⁻¹ with no scale parameter.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import math
import os
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from importlib import metadata

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from bootstrap import ensure_environment  # noqa: E402

ensure_environment(__file__)

MITSUBA_VERSION = "3.9.1"
MITSUBA = f"mitsuba=={MITSUBA_VERSION}"
VARIANT = "scalar_spectral"
# Threads of Dr.Jit's pool while Mitsuba renders (--threads); None: its default.
RENDER_THREADS: int | None = None
SCENES = os.path.join(HERE, "scenes")
FEATURES = os.path.join(SCENES, "features")
CACHE = os.path.join(HERE, ".render-cache")
CSV_OUT = os.path.join(ROOT, "docs", "charts", "render-time-to-error.csv")
SVG_OUT = os.path.join(ROOT, "docs", "charts", "render-time-to-error.svg")
DEFAULT_SCENES = "cornell-box,cornell-box-spectral"
# The reference's seed, unlike any --seed a test render is likely to use, so
# that the reference's noise is independent of the images compared with it.
REFERENCE_SEED = 1_000_003
# The target for the converged agreement (mean ΔE00 per pixel).
TARGET_DE00 = 0.5


def ensure_mitsuba() -> None:
    """Install the pinned Mitsuba into this (the harness's) environment."""
    try:
        installed = metadata.version("mitsuba")
    except metadata.PackageNotFoundError:
        installed = None
    if installed != MITSUBA_VERSION:
        print(f"render_compare: installing {MITSUBA} into python-check/.venv "
              f"(found: {installed or 'none'})", flush=True)
        subprocess.run([sys.executable, "-m", "pip", "install", "--quiet",
                        "--disable-pip-version-check", MITSUBA], check=True)


def load_renderers() -> None:
    """Install Mitsuba if needed and import it, Dr.Jit, numpy and colour-science
    (not needed to redraw the chart from its CSV)."""
    global np, colour, dr, mi, SRGB, D65
    ensure_mitsuba()
    import warnings

    warnings.filterwarnings("ignore")
    import numpy as np
    import colour
    import drjit as dr
    import mitsuba as mi

    mi.set_variant(VARIANT)
    SRGB = colour.RGB_COLOURSPACES["sRGB"]
    D65 = colour.CCS_ILLUMINANTS["CIE 1931 2 Degree Standard Observer"]["D65"]


class CompareError(Exception):
    """A failure to report as one line (a scene, a binary, a render)."""


# ---------------------------------------------------------------------------
# Colour


def lab(rgb: np.ndarray) -> np.ndarray:
    """Linear sRGB (Y = 1 for RGB 1, 1, 1) → CIELAB, reference white D65."""
    xyz = colour.RGB_to_XYZ(rgb, SRGB, apply_cctf_decoding=False)
    return colour.XYZ_to_Lab(xyz, D65)


def mean_de00(image: np.ndarray, reference_lab: np.ndarray) -> float:
    """Mean over pixels of CIEDE2000 between ``image`` and the reference."""
    return float(np.mean(colour.delta_E(lab(image), reference_lab, method="CIE 2000")))


def block_means(image: np.ndarray, block: int) -> np.ndarray:
    """The image averaged over ``block`` × ``block`` pixel tiles (edges cropped)."""
    h, w = (image.shape[0] // block) * block, (image.shape[1] // block) * block
    return image[:h, :w].reshape(h // block, block, w // block, block, 3).mean(axis=(1, 3))


def mean_rgb(image: np.ndarray) -> np.ndarray:
    return image.reshape(-1, 3).mean(axis=0)


def shown(path: str) -> str:
    """``path`` relative to the repository when inside it."""
    rel = os.path.relpath(path, ROOT)
    return path if rel.startswith("..") else rel


def fmt_rgb(v) -> str:
    return ", ".join(f"{c:.4f}" for c in v)


# ---------------------------------------------------------------------------
# Scenes and files


def resolve_scenes(names: str, directory: str) -> list[str]:
    """Scene paths from a comma-separated list of paths or names in ``directory``."""
    paths = []
    for name in [n.strip() for n in names.split(",") if n.strip()]:
        candidates = [name, os.path.join(directory, name), os.path.join(directory, name + ".xml")]
        found = next((c for c in candidates if os.path.isfile(c)), None)
        if found is None:
            raise CompareError(f"scene {name!r}: no such file (looked for {', '.join(candidates)})")
        paths.append(os.path.abspath(found))
    return paths


def scene_name(path: str) -> str:
    return os.path.splitext(os.path.basename(path))[0]


def scene_digest(path: str, defines: dict[str, str]) -> str:
    """SHA-256 of the scene file, the files it names and the -D parameters."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        text = f.read()
    h.update(text)
    for ref in sorted(set(re.findall(rb'filename"?\s*(?:value)?="([^"]+)"', text))):
        ref_path = os.path.join(os.path.dirname(path), ref.decode())
        if os.path.isfile(ref_path):
            with open(ref_path, "rb") as f:
                h.update(f.read())
    h.update(repr(sorted(defines.items())).encode())
    return h.hexdigest()


def read_exr(path: str) -> np.ndarray:
    """The RGB channels of an EXR as float64, height × width × 3."""
    image = np.array(mi.Bitmap(path), dtype=np.float64)
    if image.ndim != 3 or image.shape[2] < 3:
        raise CompareError(f"{path}: expected an RGB image, got shape {image.shape}")
    return image[..., :3]


def write_exr(path: str, image: np.ndarray) -> None:
    mi.Bitmap(np.ascontiguousarray(image, dtype=np.float32)).write(path)


# ---------------------------------------------------------------------------
# The two renderers


def load_mitsuba(path: str, defines: dict[str, str]):
    try:
        return mi.load_file(path, **defines)
    except Exception as e:  # Mitsuba raises RuntimeError with the file and line
        raise CompareError(f"Mitsuba cannot load {path}: {e}") from None


def render_mitsuba(scene, spp: int, seed: int) -> tuple[float, np.ndarray]:
    """Render ``scene``; the seconds of ``mi.render`` alone, and the image."""
    # Dr.Jit's pool is resized around the render alone: with one thread,
    # mi.Bitmap's EXR reader deadlocks (Mitsuba 3.9.1).
    default_threads = dr.thread_count()
    if RENDER_THREADS is not None:
        dr.set_thread_count(RENDER_THREADS)
    try:
        t = time.perf_counter()
        result = mi.render(scene, spp=spp, seed=seed)
        seconds = time.perf_counter() - t
    finally:
        dr.set_thread_count(default_threads)
    return seconds, np.array(result, dtype=np.float64)[..., :3]


def reference(path: str, scene, spp: int, defines: dict[str, str], refresh: bool):
    """Mitsuba at ``spp`` (seed REFERENCE_SEED), from the cache or rendered and cached.

    Returns (image, seconds or None when cached, cache path)."""
    digest = scene_digest(path, defines)[:16]
    cached = os.path.join(
        CACHE, f"{scene_name(path)}-mitsuba{MITSUBA_VERSION}-{VARIANT}-{spp}spp-"
               f"seed{REFERENCE_SEED}-{digest}.exr")
    if os.path.exists(cached) and not refresh:
        return read_exr(cached), None, cached
    seconds, image = render_mitsuba(scene, spp, REFERENCE_SEED)
    os.makedirs(CACHE, exist_ok=True)
    write_exr(cached, image)
    return image, seconds, cached


@dataclass
class Tristim:
    """How to run ``tristim render``: the binary and the flags passed to every render."""
    binary: str
    threads: int | None
    extra: list[str]
    defines: dict[str, str]

    def render(self, path: str, spp: int, seed: int, out: str) -> tuple[float, float, np.ndarray]:
        """Run the command; (render seconds, whole-command seconds, image), the
        render seconds as tristim reports them (``rendered in … s``: the plan
        and the paths, not loading or writing, as ``mi.render`` is timed).
        Raises CompareError with tristim's own message when it fails."""
        cmd = [self.binary, "render", path, "-o", out, "--spp", str(spp), "--seed", str(seed)]
        if self.threads:
            cmd += ["--threads", str(self.threads)]
        for k, v in self.defines.items():
            cmd += ["-D", f"{k}={v}"]
        cmd += self.extra
        t = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True)
        whole = time.perf_counter() - t
        if p.returncode != 0:
            lines = [line.strip() for line in p.stderr.splitlines() if line.strip()]
            message = " ".join([line for line in lines if "error" in line] or lines[-3:])
            raise CompareError(message or f"exit status {p.returncode}, no message")
        m = re.search(r"rendered in ([0-9.]+) s", p.stderr)
        if not m:
            raise CompareError("tristim did not report its render time (run without -q)")
        return float(m.group(1)), whole, read_exr(out)


def tristim_binary(path: str | None) -> str:
    """The binary given, else $TRISTIM, else `cargo build --release` (in $CARGO_TARGET_DIR
    if set, as cargo itself does)."""
    path = path or os.environ.get("TRISTIM")
    if path:
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            raise CompareError(f"--tristim {path}: not an executable file")
        return os.path.abspath(path)
    print("render_compare: cargo build --release --features cli --bin tristim", flush=True)
    subprocess.run(["cargo", "build", "--release", "--quiet", "--features", "cli",
                    "--bin", "tristim"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR") or os.path.join(ROOT, "target")
    return os.path.join(target, "release", "tristim")


def tristim_version(binary: str) -> str:
    p = subprocess.run([binary, "--version"], capture_output=True, text=True)
    return p.stdout.strip() or "tristim (version unknown)"


# ---------------------------------------------------------------------------
# Time-to-error


@dataclass
class Row:
    scene: str
    renderer: str
    spp: int
    seconds: float = math.nan
    timed: str = ""
    mean_de00: float = math.nan
    block_de00: float = math.nan  # mean ΔE00 of the block means (noise / block)
    rgb: tuple = (math.nan, math.nan, math.nan)
    samples_per_s_ratio: float = math.nan  # tristim / Mitsuba, on tristim's rows
    error: str = ""


def time_to_error(args, tristim: Tristim, scenes: list[str]) -> int:
    rows: list[Row] = []
    failed = False
    spps = parse_spp(args.spp)
    print(f"Mitsuba {mi.__version__} {VARIANT}; {tristim_version(tristim.binary)} "
          f"({tristim.binary}){' ' + ' '.join(tristim.extra) if tristim.extra else ''}")
    print(f"threads: {args.threads or 'all cores'} (this machine: {os.cpu_count()}); "
          f"Mitsuba timed: mi.render; tristim timed: its render (as it reports it), "
          f"whole command in brackets")
    with tempfile.TemporaryDirectory(prefix="render-compare-") as tmp:
        for path in scenes:
            name = scene_name(path)
            try:
                scene = load_mitsuba(path, args.define)
            except CompareError as e:
                print(f"{name}: {e}")
                failed = True
                continue
            ref, ref_s, cached = reference(path, scene, args.reference_spp, args.define,
                                           args.refresh_reference)
            how = f"rendered in {ref_s:.1f} s" if ref_s is not None else "cached"
            print(f"\n{name}: reference Mitsuba {args.reference_spp} spp, {how} "
                  f"({shown(cached)}); mean RGB {fmt_rgb(mean_rgb(ref))}")
            ref_lab = lab(ref)
            ref_block_lab = lab(block_means(ref, args.block))

            def errors(image):
                return (mean_de00(image, ref_lab),
                        mean_de00(block_means(image, args.block), ref_block_lab))

            render_mitsuba(scene, 1, args.seed)  # untimed warm-up
            blk = f"ΔE00 {args.block}×{args.block}"
            print(f"{'renderer':9s} {'spp':>5s} {'seconds':>8s}  {'timed':13s} {'mean ΔE00':>9s}"
                  f" {blk:>10s}  {'mean RGB':24s}  samples/s tristim/Mitsuba")
            for spp in spps:
                # The two renderers take turns, `repeat` times, and each keeps
                # its fastest: a slow spell of the machine then falls on both.
                mi_s, t_s, whole_s = math.inf, math.inf, math.inf
                img = ours = None
                out = os.path.join(tmp, f"{name}-{spp}.exr")
                try:
                    for _ in range(args.repeat):
                        s, img = render_mitsuba(scene, spp, args.seed)
                        mi_s = min(mi_s, s)
                        s, whole, ours = tristim.render(path, spp, args.seed, out)
                        t_s, whole_s = min(t_s, s), min(whole_s, whole)
                    if ours.shape != ref.shape:
                        raise CompareError(f"image is {ours.shape[1]}×{ours.shape[0]}, "
                                           f"Mitsuba's {ref.shape[1]}×{ref.shape[0]}")
                    t = Row(name, "tristim", spp, t_s, f"render ({whole_s:.2f})", *errors(ours),
                            tuple(mean_rgb(ours)), samples_per_s_ratio=mi_s / t_s)
                    save_image(args, ours, f"{name}-tristim-{spp}spp.exr")
                except CompareError as e:
                    t = Row(name, "tristim", spp, error=str(e))
                    failed = True
                m = Row(name, "mitsuba", spp, mi_s, "mi.render", *errors(img),
                        tuple(mean_rgb(img)))
                save_image(args, img, f"{name}-mitsuba-{spp}spp.exr")
                for r in (m, t):
                    print_row(r)
                rows.append(m)
                rows.append(t)
    print()
    summary(rows, spps, args.reference_spp, args.block)
    threads = args.threads or os.cpu_count()
    reference_name = f"mitsuba {MITSUBA_VERSION} {VARIANT} {args.reference_spp} spp"
    if args.csv:
        write_csv(args.csv, rows, reference_name, args.block, threads, tristim.extra)
        print(f"wrote {shown(args.csv)}")
    if args.svg:
        write_svg(args.svg, rows, reference_name, tristim.extra, threads)
        print(f"wrote {shown(args.svg)}")
    return 1 if failed else 0


def print_row(r: Row) -> None:
    if r.error:
        print(f"{r.renderer:9s} {r.spp:5d}  error: {r.error}")
        return
    ratio = f"{r.samples_per_s_ratio:.2f}" if not math.isnan(r.samples_per_s_ratio) else ""
    print(f"{r.renderer:9s} {r.spp:5d} {r.seconds:8.2f}  {r.timed:13s} {r.mean_de00:9.3f}"
          f" {r.block_de00:10.3f}  {fmt_rgb(r.rgb):24s}  {ratio}")


def summary(rows: list[Row], spps: list[int], reference_spp: int, block: int) -> None:
    top = max(spps)
    for name in dict.fromkeys(r.scene for r in rows):
        by = {r.renderer: r for r in rows if r.scene == name and r.spp == top}
        ours, theirs = by.get("tristim"), by.get("mitsuba")
        if ours is None or theirs is None:
            continue
        if ours.error:
            print(f"converged agreement, {name}: tristim failed at {top} spp: {ours.error}")
            continue
        verdict = "meets" if ours.mean_de00 < TARGET_DE00 else "does not meet"
        print(f"converged agreement, {name} at {top} spp against Mitsuba at {reference_spp} spp: "
              f"mean ΔE00 {ours.mean_de00:.3f} (Mitsuba's own at {top} spp: "
              f"{theirs.mean_de00:.3f}); {verdict} the target < {TARGET_DE00}; "
              f"on {block}×{block} block means {ours.block_de00:.3f} (Mitsuba's "
              f"{theirs.block_de00:.3f})")


def write_csv(path: str, rows: list[Row], reference_name: str, block: int, threads: int,
              extra: list[str]) -> None:
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "renderer", "spp", "seconds", "timed", "mean_de2000",
                    f"mean_de2000_{block}x{block}_blocks",
                    "mean_r", "mean_g", "mean_b", "samples_per_s_ratio_tristim_over_mitsuba",
                    "reference", "error", "threads", "tristim_args"])
        for r in rows:
            def num(v, spec):
                return "" if math.isnan(v) else format(v, spec)
            w.writerow([r.scene, r.renderer, r.spp, num(r.seconds, ".3f"), r.timed,
                        num(r.mean_de00, ".4f"), num(r.block_de00, ".4f"),
                        *(num(c, ".5f") for c in r.rgb),
                        num(r.samples_per_s_ratio, ".3f"),
                        reference_name, r.error, threads, " ".join(extra)])


def read_csv(path: str) -> tuple[list[Row], str, list[str], int | None]:
    """The rows a time-to-error run wrote to `path`, with its reference's name,
    tristim's extra arguments and the thread count (None if not recorded)."""
    rows, reference_name, extra, threads = [], "", [], None
    try:
        with open(path, newline="") as f:
            records = list(csv.DictReader(f))
    except OSError as e:
        raise CompareError(f"--from-csv {path}: {e.strerror}") from None

    def num(v):
        return float(v) if v not in ("", None) else math.nan

    for i, rec in enumerate(records, start=2):
        try:
            rows.append(Row(rec["scene"], rec["renderer"], int(rec["spp"]), num(rec["seconds"]),
                            rec["timed"], num(rec["mean_de2000"]),
                            num(next((v for k, v in rec.items()
                                      if k.startswith("mean_de2000_") and k.endswith("_blocks")),
                                     "")),
                            (num(rec["mean_r"]), num(rec["mean_g"]), num(rec["mean_b"])),
                            num(rec.get("samples_per_s_ratio_tristim_over_mitsuba")),
                            rec.get("error") or ""))
        except (KeyError, TypeError, ValueError) as e:
            raise CompareError(f"--from-csv {path} line {i}: not a time-to-error row "
                               f"({e})") from None
        reference_name = rec.get("reference") or reference_name
        if rec.get("threads"):
            threads = int(rec["threads"])
        if rec.get("tristim_args"):
            extra = rec["tristim_args"].split()
    if not rows:
        raise CompareError(f"--from-csv {path}: no rows")
    return rows, reference_name, extra, threads


# ---------------------------------------------------------------------------
# The chart (hand-written SVG in the style of the other docs/charts)

COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#17becf"]

# The scenes' names in the chart (the files' names elsewhere).
SCENE_LABELS = {"cornell-box": "RGB Cornell box", "cornell-box-spectral": "FL11 Cornell box"}


def overlap(a, b) -> float:
    """The area two boxes (x0, y0, x1, y1) share."""
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    return w * h if w > 0 and h > 0 else 0.0


def place_labels(labels, avoid, bounds):
    """Places for point labels, each (x, y, r, text, font size), kept clear of
    each other, of the boxes in `avoid` and inside `bounds`: each label has
    eight places around its point (right, left, above or below on either side,
    centred above or below); the arrangement with the least overlap, found by
    moving one label at a time to its cheapest place until no move helps, from
    every label's first place and from 200 seeded random starts. Text width is
    taken as 0.6 em per character (DejaVu Sans averages about 0.53).
    Returns (x, baseline y, text-anchor) per label."""
    import random

    cands = []
    for x, y, r, text, size in labels:
        w, h, g = 0.6 * size * len(text), size, r + 2
        rows = [(y - h / 2, 0), (y - g - h, 4), (y + g, 4)]
        c = []
        for top, away in rows:
            c.append(((x + g, top, x + g + w, top + h), "start", away))
            c.append(((x - g - w, top, x - g, top + h), "end", away + 1))
        c.append(((x - w / 2, y - g - h, x + w / 2, y - g), "middle", 8))
        c.append(((x - w / 2, y + g, x + w / 2, y + g + h), "middle", 8))
        cands.append(c)

    def cost(i, k, chosen):
        box, _, away = cands[i][k]
        pad = (box[0] - 2, box[1] - 2, box[2] + 2, box[3] + 2)
        total = away + sum(overlap(pad, a) for a in avoid)
        total += sum(overlap(pad, cands[j][chosen[j]][0]) for j in range(len(chosen)) if j != i)
        inside = (bounds[0] <= box[0] and box[2] <= bounds[2]
                  and bounds[1] <= box[1] and box[3] <= bounds[3])
        if not inside:
            total += 2 * (box[2] - box[0]) * (box[3] - box[1])
        return total

    def descend(chosen):
        for _ in range(50):
            moved = False
            for i in range(len(chosen)):
                best = min(range(len(cands[i])), key=lambda k: (cost(i, k, chosen), k))
                if cost(i, best, chosen) < cost(i, chosen[i], chosen) - 1e-9:
                    chosen[i], moved = best, True
            if not moved:
                break
        return chosen, sum(cost(i, chosen[i], chosen) for i in range(len(chosen)))

    rng = random.Random(1)
    best, best_cost = descend([0] * len(labels))
    for _ in range(200):
        chosen, c = descend([rng.randrange(len(cs)) for cs in cands])
        if c < best_cost - 1e-9:
            best, best_cost = chosen, c
    out = []
    for i, k in enumerate(best):
        box, anchor, _ = cands[i][k]
        x = {"start": box[0], "end": box[2]}.get(anchor, (box[0] + box[2]) / 2)
        out.append((x, box[3] - 0.2 * (box[3] - box[1]), anchor))
    return out


def write_svg(path: str, rows: list[Row], reference_name: str, extra: list[str],
              threads: int | None) -> None:
    good = [r for r in rows if not r.error and r.seconds > 0 and r.mean_de00 > 0]
    if not good:
        print("no successful renders: chart not written")
        return
    x0, x1, y0, y1 = 90, 650, 60, 440  # the plot's box

    def decades(values):
        lo = math.floor(math.log10(min(values)))
        hi = math.ceil(math.log10(max(values)))
        return lo, max(hi, lo + 1)

    tx = decades([r.seconds for r in good])
    ty = decades([r.mean_de00 for r in good] + [TARGET_DE00])

    def px(s):
        return x0 + (math.log10(s) - tx[0]) / (tx[1] - tx[0]) * (x1 - x0)

    def py(d):
        return y1 - (math.log10(d) - ty[0]) / (ty[1] - ty[0]) * (y1 - y0)

    def label(e, unit):
        v = 10.0 ** e
        return (f"{v:g} {unit}" if 1e-3 <= v <= 1e4 else f"1e{e} {unit}").strip()

    # "mitsuba 3.9.1 scalar_spectral 4096 spp"
    _, version, variant, ref_spp, _ = (reference_name.split() + [""] * 5)[:5]
    title = (f"Renderer time to error: mean CIEDE2000 against Mitsuba {version} "
             f"at {ref_spp} spp")
    out = [
        '<svg xmlns="http://www.w3.org/2000/svg" width="1000" height="520" '
        'font-family="Helvetica, Arial, sans-serif" font-size="12">',
        '<rect width="100%" height="100%" fill="#ffffff"/>',
        f'<text x="500" y="28" font-size="16" text-anchor="middle" fill="#222">{esc(title)}</text>',
        f'<rect x="{x0}" y="{y0}" width="{x1 - x0}" height="{y1 - y0}" fill="#fafafa" stroke="#999"/>',
    ]
    for e in range(tx[0], tx[1] + 1):
        x = px(10.0 ** e)
        out.append(f'<line x1="{x:.1f}" y1="{y0}" x2="{x:.1f}" y2="{y1}" stroke="#ddd"/>'
                   f'<text x="{x:.1f}" y="{y1 + 16}" text-anchor="middle" fill="#444">'
                   f'{label(e, "s")}</text>')
    for e in range(ty[0], ty[1] + 1):
        y = py(10.0 ** e)
        out.append(f'<line x1="{x0}" y1="{y:.1f}" x2="{x1}" y2="{y:.1f}" stroke="#eee"/>'
                   f'<text x="{x0 - 6}" y="{y + 4:.1f}" text-anchor="end" fill="#444">'
                   f'{label(e, "")}</text>')
    # The target's label at the left end of its line, where the curves (which
    # fall with time) do not reach it.
    yt = py(TARGET_DE00)
    target_text = f"target {TARGET_DE00}"
    target_box = (x0 + 4, yt - 15, x0 + 8 + 6 * len(target_text), yt - 2)
    out.append(f'<line x1="{x0}" y1="{yt:.1f}" x2="{x1}" y2="{yt:.1f}" stroke="#d62728" '
               f'stroke-dasharray="4 3"/><text x="{x0 + 6}" y="{yt - 4:.1f}" fill="#d62728" '
               f'font-size="10">{target_text}</text>')
    out.append(f'<text x="{(x0 + x1) / 2}" y="{y1 + 34}" text-anchor="middle" fill="#222">'
               'wall time (Mitsuba: mi.render alone; tristim: its render alone)</text>')
    out.append(f'<text transform="translate(30,{(y0 + y1) / 2}) rotate(-90)" '
               'text-anchor="middle" fill="#222">mean CIEDE2000 over pixels (D65 white)</text>')
    scenes = list(dict.fromkeys(r.scene for r in good))
    legend_y = y0 + 20
    # Every line runs through the same sample counts, left to right; only the
    # top one (the highest error at its last count) names its two ends, where
    # no other line crowds the labels.
    lines = {(r.scene, r.renderer) for r in good}
    top_line = max(lines, key=lambda k: max((r for r in good if (r.scene, r.renderer) == k),
                                            key=lambda r: r.spp).mean_de00)
    spp_labels = []  # (x, y, radius, text, font size)
    points = [target_box]
    for i, name in enumerate(scenes):
        colour_ = COLOURS[i % len(COLOURS)]
        shown_name = SCENE_LABELS.get(name, name)
        for renderer, dash in (("mitsuba", "6 4"), ("tristim", "")):
            line = sorted((r for r in good if r.scene == name and r.renderer == renderer),
                          key=lambda r: r.spp)
            if not line:
                continue
            xy = [(px(r.seconds), py(r.mean_de00)) for r in line]
            points += [(x - 4, y - 4, x + 4, y + 4) for x, y in xy]
            # The segments between the points, as thin boxes, so that a label
            # does not sit on a line.
            for (ax, ay), (bx, by) in zip(xy, xy[1:]):
                steps = max(1, int(math.hypot(bx - ax, by - ay) / 6))
                for k in range(1, steps):
                    cx, cy = ax + (bx - ax) * k / steps, ay + (by - ay) * k / steps
                    points.append((cx - 1, cy - 1, cx + 1, cy + 1))
            dash_attr = f' stroke-dasharray="{dash}"' if dash else ""
            pts = " ".join(f"{x:.1f},{y:.1f}" for x, y in xy)
            out.append(f'<polyline points="{pts}" fill="none" stroke="{colour_}" '
                       f'stroke-width="1.5"{dash_attr}/>')
            for r, (x, y) in zip(line, xy):
                fill = colour_ if renderer == "tristim" else "#ffffff"
                out.append(
                    f'<circle cx="{x:.1f}" cy="{y:.1f}" r="4" '
                    f'fill="{fill}" stroke="{colour_}" stroke-width="1.5"><title>'
                    f'{esc(shown_name)}, {renderer}, {r.spp} spp: {r.seconds:.2f} s, mean ΔE00 '
                    f'{r.mean_de00:.3f}</title></circle>')
            if (name, renderer) == top_line:
                for r, (x, y) in ((line[0], xy[0]), (line[-1], xy[-1])):
                    spp_labels.append((x, y, 4, f"{r.spp} spp", 9))
            out.append(f'<line x1="664" y1="{legend_y - 4}" x2="694" y2="{legend_y - 4}" '
                       f'stroke="{colour_}" stroke-width="1.5"{dash_attr}/>'
                       f'<circle cx="679" cy="{legend_y - 4}" r="4" fill="'
                       f'{colour_ if renderer == "tristim" else "#ffffff"}" stroke="{colour_}" '
                       f'stroke-width="1.5"/><text x="702" y="{legend_y}" fill="#222">'
                       f'{esc(shown_name)}: {"tristim" if renderer == "tristim" else "Mitsuba"}'
                       '</text>')
            legend_y += 20
    for (x, y, anchor), (_, _, _, text, size) in zip(
            place_labels(spp_labels, points, (x0 + 2, y0 + 2, x1 - 2, y1 - 2)), spp_labels):
        out.append(f'<text x="{x:.1f}" y="{y:.1f}" font-size="{size}" fill="#666" '
                   f'text-anchor="{anchor}">{text}</text>')
    spps = sorted({r.spp for r in good})
    notes = [f"spp {', '.join(map(str, spps))}, left to right on every line",
             f"Mitsuba {version} {variant} (hollow, dashed)",
             "tristim (filled, solid)" + (f": {' '.join(extra)}" if extra else ""),
             (f"{threads} threads; " if threads else "") + "python-check/render_compare.py"]
    for note in notes:
        legend_y += 6
        out.append(f'<text x="664" y="{legend_y}" font-size="10" fill="#666">{esc(note)}</text>')
        legend_y += 10
    out.append("</svg>")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def esc(s: str) -> str:
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


# ---------------------------------------------------------------------------
# Feature scenes


def features(args, tristim: Tristim, scenes: list[str]) -> int:
    spp = args.feature_spp
    print(f"Mitsuba {mi.__version__} {VARIANT}; {tristim_version(tristim.binary)} "
          f"({tristim.binary}){' ' + ' '.join(tristim.extra) if tristim.extra else ''}")
    print(f"feature scenes at {spp} spp against Mitsuba at {args.reference_spp} spp; "
          "ΔE00 = mean CIEDE2000 over pixels; RGB ratio = tristim's mean RGB / the reference's")
    b = args.block
    print(f"ΔE00 {b}×{b}: the same on {b}×{b}-pixel block means (noise / {b})")
    print(f"{'scene':30s} {'ΔE00: Mitsuba':>13s} {'tristim':>8s} {f'{b}×{b}: Mitsuba':>13s} "
          f"{'tristim':>8s}  {'RGB ratio tristim/reference':27s}  {'reference mean RGB':24s}"
          "  seconds (Mitsuba, tristim)")
    mitsuba_failed = False
    ok, failed = [], []
    with tempfile.TemporaryDirectory(prefix="render-compare-") as tmp:
        for path in scenes:
            name = scene_name(path)
            try:
                scene = load_mitsuba(path, args.define)
            except CompareError as e:
                print(f"{name:32s} Mitsuba error: {e}")
                mitsuba_failed = True
                continue
            ref, _, _ = reference(path, scene, args.reference_spp, args.define,
                                  args.refresh_reference)
            ref_lab, ref_block_lab = lab(ref), lab(block_means(ref, b))
            mi_s, img = render_mitsuba(scene, spp, args.seed)
            mi_de = mean_de00(img, ref_lab)
            mi_block = mean_de00(block_means(img, b), ref_block_lab)
            head = f"{name:30s} {mi_de:13.3f}"
            try:
                t_s, _, ours = tristim.render(path, spp, args.seed,
                                              os.path.join(tmp, name + ".exr"))
                if ours.shape != ref.shape:
                    raise CompareError(f"image is {ours.shape[1]}×{ours.shape[0]}, "
                                       f"Mitsuba's {ref.shape[1]}×{ref.shape[0]}")
            except CompareError as e:
                print(f"{head} {'error':>8s} {mi_block:13.3f}  {e}")
                failed.append(name)
                continue
            save_image(args, ours, f"{name}-tristim-{spp}spp.exr")
            ratio = mean_rgb(ours) / mean_rgb(ref)
            ours_block = mean_de00(block_means(ours, b), ref_block_lab)
            print(f"{head} {mean_de00(ours, ref_lab):8.3f} {mi_block:13.3f} {ours_block:8.3f}  "
                  f"{fmt_rgb(ratio):27s}  {fmt_rgb(mean_rgb(ref)):24s}  {mi_s:.2f}, {t_s:.2f}")
            ok.append(name)
    print(f"\ntristim rendered {len(ok)} of {len(ok) + len(failed)} feature scenes"
          + (f"; failed: {', '.join(failed)}" if failed else ""))
    return 1 if mitsuba_failed else 0


# ---------------------------------------------------------------------------


def save_image(args, image: np.ndarray, filename: str) -> None:
    if args.save_images:
        os.makedirs(args.save_images, exist_ok=True)
        write_exr(os.path.join(args.save_images, filename), image)


def parse_spp(text: str) -> list[int]:
    try:
        spps = [int(s) for s in text.split(",") if s.strip()]
    except ValueError:
        raise CompareError(f"--spp {text!r}: expected a comma-separated list of integers") from None
    if not spps or any(s <= 0 for s in spps):
        raise CompareError(f"--spp {text!r}: expected positive sample counts")
    return spps


def parse_define(text: str) -> tuple[str, str]:
    name, sep, value = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(f"{text!r}: expected NAME=VALUE")
    return name, value


def main() -> int:
    global VARIANT
    parser = argparse.ArgumentParser(
        description="Render Mitsuba scenes with Mitsuba 3 and tristim and compare them "
                    "(see the module docstring).")
    parser.add_argument("--features", action="store_true",
                        help="render the feature scenes (python-check/scenes/features) instead "
                             "of the time-to-error curves")
    parser.add_argument("--scenes", default=None,
                        help="comma-separated scene names or paths (default: "
                             f"{DEFAULT_SCENES}; with --features, every feature scene)")
    parser.add_argument("--spp", default="4,8,16,32,64,128",
                        help="comma-separated samples per pixel of the time-to-error curves")
    parser.add_argument("--feature-spp", type=int, default=128,
                        help="samples per pixel of the feature renders (default 128)")
    parser.add_argument("--reference-spp", type=int, default=1024,
                        help="samples per pixel of Mitsuba's reference (default 1024)")
    parser.add_argument("--refresh-reference", action="store_true",
                        help="render the reference again even if cached")
    parser.add_argument("--block", type=int, default=8,
                        help="also compare the images averaged over BLOCK × BLOCK pixel tiles, "
                             "where noise is BLOCK times smaller and a bias stands out "
                             "(default 8)")
    parser.add_argument("--threads", type=int, default=None,
                        help="threads for both renderers (default: every core)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the test renders")
    parser.add_argument("--repeat", type=int, default=1,
                        help="render each case this many times, the two renderers taking turns, "
                             "and keep each one's fastest")
    parser.add_argument("--tristim", default=None,
                        help="the tristim binary (default: $TRISTIM, else built with "
                             "cargo build --release)")
    parser.add_argument("--tristim-arg", action="append", default=[], metavar="ARG",
                        help="an extra argument for every `tristim render`, e.g. "
                             "--tristim-arg=--wavelengths=8 (write it with '='); repeatable")
    parser.add_argument("-D", "--define", action="append", default=[], type=parse_define,
                        metavar="NAME=VALUE",
                        help="a scene parameter for both renderers, as mitsuba -D")
    parser.add_argument("--variant", default=VARIANT, choices=["scalar_spectral", "scalar_rgb"],
                        help="Mitsuba's variant (default %(default)s); compare scalar_rgb with "
                             "tristim's RGB transport, --tristim-arg=--wavelengths=rgb")
    parser.add_argument("--csv", default=CSV_OUT, help="time-to-error CSV (default: %(default)s)")
    parser.add_argument("--svg", default=SVG_OUT, help="time-to-error chart (default: %(default)s)")
    parser.add_argument("--from-csv", nargs="?", const=CSV_OUT, default=None, metavar="FILE",
                        help="redraw the time-to-error chart (--svg) from a CSV this program "
                             "wrote (default: %(const)s), rendering nothing")
    parser.add_argument("--no-output", action="store_true",
                        help="print only; write neither the CSV nor the chart")
    parser.add_argument("--save-images", metavar="DIR", default=None,
                        help="also keep every test render as EXR in DIR")
    args = parser.parse_args()
    args.define = dict(args.define)
    if args.from_csv:
        try:
            rows, reference_name, extra, threads = read_csv(args.from_csv)
        except CompareError as e:
            print(f"render_compare: error: {e}", file=sys.stderr)
            return 1
        write_svg(args.svg, rows, reference_name, extra, threads)
        print(f"wrote {shown(args.svg)} from {shown(args.from_csv)}")
        return 0
    VARIANT = args.variant
    load_renderers()
    if args.no_output:
        args.csv = args.svg = None
    try:
        if min(args.reference_spp, args.feature_spp, args.repeat, args.block) <= 0:
            raise CompareError("--reference-spp, --feature-spp, --repeat and --block must be "
                               "positive")
        if args.threads is not None:
            if args.threads <= 0:
                raise CompareError("--threads must be positive")
            global RENDER_THREADS
            RENDER_THREADS = args.threads
        if not args.features:
            parse_spp(args.spp)
        tristim = Tristim(tristim_binary(args.tristim), args.threads, args.tristim_arg,
                          args.define)
        if args.features:
            names = args.scenes or ",".join(
                sorted(scene_name(f) for f in os.listdir(FEATURES) if f.endswith(".xml")))
            return features(args, tristim, resolve_scenes(names, FEATURES))
        return time_to_error(args, tristim, resolve_scenes(args.scenes or DEFAULT_SCENES, SCENES))
    except CompareError as e:
        print(f"render_compare: error: {e}", file=sys.stderr)
        return 2
    except subprocess.CalledProcessError as e:
        print(f"render_compare: error: {' '.join(e.cmd)} failed with exit status {e.returncode}",
              file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
