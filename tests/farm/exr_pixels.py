#!/usr/bin/env python3
"""The pixel data of furgather's EXR files, read without OpenEXR, for the farm test.

  exr_pixels.py check FILE...      each file is a complete EXR: every chunk is present and
                                   decompresses to its full size (exit 1 naming the first that
                                   is not)
  exr_pixels.py same A B           A and B hold the same channels and the same pixels to the
                                   bit (exit 1 naming the first differing scan line)

The header is not compared: furgather writes its timings there. furgather writes scan-line
files with ZIP compression (16 lines a chunk, exr_writer.cpp) or none; a chunk that ZIP would
not shrink is stored raw. The decompressed chunk is compared as it is (byte-reordered and
delta-coded), a one-to-one image of the pixel bits, so equal chunks are equal pixels.
"""

import struct
import sys
import zlib

LINES_PER_CHUNK = {0: 1, 2: 1, 3: 16}  # NO, ZIPS, ZIP compression
BYTES = {0: 4, 1: 2, 2: 4}  # UINT, HALF, FLOAT


class BadExr(Exception):
    pass


def read_header(data, name):
    if data[:4] != b"\x76\x2f\x31\x01":
        raise BadExr(f"{name}: not an OpenEXR file")
    if data[5] & 0x02 or data[5] & 0x08:
        raise BadExr(f"{name}: tiled or multi-part (furgather writes scan lines)")
    pos, attrs = 8, {}
    while True:
        end = data.index(b"\0", pos)
        key = data[pos:end].decode()
        pos = end + 1
        if not key:
            return attrs, pos
        end = data.index(b"\0", pos)
        kind = data[pos:end].decode()
        (size,) = struct.unpack_from("<i", data, end + 1)
        attrs[key] = (kind, data[end + 5:end + 5 + size])
        pos = end + 5 + size


def channels_of(raw):
    out, pos = [], 0
    while raw[pos] != 0:
        end = raw.index(b"\0", pos)
        name = raw[pos:end].decode()
        ptype, _, _, xs, ys = struct.unpack_from("<iB3sii", raw, end + 1)
        if (xs, ys) != (1, 1):
            raise BadExr(f"channel {name} is subsampled")
        out.append((name, ptype))
        pos = end + 1 + 16
    return out


def scan_lines(path):
    """(channels, [(y, decompressed bytes)]) of a scan-line file; BadExr if incomplete."""
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        raise BadExr(f"{path}: {e.strerror}")
    try:
        attrs, pos = read_header(data, path)
        chans = channels_of(attrs["channels"][1])
        compression = attrs["compression"][1][0]
        xmin, ymin, xmax, ymax = struct.unpack("<iiii", attrs["dataWindow"][1])
        if compression not in LINES_PER_CHUNK:
            raise BadExr(f"{path}: compression {compression} (furgather writes ZIP)")
        lines = LINES_PER_CHUNK[compression]
        width, height = xmax - xmin + 1, ymax - ymin + 1
        row = width * sum(BYTES[t] for _, t in chans)
        count = -(-height // lines)
        offsets = struct.unpack_from(f"<{count}Q", data, pos)
        chunks = []
        for i, off in enumerate(offsets):
            if off == 0 or off + 8 > len(data):
                raise BadExr(f"{path}: chunk {i} missing (offset {off}, file {len(data)} bytes)")
            y, size = struct.unpack_from("<ii", data, off)
            body = data[off + 8:off + 8 + size]
            if len(body) != size:
                raise BadExr(f"{path}: chunk {i} truncated ({len(body)} of {size} bytes)")
            n = min(lines, ymax - y + 1) * row
            pixels = body if size == n else zlib.decompress(body)
            if len(pixels) != n:
                raise BadExr(f"{path}: chunk {i} holds {len(pixels)} bytes, expected {n}")
            chunks.append((y, pixels))
        return (chans, (xmin, ymin, xmax, ymax)), chunks
    except (KeyError, IndexError, ValueError, struct.error, zlib.error) as e:
        raise BadExr(f"{path}: broken EXR ({type(e).__name__}: {e})")


def main(argv):
    try:
        if len(argv) >= 2 and argv[0] == "check":
            for p in argv[1:]:
                scan_lines(p)
            return 0
        if len(argv) == 3 and argv[0] == "same":
            (la, ca), (lb, cb) = scan_lines(argv[1]), scan_lines(argv[2])
            if la != lb:
                print(f"{argv[1]} and {argv[2]}: different channels or windows: {la} vs {lb}")
                return 1
            for (ya, pa), (yb, pb) in zip(ca, cb):
                if ya != yb or pa != pb:
                    print(f"{argv[1]} and {argv[2]}: pixels differ in the chunk at line {ya}")
                    return 1
            return 0
    except BadExr as e:
        print(e)
        return 1
    print("usage: exr_pixels.py check FILE... | same A B", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
