"""PNG decoding (8-bit grey, RGB, RGBA; non-interlaced) with the standard library only,
and an exact pixel comparison of two images: identical or not, how many pixels differ,
the largest channel difference."""

import struct
import zlib

_CHANNELS = {0: 1, 2: 3, 4: 2, 6: 4}


def read_png(path):
    """(width, height, channels, rows) with rows a list of bytes objects (unfiltered)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG file" % path)
    pos, idat, header = 8, [], None
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if header is None:
        raise ValueError("%s: no IHDR" % path)
    width, height, depth, color, _, _, interlace = header
    if depth != 8 or color not in _CHANNELS or interlace:
        raise ValueError("%s: unsupported PNG (bit depth %d, colour type %d, interlace %d)"
                         % (path, depth, color, interlace))
    channels = _CHANNELS[color]
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    for y in range(height):
        start = y * (stride + 1)
        kind = raw[start]
        line = bytearray(raw[start + 1:start + 1 + stride])
        _unfilter(kind, line, prev, channels)
        rows.append(bytes(line))
        prev = line
    return width, height, channels, rows


def _unfilter(kind, line, prev, bpp):
    n = len(line)
    if kind == 0:
        return
    if kind == 1:
        for i in range(bpp, n):
            line[i] = (line[i] + line[i - bpp]) & 0xFF
    elif kind == 2:
        for i in range(n):
            line[i] = (line[i] + prev[i]) & 0xFF
    elif kind == 3:
        for i in range(n):
            left = line[i - bpp] if i >= bpp else 0
            line[i] = (line[i] + ((left + prev[i]) >> 1)) & 0xFF
    elif kind == 4:
        for i in range(n):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line[i] = (line[i] + pred) & 0xFF
    else:
        raise ValueError("bad PNG filter type %d" % kind)


def compare(path_a, path_b):
    """A dict: identical (bool), differing_pixels, pixels, max_channel_difference, and
    error (a string) when the images cannot be compared."""
    try:
        wa, ha, ca, ra = read_png(path_a)
        wb, hb, cb, rb = read_png(path_b)
    except (OSError, ValueError, zlib.error) as e:
        return {"identical": False, "error": str(e)}
    if (wa, ha) != (wb, hb):
        return {"identical": False, "error": "sizes differ: %dx%d vs %dx%d" % (wa, ha, wb, hb)}
    if ca != cb:
        return {"identical": False, "error": "channel counts differ: %d vs %d" % (ca, cb)}
    differing, worst = 0, 0
    for la, lb in zip(ra, rb):
        if la == lb:
            continue
        for x in range(0, len(la), ca):
            pa, pb = la[x:x + ca], lb[x:x + ca]
            if pa != pb:
                differing += 1
                worst = max(worst, max(abs(p - q) for p, q in zip(pa, pb)))
    return {"identical": differing == 0, "differing_pixels": differing, "pixels": wa * ha,
            "max_channel_difference": worst, "width": wa, "height": ha}
