#!/usr/bin/python3
"""Reads folar's lookup tables (docs/lut-format.md) with OpenImageIO and samples them the way that
page says, without any of folar's code: a porter's check that the format is enough to port from.

    /usr/bin/python3 examples/python/folar_tables.py info TABLE.exr
    /usr/bin/python3 examples/python/folar_tables.py check RAYMAP.exr LSM.exr ILSM.exr SIGMA POINTS.csv

`check` reads a CSV of points sampled by folar's C++ samplers (tests/python_reader_test.cpp writes
it: `kind,a,b,c,value` with kind raymap (group, a, b -> tau), lsm (x -> L) or ilsm (x, mu -> L))
and exits 1 if any sample differs from this reader's by more than 1e-4 relative (the C++ samplers
work in float, this reader in double). Needs Debian's python3-openimageio and python3-numpy.
"""
import csv
import math
import sys

import numpy as np
import OpenImageIO as oiio


def read(path):
    """The file's channels as a dict of 2D float arrays (row 0 at the top) and its attributes."""
    img = oiio.ImageInput.open(path)
    if img is None:
        raise SystemExit(f"{path}: cannot open: {oiio.geterror()}")
    spec = img.spec()
    pixels = img.read_image(oiio.FLOAT)  # height x width x channels
    img.close()
    names = [spec.channel_name(c) for c in range(spec.nchannels)]
    attrs = {a.name: a.value for a in spec.extra_attribs}
    return {n: np.asarray(pixels[:, :, c], dtype=np.float64) for c, n in enumerate(names)}, attrs


def axis_index(t, n):
    """Continuous sample index of coordinate t on an n-sample axis (t clamped to [0, 1])."""
    t = min(max(t, 0.0), 1.0) if not math.isnan(t) else 0.0
    index = t * (n - 1)
    i0 = int(math.floor(index))
    return i0, min(i0 + 1, n - 1), index - i0


def lerp(a, b, f):
    return (1 - f) * a + f * b


def coord_of_x(x):
    """u = (ln x + 10) / 20; -inf for x = 0 (which every lookup clamps to sample 0)."""
    return (math.log(x) + 10) / 20 if x > 0 else -math.inf


def coord_of_sigma(sigma):
    return (math.log10(sigma) + 2) / 4


class Raymap:
    def __init__(self, path):
        self.ch, self.attrs = read(path)
        self.n = self.ch["g00.tau"].shape[1]

    def sample(self, group, a, b):
        """Bilinear with clamp to edge at (a, b): c = (a/2.5 + 0.5) N - 0.5, r = (0.5 - b/2.5) N - 0.5."""
        n = self.n
        tau = self.ch[f"g{group:02d}.tau"]
        cx = min(max((a / 2.5 + 0.5) * n - 0.5, 0.0), n - 1.0)
        cy = min(max((0.5 - b / 2.5) * n - 0.5, 0.0), n - 1.0)
        x0, y0 = int(math.floor(cx)), int(math.floor(cy))
        x1, y1 = min(x0 + 1, n - 1), min(y0 + 1, n - 1)
        fx, fy = cx - x0, cy - y0
        top = lerp(tau[y0, x0], tau[y0, x1], fx)
        bottom = lerp(tau[y1, x0], tau[y1, x1], fx)
        return lerp(top, bottom, fy)


class DensityRows:
    """The two density samples around sigma of an LSM or ILSM file and the weight of the upper."""

    def __init__(self, attrs, resolution, sigma):
        held = [int(s) for s in attrs["sigma.samples"].split(",")]
        lo, hi, f = axis_index(coord_of_sigma(sigma), resolution)
        if lo not in held or hi not in held:
            raise SystemExit(f"density {sigma} needs samples {lo}, {hi}; the table holds {held}")
        self.slots = (held.index(lo), held.index(hi))
        self.weight = f


class Lsm:
    def __init__(self, path, sigma):
        self.ch, self.attrs = read(path)
        self.n = self.ch["L"].shape[1]
        self.rows = DensityRows(self.attrs, self.n, sigma)

    def radiance(self, x):
        """L_sigma(x): linear in u along each density row, then linear between the rows."""
        i0, i1, f = axis_index(coord_of_x(x), self.n)
        row = lambda s: lerp(self.ch["L"][s, i0], self.ch["L"][s, i1], f)
        return lerp(row(self.rows.slots[0]), row(self.rows.slots[1]), self.rows.weight)


class Ilsm:
    def __init__(self, path, sigma):
        self.ch, self.attrs = read(path)
        self.n = self.ch["lnL"].shape[1]
        self.rows = DensityRows(self.attrs, self.n, sigma)
        self.x0 = math.exp(-10)

    def integrated(self, x, mu):
        """L_{sigma,x}(mu): trilinear in ln L, then exp; linear below X(0); odd for mu < 0."""
        n, am = self.n, abs(mu)
        ux = coord_of_x(x)
        uw = 0.0 if am < self.x0 else coord_of_x(am)
        xi0, xi1, xf = axis_index(ux, n)
        wi0, wi1, wf = axis_index(uw, n)
        ln = self.ch["lnL"]

        def slice_value(s):
            base = s * n
            near = lerp(ln[base + wi0, xi0], ln[base + wi0, xi1], xf)
            far = lerp(ln[base + wi1, xi0], ln[base + wi1, xi1], xf)
            return lerp(near, far, wf)

        value = math.exp(lerp(slice_value(self.rows.slots[0]), slice_value(self.rows.slots[1]), self.rows.weight))
        magnitude = value * (am / self.x0) if am < self.x0 else value
        return math.copysign(magnitude, mu)


def info(path):
    ch, attrs = read(path)
    print(f"{path}: {len(ch)} channels")
    for k in sorted(attrs):
        print(f"  {k} = {attrs[k]}")
    for name, values in sorted(ch.items()):
        print(f"  {name:8s} {values.shape[1]}x{values.shape[0]} min {values.min():.6g} max {values.max():.6g}")


def check(raymap_path, lsm_path, ilsm_path, sigma, points_path):
    raymap, lsm, ilsm = Raymap(raymap_path), Lsm(lsm_path, sigma), Ilsm(ilsm_path, sigma)
    worst, count, bad = 0.0, 0, 0
    with open(points_path) as f:
        for row in csv.DictReader(f):
            kind, a, b, c, expected = row["kind"], float(row["a"]), float(row["b"]), float(row["c"]), float(row["value"])
            if kind == "raymap":
                got = raymap.sample(int(a), b, c)
            elif kind == "lsm":
                got = lsm.radiance(a)
            else:
                got = ilsm.integrated(a, b)
            err = abs(got - expected) / max(abs(expected), 1e-30) if expected != got else 0.0
            worst = max(worst, err)
            count += 1
            if err > 1e-4 and abs(got - expected) > 1e-30:
                bad += 1
                if bad <= 5:
                    print(f"{kind} ({a}, {b}, {c}): C++ {expected!r}, Python {got!r}, relative error {err:.3g}")
    print(f"{count} samples, largest relative difference {worst:.3g}, {bad} over 1e-4")
    return 0 if bad == 0 and count > 0 else 1


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "info":
        info(sys.argv[2])
    elif len(sys.argv) == 7 and sys.argv[1] == "check":
        sys.exit(check(sys.argv[2], sys.argv[3], sys.argv[4], float(sys.argv[5]), sys.argv[6]))
    else:
        raise SystemExit(__doc__)
