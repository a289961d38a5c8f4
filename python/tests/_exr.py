"""A minimal OpenEXR reader for the render tests: single-part scan-line or
tiled images (one level) of HALF or FLOAT channels, uncompressed, RLE, ZIPS
or ZIP, which is what ``tristim render`` writes (the exr crate's
FAST_LOSSLESS: RLE in 64 × 64 tiles). Written from the OpenEXR file layout
(openexr.com, "OpenEXR File Layout" and "Technical Introduction"); enough for
comparing the CLI's output with the package's, nothing more.
"""

from __future__ import annotations

import struct
import zlib

import numpy as np

_COMPRESSION = {0: "none", 1: "rle", 2: "zips", 3: "zip"}
_LINES = {"none": 1, "rle": 1, "zips": 1, "zip": 16}
_DTYPE = {1: np.float16, 2: np.float32}


def _attributes(data: bytes, pos: int):
    attrs = {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        pos = end + 1
        end = data.index(b"\0", pos)
        kind = data[pos:end].decode()
        pos = end + 1
        (size,) = struct.unpack_from("<i", data, pos)
        pos += 4
        attrs[name] = (kind, data[pos:pos + size])
        pos += size
    return attrs, pos + 1


def _channels(raw: bytes):
    out, pos = [], 0
    while raw[pos] != 0:
        end = raw.index(b"\0", pos)
        name = raw[pos:end].decode()
        pixel_type, _, _, xs, ys = struct.unpack_from("<iB3sii", raw, end + 1)
        if pixel_type not in _DTYPE or xs != 1 or ys != 1:
            raise ValueError(f"channel {name}: unsupported pixel type or sampling")
        out.append((name, pixel_type))
        pos = end + 1 + 16
    return out


def _unrle(data: bytes, size: int) -> bytes:
    out = bytearray()
    i = 0
    while i < len(data):
        n = struct.unpack_from("<b", data, i)[0]
        i += 1
        if n < 0:
            out += data[i:i - n]
            i -= n
        else:
            out += data[i:i + 1] * (n + 1)
            i += 1
    if len(out) != size:
        raise ValueError(f"RLE block of {len(out)} bytes, expected {size}")
    return bytes(out)


def _unpredict(data: bytes) -> bytes:
    t = np.frombuffer(data, np.uint8).astype(np.int32)
    t = (np.cumsum(np.concatenate([[t[0]], t[1:] - 128])) & 0xFF).astype(np.uint8)
    half = (len(t) + 1) // 2
    out = np.empty(len(t), np.uint8)
    out[0::2] = t[:half]
    out[1::2] = t[half:]
    return out.tobytes()


def _decode(block: bytes, compression: str, size: int) -> bytes:
    if len(block) >= size or compression == "none":
        return block
    if compression == "rle":
        return _unpredict(_unrle(block, size))
    return _unpredict(zlib.decompress(block))


def read_exr(path: str) -> dict[str, np.ndarray]:
    """Every channel of ``path`` as a float64 array (height, width)."""
    data = open(path, "rb").read()
    magic, version = struct.unpack_from("<ii", data, 0)
    if magic != 20000630:
        raise ValueError(f"{path}: not an OpenEXR file")
    tiled = bool(version & 0x200)
    if version & 0x1800:
        raise ValueError(f"{path}: multi-part or deep images are not supported")
    attrs, pos = _attributes(data, 8)
    channels = sorted(_channels(attrs["channels"][1]))
    compression = _COMPRESSION.get(attrs["compression"][1][0])
    if compression is None:
        raise ValueError(f"{path}: compression {attrs['compression'][1][0]} is not supported")
    x0, y0, x1, y1 = struct.unpack("<iiii", attrs["dataWindow"][1])
    width, height = x1 - x0 + 1, y1 - y0 + 1
    images = {name: np.zeros((height, width)) for name, _ in channels}
    if tiled:
        tw, th, mode = struct.unpack("<IIB", attrs["tiles"][1])
        if mode & 0xF != 0:
            raise ValueError(f"{path}: mip or rip levels are not supported")
        count = (-(-width // tw)) * (-(-height // th))
    else:
        lines = _LINES[compression]
        count = -(-height // lines)
    offsets = struct.unpack_from(f"<{count}Q", data, pos)
    for offset in offsets:
        if tiled:
            tx, ty, _, _, size = struct.unpack_from("<iiiii", data, offset)
            block = data[offset + 20:offset + 20 + size]
            bx, by = tx * tw, ty * th
            bw, bh = min(tw, width - bx), min(th, height - by)
        else:
            y, size = struct.unpack_from("<ii", data, offset)
            block = data[offset + 8:offset + 8 + size]
            bx, by = 0, y - y0
            bw, bh = width, min(lines, height - by)
        expected = sum(bw * bh * (2 if t == 1 else 4) for _, t in channels)
        raw = _decode(block, compression, expected)
        p = 0
        for row in range(bh):
            for name, t in channels:
                n = bw * (2 if t == 1 else 4)
                line = np.frombuffer(raw[p:p + n], _DTYPE[t]).astype(np.float64)
                images[name][by + row, bx:bx + bw] = line
                p += n
    return images
