#!/usr/bin/env python3
"""Writes the hostile OpenEXR files of tests/fuzz/regressions/exr/ from a small valid one.

    build/folar density-slice --res 4 --no-png --out /tmp/base4.exr
    python3 tests/fuzz/make_hostile_exr.py /tmp/base4.exr tests/fuzz/regressions/exr

Each file is a few hundred bytes and declares far more than it holds; folar must refuse each
quickly with bounded memory (image_io_test's Exr.HostileFilesAreRefusedWithBoundedMemory). The
kinds are the ones met by fuzzing: a huge data window (allocation from the header before any data
is read), an attribute whose declared size exceeds the file (OpenEXR 3.1 trusts it and allocates),
a preview image whose declared dimensions exceed its bytes, a value whose declared size is not
the size OpenEXR reads (a channel list, an int), a truncated file, and deep data."""
import struct
import sys


def attributes(data):
    """The header's attributes as (name, type, value offset, size), and the header's end."""
    out, i = [], 8
    while True:
        j = data.index(b"\0", i)
        if j == i:
            return out, i + 1
        k = data.index(b"\0", j + 1)
        size = struct.unpack_from("<i", data, k + 1)[0]
        out.append((data[i:j], data[j + 1:k], k + 5, size))
        i = k + 5 + size


def with_box(data, name, box):
    for n, _, at, _ in attributes(data)[0]:
        if n == name:
            return data[:at] + struct.pack("<4i", *box) + data[at + 16:]
    raise KeyError(name)


def with_attribute(data, name, type_, size_field, value):
    end = attributes(data)[1] - 1  # before the terminating null
    blob = name + b"\0" + type_ + b"\0" + struct.pack("<i", size_field) + value
    return data[:end] + blob + data[end:]


def with_hidden_attribute(data, name, type_, size_field, value):
    """An attribute inserted right after the channel list, whose declared size grows to cover it:
    a walk by declared sizes skips the attribute, OpenEXR (which reads a channel list to its
    terminating null) reads it."""
    for n, t, at, size in attributes(data)[0]:
        if t == b"chlist":
            blob = name + b"\0" + type_ + b"\0" + struct.pack("<i", size_field) + value
            head = data[:at - 4] + struct.pack("<i", size + len(blob))
            return head + data[at:at + size] + blob + data[at + size:]
    raise KeyError("chlist")


def with_offsets(data, chunks):
    """The header, then an offset table of `chunks` entries all pointing at the first chunk."""
    end = attributes(data)[1]
    first_chunk = struct.unpack_from("<Q", data, end)[0]
    table = struct.pack("<Q", first_chunk + 8 * (chunks - 1)) * chunks
    return data[:end] + table + data[first_chunk:]


def main(base_path, out_dir):
    base = open(base_path, "rb").read()
    files = {
        # 20000 x 20000: beyond the largest data window folar reads (OpenEXR's sanity check).
        "window-20000.exr": with_box(with_box(base, b"dataWindow", (0, 0, 19999, 19999)), b"displayWindow",
                                     (0, 0, 19999, 19999)),
        # 16000 x 16000 (within the window limit) with a complete offset table (1000 ZIP chunks of
        # 16 lines, all pointing at the base's one chunk): OpenEXR opens it, and the pixels would
        # take 3.8 GiB from an 8.7 KB file.
        "window-16000.exr": with_offsets(with_box(with_box(base, b"dataWindow", (0, 0, 15999, 15999)), b"displayWindow",
                                                  (0, 0, 15999, 15999)), 1000),
        # An attribute declaring 1.6 GB.
        "attribute-size.exr": with_attribute(base, b"evil", b"blob", 1600000000, b"x" * 16),
        # A preview of 65535 x 65535 pixels in 8 bytes.
        "preview-dimensions.exr": with_attribute(base, b"preview", b"preview", 8, struct.pack("<2I", 65535, 65535)),
        # A channel list declaring more bytes than its channels take, its tail an attribute of
        # 1.6 GB (found by fuzz_exr: OpenEXR allocated 1.8 GB from a 475-byte file).
        "chlist-size.exr": with_hidden_attribute(base, b"evil", b"blob", 1600000000, b"x" * 16),
        # An int attribute declaring 8 bytes (OpenEXR reads 4, then the rest as the next name).
        "int-size.exr": with_attribute(base, b"count", b"int", 8, struct.pack("<2i", 1, 2)),
        # Cut inside the header.
        "truncated-header.exr": base[:150],
        # The deep-data flag.
        "deep.exr": base[:5] + bytes([base[5] | 0x08]) + base[6:],
    }
    for name, data in files.items():
        open(f"{out_dir}/{name}", "wb").write(data)
        print(f"{out_dir}/{name}: {len(data)} bytes")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
