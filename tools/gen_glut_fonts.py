#!/usr/bin/env python3
"""Generate glut/src/fonts_gen.rs: GLUT's bitmap and stroke fonts from font sources Debian
ships, so no glyph is typed by hand.

Bitmap fonts come from the X11 PCF fonts of xfonts-base (misc-fixed 8x13, 9x15) and
xfonts-75dpi (Adobe Times Roman 10/24, Helvetica 10/12/18), ISO 8859-1 encodings, the fonts
GLUT's bitmap fonts were made from. Stroke fonts come from the Hershey Roman Simplex font of
hershey-fonts-data (rowmans.jhf), scaled to GLUT's stroke units (a cap height of 100 units:
Hershey Simplex caps are 21 units, baseline at Hershey y = 9); GLUT_STROKE_MONO_ROMAN is the
same glyphs centred in a fixed 104.76-unit advance.

Run: apt-get install xfonts-base xfonts-75dpi hershey-fonts-data; python3 tools/gen_glut_fonts.py
"""

import gzip
import os
import struct
import sys

MISC = "/usr/share/fonts/X11/misc"
DPI75 = "/usr/share/fonts/X11/75dpi"
HERSHEY = "/usr/share/hershey-fonts/rowmans.jhf"
OUT = os.path.join(os.path.dirname(__file__), "..", "glut", "src", "fonts_gen.rs")

BITMAP_FONTS = [
    ("BITMAP_9_BY_15", "9x15", f"{MISC}/9x15-ISO8859-1.pcf.gz"),
    ("BITMAP_8_BY_13", "8x13", f"{MISC}/8x13-ISO8859-1.pcf.gz"),
    ("BITMAP_TIMES_ROMAN_10", "-adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1", f"{DPI75}/timR10-ISO8859-1.pcf.gz"),
    ("BITMAP_TIMES_ROMAN_24", "-adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1", f"{DPI75}/timR24-ISO8859-1.pcf.gz"),
    ("BITMAP_HELVETICA_10", "-adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1", f"{DPI75}/helvR10-ISO8859-1.pcf.gz"),
    ("BITMAP_HELVETICA_12", "-adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1", f"{DPI75}/helvR12-ISO8859-1.pcf.gz"),
    ("BITMAP_HELVETICA_18", "-adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1", f"{DPI75}/helvR18-ISO8859-1.pcf.gz"),
]

PCF_ACCELERATORS = 1 << 1
PCF_METRICS = 1 << 2
PCF_BITMAPS = 1 << 3
PCF_BDF_ENCODINGS = 1 << 5
PCF_BDF_ACCELERATORS = 1 << 8


class Table:
    def __init__(self, data, offset):
        self.data = data
        self.pos = offset
        (self.format,) = struct.unpack_from("<I", data, offset)
        self.pos += 4
        self.big = bool(self.format & 4)

    def _u(self, fmt, n):
        v = struct.unpack_from((">" if self.big else "<") + fmt, self.data, self.pos)[0]
        self.pos += n
        return v

    def i32(self):
        return self._u("i", 4)

    def i16(self):
        return self._u("h", 2)

    def u16(self):
        return self._u("H", 2)

    def u8(self):
        v = self.data[self.pos]
        self.pos += 1
        return v


def parse_pcf(path):
    data = gzip.open(path).read()
    assert data[:4] == b"\x01fcp", path
    (count,) = struct.unpack_from("<I", data, 4)
    toc = {}
    for k in range(count):
        ty, fmt, size, off = struct.unpack_from("<IIII", data, 8 + 16 * k)
        toc[ty] = off
    # Metrics.
    t = Table(data, toc[PCF_METRICS])
    metrics = []
    if t.format & 0x100:
        n = t.i16()
        for _ in range(n):
            lsb, rsb, width, asc, desc = (t.u8() - 0x80 for _ in range(5))
            metrics.append((lsb, rsb, width, asc, desc))
    else:
        n = t.i32()
        for _ in range(n):
            lsb, rsb, width, asc, desc, _attr = (t.i16() for _ in range(6))
            metrics.append((lsb, rsb, width, asc, desc))
    # Bitmaps.
    t = Table(data, toc[PCF_BITMAPS])
    n = t.i32()
    offsets = [t.i32() for _ in range(n)]
    sizes = [t.i32() for _ in range(4)]
    pad = 1 << (t.format & 3)
    msb_bit = bool(t.format & 8)
    unit = 1 << ((t.format >> 4) & 3)
    base = t.pos
    blob = data[base : base + sizes[t.format & 3]]
    # Encodings.
    t = Table(data, toc[PCF_BDF_ENCODINGS])
    min2, max2, min1, max1, _default = t.i16(), t.i16(), t.i16(), t.i16(), t.i16()
    enc = {}
    for b1 in range(min1, max1 + 1):
        for b2 in range(min2, max2 + 1):
            g = t.u16()
            if g != 0xFFFF:
                enc[(b1 << 8) | b2] = g
    # Font ascent/descent.
    t = Table(data, toc.get(PCF_BDF_ACCELERATORS, toc.get(PCF_ACCELERATORS)))
    for _ in range(8):
        t.u8()
    font_ascent, font_descent = t.i32(), t.i32()

    byte_big = bool(Table(data, toc[PCF_BITMAPS]).format & 4)

    def glyph_rows(g):
        lsb, rsb, width, asc, desc = metrics[g]
        w, h = rsb - lsb, asc + desc
        stride = ((w + 7) // 8 + pad - 1) // pad * pad
        rows = []
        for y in range(h):
            row = bytearray((w + 7) // 8)
            for x in range(w):
                byte_index = offsets[g] + y * stride + x // 8
                if unit > 1 and not byte_big:
                    # Bytes of each scan unit are stored least significant first.
                    byte_index = byte_index - byte_index % unit + (unit - 1 - byte_index % unit)
                b = blob[byte_index]
                bit = (b >> (7 - x % 8)) & 1 if msb_bit else (b >> (x % 8)) & 1
                if bit:
                    row[x // 8] |= 0x80 >> (x % 8)
            rows.append(bytes(row))
        return rows

    glyphs = {}
    for code in range(256):
        g = enc.get(code)
        if g is None:
            continue
        lsb, rsb, width, asc, desc = metrics[g]
        rows = glyph_rows(g)
        glyphs[code] = (rsb - lsb, asc + desc, -lsb, desc, width, rows)
    return font_ascent + font_descent, glyphs


def parse_jhf(path):
    glyphs = []
    text = open(path).read().splitlines()
    i = 0
    buf = ""
    while i < len(text):
        line = text[i]
        i += 1
        n = int(line[5:8])
        body = line[8:]
        while len(body) < 2 * n and i < len(text):
            body += text[i]
            i += 1
        left, right = ord(body[0]) - ord("R"), ord(body[1]) - ord("R")
        strokes, cur = [], []
        for k in range(1, n):
            a, b = body[2 * k], body[2 * k + 1]
            if a == " " and b == "R":
                if cur:
                    strokes.append(cur)
                cur = []
            else:
                cur.append((ord(a) - ord("R"), ord(b) - ord("R")))
        if cur:
            strokes.append(cur)
        glyphs.append((left, right, strokes))
    return glyphs


def main():
    scale = 100.0 / 21.0
    out = ["// Generated by tools/gen_glut_fonts.py from Debian's xfonts-base, xfonts-75dpi and",
           "// hershey-fonts-data; do not edit.",
           "#![allow(clippy::all)]",
           "",
           "use crate::fonts::{BitmapFont, BitmapGlyph, StrokeFont, StrokeGlyph};",
           ""]
    for ident, xname, path in BITMAP_FONTS:
        height, glyphs = parse_pcf(path)
        bits = bytearray()
        entries = []
        for code in range(256):
            if code not in glyphs:
                entries.append("None")
                continue
            w, h, xo, yo, adv, rows = glyphs[code]
            off = len(bits)
            # GLUT's glBitmap wants rows bottom-up.
            for r in reversed(rows):
                bits += r
            entries.append(f"Some(BitmapGlyph {{ w: {w}, h: {h}, xorig: {xo}, yorig: {yo}, advance: {adv}, off: {off} }})")
        out.append(f"static {ident}_BITS: [u8; {len(bits)}] = [{', '.join(str(b) for b in bits)}];")
        out.append(f"pub static {ident}: BitmapFont = BitmapFont {{")
        out.append(f"    name: {xname!r},".replace("'", '"'))
        out.append(f"    height: {height},")
        out.append(f"    bits: &{ident}_BITS,")
        out.append("    glyphs: [")
        for e in entries:
            out.append(f"        {e},")
        out.append("    ],")
        out.append("};")
        out.append("")
    hershey = parse_jhf(HERSHEY)
    assert len(hershey) == 96, len(hershey)
    points = []
    strokes = []
    glyph_entries = []
    for left, right, st in hershey:
        s0 = len(strokes)
        for s in st:
            p0 = len(points)
            for (x, y) in s:
                points.append(((x - left) * scale, (9 - y) * scale))
            strokes.append((p0, len(s)))
        glyph_entries.append(((right - left) * scale, s0, len(st)))
    out.append(f"static STROKE_POINTS: [[f32; 2]; {len(points)}] = [{', '.join(f'[{x:.4f}, {y:.4f}]' for x, y in points)}];")
    out.append(f"static STROKE_STROKES: [(u32, u32); {len(strokes)}] = [{', '.join(f'({a}, {b})' for a, b in strokes)}];")
    for ident, mono in [("STROKE_ROMAN", False), ("STROKE_MONO_ROMAN", True)]:
        out.append(f"pub static {ident}: StrokeFont = StrokeFont {{")
        out.append(f"    height: {119.05 + 33.33:.2f},")
        out.append(f"    mono: {'true' if mono else 'false'},")
        out.append("    points: &STROKE_POINTS,")
        out.append("    strokes: &STROKE_STROKES,")
        out.append("    glyphs: [")
        for adv, s0, n in glyph_entries:
            out.append(f"        StrokeGlyph {{ advance: {adv:.4f}, first: {s0}, count: {n} }},")
        out.append("    ],")
        out.append("};")
        out.append("")
    open(OUT, "w").write("\n".join(out) + "\n")
    print(f"wrote {OUT}")


if __name__ == "__main__":
    sys.exit(main())
