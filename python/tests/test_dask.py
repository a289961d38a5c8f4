"""tristimulus inside Dask: a two-worker ``distributed.LocalCluster`` converts
a 4096 × 4096 sRGB image to CIELAB and a batch of spectra to XYZ with
``dask.array.map_blocks``, and the results equal the single-process ones
bit for bit.

The functions are pure, pickle by reference (the workers import the same
package), release the GIL and keep no state, so there is no scheduler of
ours: Dask's is used as it is. The timings are printed (``pytest -s`` shows
them); they are not asserted, since the machines are noisy.
"""

from __future__ import annotations

import time

import numpy as np
import pytest

da = pytest.importorskip("dask.array")
distributed = pytest.importorskip("distributed")

import tristimulus  # noqa: E402

#: The image: at least 4096 × 4096 pixels, as the issue asks; 16 chunks of 1024 rows.
SIZE = 4096
ROWS_PER_CHUNK = 1024
#: The spectral batch: 4096 spectra of 471 samples (360–830 nm at 1 nm).
SPECTRA = 4096
SHAPE = (360.0, 830.0, 1.0)


def srgb_to_lab(block):
    """One block's conversion, the same call the single-process code makes."""
    return tristimulus.XYZ_to_Lab(tristimulus.sRGB_to_XYZ(block))


def digest(block):
    """The first 8 bytes of a block's SHA-256, as an integer."""
    import hashlib

    return int.from_bytes(hashlib.sha256(np.ascontiguousarray(block).tobytes()).digest()[:8],
                          "little")


def spectra_to_xyz(block):
    return tristimulus.msds_to_XYZ(block, "CIE 1931 2 Degree Standard Observer", "D65",
                                   method="Integration", shape=SHAPE)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None, silence_logs=40)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def report(capsys, text):
    with capsys.disabled():
        print(f"\n[dask] {text}")


def test_an_image_converts_on_the_cluster_bit_for_bit(client, capsys):
    rgb = da.random.default_rng(16).random((SIZE, SIZE, 3), chunks=(ROWS_PER_CHUNK, SIZE, 3))
    pixels = rgb.compute(scheduler="synchronous")

    start = time.perf_counter()
    local = srgb_to_lab(pixels)
    one_process = time.perf_counter() - start

    lab = rgb.map_blocks(srgb_to_lab, dtype=np.float64)
    start = time.perf_counter()
    remote = lab.compute()
    cluster = time.perf_counter() - start

    assert remote.shape == (SIZE, SIZE, 3) and remote.dtype == np.float64
    assert np.array_equal(remote, local), "the cluster's Lab differs from the single process's"

    # The same work with only a digest of each block sent back: what the
    # cluster costs without the 384 MiB trip home.
    start = time.perf_counter()
    digests = rgb.map_blocks(lambda b: np.array([[[digest(srgb_to_lab(b))]]], dtype=np.uint64),
                             dtype=np.uint64, chunks=(1, 1, 1)).compute()
    digest_only = time.perf_counter() - start
    want = [digest(local[i:i + ROWS_PER_CHUNK]) for i in range(0, SIZE, ROWS_PER_CHUNK)]
    assert digests.ravel().tolist() == want
    report(capsys, f"{SIZE}x{SIZE} sRGB -> Lab: one process {one_process:.3f} s; two-worker "
                   f"cluster {cluster:.3f} s (generating the chunks on the workers and gathering "
                   f"{remote.nbytes / 2**20:.0f} MiB), {digest_only:.3f} s when each block "
                   "returns only its SHA-256")


def test_a_spectral_batch_converts_on_the_cluster_bit_for_bit(client, capsys):
    n_wavelengths = int(round((SHAPE[1] - SHAPE[0]) / SHAPE[2])) + 1
    # Reflectances in [0, 1), generated on the workers chunk by chunk (the
    # same numbers as a local compute, by dask's seeded generator).
    chunked = da.random.default_rng(17).random((SPECTRA, n_wavelengths),
                                               chunks=(SPECTRA // 8, n_wavelengths))
    batch = chunked.compute(scheduler="synchronous")

    start = time.perf_counter()
    local = spectra_to_xyz(batch)
    one_process = time.perf_counter() - start

    start = time.perf_counter()
    remote = chunked.map_blocks(spectra_to_xyz, dtype=np.float64,
                                chunks=(SPECTRA // 8, 3)).compute()
    cluster = time.perf_counter() - start

    assert remote.shape == (SPECTRA, 3)
    assert np.array_equal(remote, local), "the cluster's XYZ differs from the single process's"
    report(capsys, f"{SPECTRA} spectra x {n_wavelengths} -> XYZ: one process "
                   f"{one_process * 1e3:.1f} ms; two-worker cluster {cluster * 1e3:.1f} ms "
                   "(including generating the chunks on the workers)")
