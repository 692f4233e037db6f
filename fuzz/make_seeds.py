#!/usr/bin/env python3
"""Writes the seed corpora of fuzz/ (fuzz/corpus/<target>/) from the repository's scenes and
test data plus small hand-made inputs, among them the hostile cases of issue 15 scaled down so
that each runs in milliseconds: an include diamond, huge declared PLY and .serialized counts, a
zlib bomb, PNG/JPEG/EXR headers declaring 8192 x 8192.

`--hostile DIR` also writes the full-size inputs of issue 15's findings 1-3 (megabytes) into
DIR, to try by hand (`<target>_fuzzer DIR/<file>`); they are not seeds. Only the standard
library is used, so every file is reproducible from this script: run it from anywhere, then
commit what changed.
"""
import argparse
import os
import pathlib
import shutil
import struct
import zlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
CORPUS = ROOT / "fuzz" / "corpus"


def write(target, name, data):
    path = CORPUS / target / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data if isinstance(data, bytes) else data.encode())


def read(rel):
    return (ROOT / rel).read_bytes()


def bundle(main, files=(), overrides=()):
    """A scene bundle as fuzz/scene_bundle.h reads it."""
    out = b"".join(b"-D %s=%s\n" % (k.encode(), v.encode()) for k, v in overrides)
    out += main if isinstance(main, bytes) else main.encode()
    for name, data in files:
        out += b"\n--- " + name.encode() + b"\n" + (data if isinstance(data, bytes) else data.encode())
    return out


# ---------------------------------------------------------------------------------- meshes

TINY_PLY = (b"ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
            b"property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
            b"0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n")


def ply_binary(endian, with_normals_uv=True, quads=True):
    fmt = "<" if endian == "little" else ">"
    props = ["x", "y", "z"] + (["nx", "ny", "nz", "u", "v"] if with_normals_uv else [])
    header = "ply\nformat binary_%s_endian 1.0\ncomment made by fuzz/make_seeds.py\n" % endian
    header += "element vertex 4\n" + "".join("property float %s\n" % p for p in props)
    header += "element face %d\nproperty list uchar uint vertex_indices\nend_header\n" % (1 if quads else 2)
    body = b""
    for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
        body += struct.pack(fmt + "3f", x, y, 0)
        if with_normals_uv:
            body += struct.pack(fmt + "5f", 0, 0, 1, x, y)
    if quads:
        body += struct.pack(fmt + "B4I", 4, 0, 1, 2, 3)
    else:
        body += struct.pack(fmt + "B3I", 3, 0, 1, 2) + struct.pack(fmt + "B3I", 3, 0, 2, 3)
    return header.encode() + body


def ply_seeds():
    write("ply", "wing_margin.ply", read("scenes/meshes/wing.margin.ply"))
    write("ply", "ascii_quad.ply", TINY_PLY)
    write("ply", "binary_le_normals_uv.ply", ply_binary("little"))
    write("ply", "binary_be_triangles.ply", ply_binary("big", with_normals_uv=False, quads=False))
    write("ply", "double_int16_types.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
          b"property double y\nproperty double z\nproperty uchar red\nelement face 1\n"
          b"property list uint8 int16 vertex_indices\nelement edge 0\nproperty int a\nend_header\n" +
          struct.pack("<3dB", 0, 0, 0, 1) + struct.pack("<3dB", 1, 0, 0, 2) +
          struct.pack("<3dB", 0, 1, 0, 3) + struct.pack("<B3h", 3, 0, 1, 2))
    # Finding 16 and 3: counts far beyond the bytes present must be refused before allocating.
    write("ply", "huge_declared_counts.ply",
          b"ply\nformat binary_little_endian 1.0\nelement vertex 4294967295\nproperty float x\n"
          b"property float y\nproperty float z\nelement face 2147483647\n"
          b"property list uchar int vertex_indices\nend_header\n" + b"\0" * 24)
    write("ply", "huge_list_count.ply",
          b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          b"property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
          b"0 0 0\n1 0 0\n0 1 0\n4294967295 0 1 2\n")
    # Finding 2 at 1/50 scale: a header of many empty elements (the full one has 100,000).
    write("ply", "many_empty_elements.ply", many_empty_elements(2000))


def many_empty_elements(n):
    return (b"ply\nformat ascii 1.0\n" + b"".join(b"element e%d 0\n" % i for i in range(n)) +
            b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            b"element face 1\nproperty list uchar int vertex_indices\nend_header\n"
            b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")


def obj_seeds():
    write("obj", "dummy.obj", read("tests/data/scenes/meshes/dummy.obj"))
    write("obj", "cube.obj", read("tests/data/service/meshes/cube.obj"))
    write("obj", "uv_normals_quads.obj",
          "# positions, uvs, normals, a quad and a negative (relative) index\n"
          "o quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
          "vn 0 0 1\ns off\ng group\nusemtl none\nf 1/1/1 2/2/1 3/3/1 4/4/1\nf -4//1 -3//1 -2//1\n")
    # Finding 17: `v nan` and an index beyond int32.
    write("obj", "nan_and_big_index.obj", "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2147483648\n")
    write("obj", "missing_vertex.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\nf 0 1 2\nvt 1e39 0\n")


def serialized_shape(version, flags, positions, triangles, normals=None, uvs=None, name="mesh",
                     declared=None, level=9):
    """One shape: the uncompressed header and its zlib stream. `declared` overrides the counts."""
    double = bool(flags & 0x2000)
    f = "d" if double else "f"
    payload = struct.pack("<I", flags)
    if version == 4:
        payload += name.encode() + b"\0"
        nv, nt = declared or (len(positions), len(triangles))
        payload += struct.pack("<QQ", nv, nt)
    else:
        nv, nt = declared or (len(positions), len(triangles))
        payload += struct.pack("<QQ", nv, nt)
    for p in positions:
        payload += struct.pack("<3" + f, *p)
    for n in normals or ():
        payload += struct.pack("<3" + f, *n)
    for uv in uvs or ():
        payload += struct.pack("<2" + f, *uv)
    for t in triangles:
        payload += struct.pack("<3I", *t)
    return struct.pack("<HH", 0x041C, version) + zlib.compress(payload, level)


def serialized_file(version, shapes):
    out, offsets = b"", []
    for s in shapes:
        offsets.append(len(out))
        out += s
    entry = "<Q" if version == 4 else "<I"
    return out + b"".join(struct.pack(entry, o) for o in offsets) + struct.pack("<I", len(shapes))


QUAD = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
QUAD_TRIS = [(0, 1, 2), (0, 2, 3)]


def serialized_seeds():
    # The fuzzer takes the first byte as the shape index (mod 4).
    v4 = serialized_shape(4, 0x1000 | 0x0001 | 0x0002, QUAD, QUAD_TRIS, normals=[(0, 0, 1)] * 4,
                          uvs=[(0, 0), (1, 0), (1, 1), (0, 1)])
    write("serialized", "v4_normals_uvs.serialized", b"\0" + serialized_file(4, [v4]))
    v3 = serialized_shape(3, 0x2000 | 0x0010, QUAD, QUAD_TRIS)
    write("serialized", "v3_double_face_normals.serialized", b"\0" + serialized_file(3, [v3]))
    two = serialized_file(4, [v4, serialized_shape(4, 0x1000 | 0x0008, QUAD, QUAD_TRIS[:1], name="b",
                                                   normals=None)])
    write("serialized", "two_shapes_second.serialized", b"\1" + two)
    write("serialized", "no_dictionary.serialized", b"\0" + v4)
    # Finding 3: a header that claims 2^40 vertices over a few bytes of data.
    write("serialized", "huge_declared_counts.serialized",
          b"\0" + serialized_file(4, [serialized_shape(4, 0x1000, QUAD, QUAD_TRIS, declared=(1 << 40, 1 << 40))]))
    # Finding 3 at 1/100 scale: 1.6 MB of zero vertices deflated to ~2 kB (a zlib bomb).
    nv = 140000
    bomb_payload = struct.pack("<I", 0x1000) + b"bomb\0" + struct.pack("<QQ", nv, 1) + b"\0" * (12 * nv)
    bomb = struct.pack("<HH", 0x041C, 4) + zlib.compress(bomb_payload + struct.pack("<3I", 0, 1, 2), 9)
    write("serialized", "zlib_bomb_small.serialized", b"\0" + serialized_file(4, [bomb]))


# ---------------------------------------------------------------------------------- images

def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(width, height, bit_depth, color_type, rows, interlace=0, extra=b"", idat=None):
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, interlace)
    data = idat if idat is not None else zlib.compress(b"".join(b"\0" + r for r in rows), 9)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra + png_chunk(b"IDAT", data) +
            png_chunk(b"IEND", b""))


def adam7_rows(width, height, bytes_per_pixel, pixel):
    """Interlaced scanlines: the seven Adam7 passes of `pixel(x, y)` (bytes), each row filtered 0."""
    passes = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]
    rows = []
    for x0, y0, dx, dy in passes:
        xs = range(x0, width, dx)
        for y in range(y0, height, dy):
            if len(xs):
                rows.append(b"".join(pixel(x, y) for x in xs))
    return rows


def png_seeds():
    grey = [bytes((x * 60 + y * 10) & 255 for x in range(4)) for y in range(4)]
    write("png", "grey8_4x4.png", png(4, 4, 8, 0, grey, extra=png_chunk(b"sRGB", b"\0")))
    rgb = [bytes(v for x in range(3) for v in (x * 80, y * 80, 128)) for y in range(3)]
    write("png", "rgb8_3x3_gamma.png", png(3, 3, 8, 2, rgb, extra=png_chunk(b"gAMA", struct.pack(">I", 45455))))
    rgba16 = [b"".join(struct.pack(">4H", x * 30000, y * 30000, 65535, 32768) for x in range(2)) for y in range(2)]
    write("png", "rgba16_2x2.png", png(2, 2, 16, 6, rgba16))
    palette = png_chunk(b"PLTE", bytes((255, 0, 0, 0, 255, 0, 0, 0, 255))) + png_chunk(b"tRNS", b"\x80")
    write("png", "palette_4x2.png", png(4, 2, 8, 3, [bytes((0, 1, 2, 1)), bytes((2, 1, 0, 0))], extra=palette))
    write("png", "grey_alpha8_2x2.png", png(2, 2, 8, 4, [b"\x10\xff\x20\x80", b"\x30\x00\x40\xff"]))
    write("png", "grey1_8x2.png", png(8, 2, 1, 0, [b"\xa5", b"\x5a"]))
    write("png", "rgb8_interlaced_5x5.png",
          png(5, 5, 8, 2, adam7_rows(5, 5, 3, lambda x, y: bytes((x * 50, y * 50, 7))), interlace=1))
    # Finding 3: 8192 x 8192 declared (the texel limit), a few rows of data.
    write("png", "header_8192x8192.png", png(8192, 8192, 8, 2, [], idat=zlib.compress(b"\0" * (3 * 8192 + 1) * 2)))
    write("png", "header_65535x1.png", png(65535, 1, 16, 6, [], idat=zlib.compress(b"\0" * 8)))


def bmp(width, height, bits, rows_bottom_up, palette=b"", compression=0, declared=None):
    """A BMP (BITMAPFILEHEADER + BITMAPINFOHEADER): rows as given, each padded to 4 bytes."""
    data = b"".join(r + b"\0" * (-len(r) % 4) for r in rows_bottom_up)
    offset = 54 + len(palette)
    w, h = declared or (width, height)
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, bits, compression, len(data), 2835, 2835, len(palette) // 4, 0)
    return b"BM" + struct.pack("<IHHI", offset + len(data), 0, 0, offset) + info + palette + data


def bmp_hdr_seeds():
    write("bmp_hdr", "rgb24_3x2.bmp", bmp(3, 2, 24, [bytes((30, 20, 10, 0, 128, 0, 0, 0, 255)), bytes((50, 100, 200, 3, 2, 1, 90, 90, 90))]))
    write("bmp_hdr", "palette8_4x2.bmp", bmp(4, 2, 8, [bytes((0, 1, 2, 1)), bytes((2, 1, 0, 0))],
                                            palette=bytes((0, 0, 255, 0, 0, 255, 0, 0, 255, 0, 0, 0))))
    write("bmp_hdr", "rle8_4x2.bmp", bmp(4, 2, 8, [bytes((4, 1, 0, 0, 2, 0, 2, 2, 0, 1))],
                                         palette=bytes((0, 0, 255, 0, 0, 255, 0, 0)), compression=1))
    write("bmp_hdr", "rgba32_2x2.bmp", bmp(2, 2, 32, [bytes((1, 2, 3, 255, 4, 5, 6, 128)), bytes((7, 8, 9, 0, 10, 11, 12, 64))]))
    # The texel limit: 8192 x 8192 declared, one row of data.
    write("bmp_hdr", "header_8192x8192.bmp", bmp(1, 1, 24, [b"\0\0\0"], declared=(8192, 8192)))
    header = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n"
    write("bmp_hdr", "flat_2x1.hdr", header + b"-Y 1 +X 2\n" + bytes((128, 64, 32, 129, 200, 100, 10, 140)))
    # New-style run-length scanlines (width 8 to 32767): 2, 2, width, then each channel as runs
    # (count > 128: a run of count - 128 copies) and literals (count <= 128: that many bytes).
    line = bytes((2, 2, 0, 8)) + b"".join(bytes((136, v)) for v in (100, 50, 25, 130))
    write("bmp_hdr", "rle_8x2.hdr", header + b"-Y 2 +X 8\n" + line + bytes((2, 2, 0, 8)) +
          bytes((8,)) + bytes(range(8)) + bytes((136, 9, 136, 10, 136, 128)))
    write("bmp_hdr", "header_8192x8192.hdr", header + b"-Y 8192 +X 8192\n" + line)
    write("bmp_hdr", "rgbe_magic.hdr", b"#?RGBE\n\n-Y 1 +X 1\n" + bytes((1, 2, 3, 128)))


def jpeg_set_size(data, width, height, marker=0xC0):
    """The JPEG with its SOF0 frame size (and marker) replaced: a header declaring another size."""
    at = data.index(b"\xff\xc0")
    return data[:at + 1] + bytes((marker,)) + data[at + 2:at + 5] + struct.pack(">HH", height, width) + data[at + 9:]


def jpeg_seeds():
    colour = read("tests/data/textures/quadrants_16x16.jpg")
    grey = read("tests/data/textures/quadrants_grey_16x16.jpg")
    write("jpeg", "quadrants_16x16.jpg", colour)
    write("jpeg", "quadrants_grey_16x16.jpg", grey)
    write("jpeg", "progressive_marker.jpg", jpeg_set_size(colour, 16, 16, marker=0xC2))
    write("jpeg", "header_65500x65500.jpg", jpeg_set_size(colour, 65500, 65500))
    write("jpeg", "truncated.jpg", colour[: len(colour) // 2])


def exr_attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr(width, height, channels, pixel_type=1, rows=None, window=None, compression=0):
    """A scanline OpenEXR, uncompressed: channels (sorted names) of half (1) or float (2)."""
    x0, y0, x1, y1 = window or (0, 0, width - 1, height - 1)
    chlist = b"".join(c.encode() + b"\0" + struct.pack("<iB3xii", pixel_type, 0, 1, 1) for c in channels) + b"\0"
    header = struct.pack("<ii", 20000630, 2)
    header += exr_attribute("channels", "chlist", chlist)
    header += exr_attribute("compression", "compression", bytes((compression,)))
    header += exr_attribute("dataWindow", "box2i", struct.pack("<4i", x0, y0, x1, y1))
    header += exr_attribute("displayWindow", "box2i", struct.pack("<4i", x0, y0, x1, y1))
    header += exr_attribute("lineOrder", "lineOrder", b"\0")
    header += exr_attribute("pixelAspectRatio", "float", struct.pack("<f", 1))
    header += exr_attribute("screenWindowCenter", "v2f", struct.pack("<2f", 0, 0))
    header += exr_attribute("screenWindowWidth", "float", struct.pack("<f", 1)) + b"\0"
    if rows is None:
        return header + struct.pack("<Q", 0)  # a header and a broken offset table
    size = 2 if pixel_type == 1 else 4
    blocks, offsets = [], []
    at = len(header) + 8 * height
    for y in range(height):
        data = b"".join(rows(c, y) for c in sorted(channels))
        block = struct.pack("<ii", y0 + y, len(data)) + data
        offsets.append(at)
        at += len(block)
        blocks.append(block)
    assert all(len(rows(c, 0)) == size * width for c in channels)
    return header + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(blocks)


def half(v):
    return struct.pack("<e", v)


def exr_seeds():
    write("exr", "sky.exr", read("tests/data/peer/sky.exr"))
    write("exr", "rgb_half_4x3.exr",
          exr(4, 3, ["B", "G", "R"], 1, lambda c, y: b"".join(half(0.25 * x + y + ord(c) / 100) for x in range(4))))
    write("exr", "y_float_2x2_offset_window.exr",
          exr(2, 2, ["Y"], 2, lambda c, y: struct.pack("<2f", 0.5, 2.0 * y), window=(-3, 5, -2, 6)))
    write("exr", "rgba_float_1x2.exr",
          exr(1, 2, ["A", "B", "G", "R"], 2, lambda c, y: struct.pack("<f", y + 0.5)))
    write("exr", "no_rgb_channels.exr", exr(1, 1, ["Z"], 1, lambda c, y: half(1)))
    # Finding 3: 8192 x 8192 declared with no pixel data.
    write("exr", "header_8192x8192.exr", exr(8192, 8192, ["B", "G", "R"], 1, None))
    write("exr", "header_huge_window.exr", exr(1, 1, ["R"], 1, None, window=(-2**31 + 1, 0, 2**31 - 2, 0)))


# ---------------------------------------------------------------------------------- scenes

def include_diamond(levels):
    """Finding 1: file k includes file k+1 twice, so the last is read 2^levels times."""
    files = []
    for k in range(levels):
        nxt = "d%d.xml" % (k + 1)
        files.append(("d%d.xml" % k, '<scene version="3.0.0">\n  <include filename="%s"/>\n'
                      '  <include filename="%s"/>\n</scene>\n' % (nxt, nxt)))
    files.append(("d%d.xml" % levels, '<scene version="3.0.0">\n  <bsdf type="diffuse"/>\n</scene>\n'))
    main = '<scene version="3.0.0">\n  <include filename="d0.xml"/>\n</scene>\n'
    return bundle(main, files)


def substitution_chain(uses, defaults):
    """Finding 2 in small: `uses` $ references against `defaults` declared parameters."""
    decl = "".join('  <default name="p%d" value="%d"/>\n' % (i, i) for i in range(defaults))
    body = "".join('  <bsdf type="diffuse" id="b%d"><rgb name="reflectance" value="0.$p%d"/></bsdf>\n'
                   % (i, i % defaults) for i in range(uses))
    return '<scene version="3.0.0">\n' + decl + body + "</scene>\n"


TINY_OBJ = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"


def scene_seeds():
    sky = read("tests/data/peer/sky.exr")
    small_exr = exr(4, 2, ["B", "G", "R"], 1, lambda c, y: b"".join(half(0.5 + x) for x in range(4)))
    meshes = {
        "meshes/wing.ply": TINY_PLY,
        "meshes/wing.margin.ply": TINY_PLY,
        "textures/oil_slick.exr": small_exr,
        "sky.exr": sky,
        "meshes/cube.obj": read("tests/data/service/meshes/cube.obj"),
    }
    sources = sorted((ROOT / "scenes").glob("*.xml")) + sorted((ROOT / "tests/data/peer").glob("*.xml"))
    sources.append(ROOT / "tests/data/service/temperature_box.xml")
    for src in sources:
        text = src.read_bytes()
        used = [(n, d) for n, d in meshes.items() if n.encode() in text]
        write("xml_scene", src.stem + ".bundle", bundle(text))
        write("scene_builder", src.stem + ".bundle", bundle(text, used))
    fragments = [("fragments/materials.xml", read("tests/data/scenes/fragments/materials.xml")),
                 ("fragments/shape.xml", read("tests/data/scenes/fragments/shape.xml")),
                 ("spectra/flat.spd", read("tests/data/scenes/spectra/flat.spd")),
                 ("meshes/dummy.obj", read("tests/data/scenes/meshes/dummy.obj"))]
    include_main = bundle(read("tests/data/scenes/include_main.xml"), fragments, [("radius", "0.25")])
    cycle = bundle(read("tests/data/scenes/cycle_a.xml"), [("cycle_b.xml", read("tests/data/scenes/cycle_b.xml"))])
    hand_made = {
        "include_main": include_main,
        "include_cycle": cycle,
        "include_broken": bundle(read("tests/data/scenes/include_broken.xml"),
                                 [("fragments/broken.xml", read("tests/data/scenes/fragments/broken.xml"))]),
        "include_diamond_8": include_diamond(8),
        "substitution_200x20": substitution_chain(200, 20),
        "mesh_shapes": bundle(
            '<scene version="3.0.0">\n'
            '  <shape type="ply"><string name="filename" value="m.ply"/></shape>\n'
            '  <shape type="obj"><string name="filename" value="m.obj"/><boolean name="face_normals" value="true"/></shape>\n'
            '  <shape type="serialized"><string name="filename" value="m.serialized"/>'
            '<integer name="shape_index" value="0"/></shape>\n'
            '  <bsdf type="diffuse"><texture type="bitmap" name="reflectance">'
            '<string name="filename" value="t.png"/></texture></bsdf>\n</scene>\n',
            [("m.ply", TINY_PLY), ("m.obj", TINY_OBJ),
             ("m.serialized", serialized_file(4, [serialized_shape(4, 0x1000, QUAD, QUAD_TRIS)])),
             ("t.png", png(2, 2, 8, 0, [b"\0\xff", b"\xff\0"]))]),
        "dollar_overrides": bundle(
            '<scene version="$version">\n  <default name="r" value="0.5"/>\n  <default name="rr" value="$r$r"/>\n'
            '  <shape type="sphere"><float name="radius" value="$rr"/></shape>\n</scene>\n',
            overrides=[("version", "3.0.0"), ("r", "0.1")]),
        "path_and_ref": bundle(
            '<scene version="3.0.0">\n  <path value="sub"/>\n  <bsdf type="diffuse" id="w"/>\n'
            '  <shape type="obj"><string name="filename" value="x.obj"/><ref id="w"/></shape>\n</scene>\n',
            [("sub/x.obj", TINY_OBJ)]),
    }
    for name, data in hand_made.items():
        write("xml_scene", name + ".bundle", data)
        write("scene_builder", name + ".bundle", data)


# ---------------------------------------------------------------------------------- service

def varint(v):
    out = b""
    while True:
        b = v & 0x7F
        v >>= 7
        if v:
            out += bytes((b | 0x80,))
        else:
            return out + bytes((b,))


def field(number, value):
    """One protobuf field: bytes/str/messages length-delimited, ints as varints, floats as double."""
    if isinstance(value, float):
        return varint(number << 3 | 1) + struct.pack("<d", value)
    if isinstance(value, int):
        return varint(number << 3) + varint(value & (2**64 - 1))
    data = value.encode() if isinstance(value, str) else value
    return varint(number << 3 | 2) + varint(len(data)) + data


def axis_list(name, values):  # SweepAxis{parameter=1, list=2{values=1}}
    return field(1, name) + field(2, b"".join(field(1, v) for v in values))


def axis_range(name, start, stop, step):  # SweepAxis{parameter=1, range=3{start, stop, step}}
    return field(1, name) + field(3, field(1, start) + field(2, stop) + field(3, step))


def sweep(axes, combine=0):  # Sweep{axes=1, combine=2}
    return b"".join(field(1, a) for a in axes) + (field(2, combine) if combine else b"")


def settings(spp=1, width=8, height=8, outputs=(1,), bins=0):  # RenderSettings
    out = field(1, spp) + field(3, field(1, width) + field(2, height))
    out += b"".join(field(5, o) for o in outputs)
    return out + (field(6, bins) if bins else b"")


def request(scene, name="", assets=(), sweep_bytes=b"", settings_bytes=b"", label="fuzz"):
    out = field(1, scene) + (field(2, name) if name else b"")
    out += b"".join(field(3, field(1, n) + field(2, d)) for n, d in assets)
    if sweep_bytes:
        out += field(4, sweep_bytes)
    if settings_bytes:
        out += field(5, settings_bytes)
    return out + field(6, label)


def service_seeds():
    for name, text in {
        "list": "thickness_nm=100,250.5,400\n",
        "range": "temperature=2000:8000:1500\n",
        "zip": "--zip\na=1,2,3\nb=x,y,z\n",
        "grid_three": "a=1,2\nb=0:1:0.5\nc=p,q\n",
        "too_many_points": "x=0:1e9:1\n",
        "bad_values": "n=nan:1:0.1\nm=1:0:1\n=3\nk=\nz=1:2:0\n",
        "duplicate": "a=1\na=2\n",
    }.items():
        write("sweep", name + ".txt", text)
    write("sweep", "proto_grid.bin", b"P" + sweep([axis_list("a", ["1", "2"]), axis_range("b", 0.0, 1.0, 0.25)], 1))
    write("sweep", "proto_zip_mismatch.bin", b"P" + sweep([axis_list("a", ["1", "2"]), axis_list("b", ["1"])], 2))
    write("sweep", "proto_huge_range.bin", b"P" + sweep([axis_range("t", -1e300, 1e300, 1e-300)]))
    write("sweep", "proto_unknown_combine.bin", b"P" + sweep([axis_list("a", ["1"])], 7))

    box = read("tests/data/service/temperature_box.xml")
    cube = read("tests/data/service/meshes/cube.obj")
    write("submit_sweep", "temperature_box.bin",
          request(box, "temperature_box.xml", [("meshes/cube.obj", cube)],
                  sweep([axis_list("temperature", ["3000", "6500"])]), settings(1, 8, 4)))
    write("submit_sweep", "range_two_axes.bin",
          request(box, "", [("meshes/cube.obj", cube)],
                  sweep([axis_range("temperature", 2000.0, 4000.0, 1000.0), axis_list("radius", ["0.2", "0.4"])]),
                  settings(1, 4, 4, outputs=(1, 2, 3), bins=4)))
    write("submit_sweep", "missing_asset.bin", request(box, "scene.xml", (), b"", settings(1, 4, 4)))
    diamond = include_diamond(6).split(b"\n--- ")
    assets = [(part.split(b"\n", 1)[0].decode(), part.split(b"\n", 1)[1]) for part in diamond[1:]]
    write("submit_sweep", "include_diamond_6.bin", request(diamond[0], "", assets, b"", settings(1, 4, 4)))
    # Finding 11: names longer than a path component answered INTERNAL before 'harden-service'.
    write("submit_sweep", "asset_component_300_chars.bin",
          request(box, "", [("meshes/cube.obj", cube), ("x" * 300 + "/a.obj", b"1")], b"", settings(1, 4, 4)))
    write("submit_sweep", "scene_name_300_chars.bin",
          request(box, "y" * 300 + ".xml", [("meshes/cube.obj", cube)], b"", settings(1, 4, 4)))
    write("submit_sweep", "bad_names.bin",
          request(box, "sub/../scene.xml", [("../x", b"1"), ("a" * 300, b"2"), ("/abs", b"3"), ("dup", b"4"),
                                            ("dup", b"5")], b"", settings(0, 0, 0, outputs=(99,)), label="a\nb"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--hostile", type=pathlib.Path, help="also write the full-size inputs of findings 1-3 here")
    args = parser.parse_args()
    if CORPUS.exists():
        for target in CORPUS.iterdir():
            shutil.rmtree(target)
    ply_seeds()
    obj_seeds()
    serialized_seeds()
    png_seeds()
    jpeg_seeds()
    bmp_hdr_seeds()
    exr_seeds()
    scene_seeds()
    service_seeds()
    if args.hostile:
        hostile(args.hostile)
    total = sum(f.stat().st_size for f in CORPUS.rglob("*") if f.is_file())
    count = sum(1 for f in CORPUS.rglob("*") if f.is_file())
    print("fuzz/corpus: %d files, %.1f kB" % (count, total / 1000))


def hostile(out):
    """The full-size inputs of findings 1-3, for trying by hand; megabytes, not seeds."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "xml_scene-include_diamond_20.bundle").write_bytes(include_diamond(20))
    (out / "xml_scene-substitution_20000.bundle").write_bytes(substitution_chain(20000, 200).encode())
    (out / "ply-100000_empty_elements.ply").write_bytes(many_empty_elements(100000))
    nv = 16_000_000  # 192 MB of zero positions, deflated to ~190 kB
    payload = struct.pack("<I", 0x1000) + b"bomb\0" + struct.pack("<QQ", nv, 1) + b"\0" * (12 * nv)
    shape = struct.pack("<HH", 0x041C, 4) + zlib.compress(payload + struct.pack("<3I", 0, 1, 2), 9)
    (out / "serialized-zlib_bomb.serialized").write_bytes(b"\0" + serialized_file(4, [shape]))
    rows = zlib.compress(b"\0" * ((3 * 8192 + 1) * 8192), 9)
    (out / "png-8192x8192_zeros.png").write_bytes(png(8192, 8192, 8, 2, [], idat=rows))


if __name__ == "__main__":
    main()
