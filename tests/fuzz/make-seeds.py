#!/usr/bin/python3
"""Writes the binary seeds of corpus/ that no bundled file provides: the smallest valid OctoMap
files (.bt and .ot), a binary STL, the planner-parameter inputs (fuzz_planner_parameters.cpp's
format) and small distance fields (DistanceField.cpp's format). Run from anywhere; the files are committed, so this is only needed to change them."""
import pathlib
import struct
import zlib

corpus = pathlib.Path(__file__).resolve().parent / "corpus"


def octomap(binary):
    """Three levels, 10 cm resolution: the root's first child an inner node with one occupied leaf,
    its second an occupied leaf (and, in the .bt, its third a free one)."""
    magic = b"# Octomap OcTree binary file\n" if binary else b"# Octomap OcTree file\n"
    if binary:
        # Two bits per child, lowest first: 11 inner node (its data follows), 10 occupied, 01 free.
        data = bytes([0b01_10_11, 0, 0b10, 0])
        nodes = 5
    else:
        # Per node its log-odds, then one bit per child present; children follow depth first.
        node = lambda value, children: struct.pack("<fB", value, children)
        data = node(0.0, 0b11) + node(0.0, 0b1) + node(2.0, 0) + node(1.0, 0)
        nodes = 4
    return magic + b"id OcTree\nsize %d\nres 0.1\ndata\n" % nodes + data


def binary_stl():
    """One triangle: 80-byte header, facet count, normal, three vertices, attribute count."""
    triangle = struct.pack("<12fH", 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0)
    return b"binary seed".ljust(80, b" ") + struct.pack("<I", 1) + triangle


def planner_parameters():
    """First byte: the planner (catalogue index); each line: parameter selector byte, then the value."""
    return {
        "first_planner_default": b"\x00",
        "value_one": b"\x00\x001\n",
        "two_values": b"\x03\x000.5\n\x011\n",
        "real_tiny": b"\x05\x021e-300\n",
        "text_value": b"\x10\x00true\n\x02-1\n\x04inf\n",
    }


def distance_field(cells, source, values=None):
    """Magic, source key, origin, cell edge, cell counts, a reserved 0, the error bounds (over, under,
    band), the float values x fastest, then the CRC-32 of all that (zlib's is boost::crc_32_type's)."""
    count = cells[0] * cells[1] * cells[2]
    values = values or [float(i % 7) for i in range(count)]
    body = (b"CRPDFLD3" + struct.pack("<Q4d3ii3d", source, -10.0, 0.0, 5.0, 2.5, *cells, 0, 3.1, 4.4, 77.5) +
            struct.pack("<%df" % count, *values))
    return body + struct.pack("<I", zlib.crc32(body))


def write(relative, data):
    path = corpus / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(data)


write("octomap/tiny.bt", octomap(binary=True))
write("octomap/tiny.ot", octomap(binary=False))
write("mesh/triangle_binary.stl", binary_stl())
for name, data in planner_parameters().items():
    write(f"planner_parameters/{name}", data)
write("distance_field/cube.field", distance_field((2, 2, 2), 0x5EED))
write("distance_field/unkeyed.field", distance_field((3, 4, 5), 0))
write("distance_field/far.field", distance_field((2, 3, 2), 0x5EED, [float("inf")] * 12))
