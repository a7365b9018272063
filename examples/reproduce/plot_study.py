#!/usr/bin/python3
"""Draws the charts of `folar reproduce` from its CSV files (Debian's python3-matplotlib).

usage: plot_study.py speed speed_accuracy.csv out.png
       plot_study.py timing timing.csv thesis_timing.csv timing_ratio.csv out.png
       plot_study.py failure failure_views.csv failure_laser.csv out.png METHOD
       plot_study.py variants failure_views.csv out.png THESIS PLUS MARCH
       plot_study.py tables table_raymap.csv table_light.csv out.png
       plot_study.py roll head_roll.csv out.png
       plot_study.py stereo stereo.csv out.png

speed: one panel per scene (rows) and channel (columns); x = median ms per frame (log, bars min-max),
y = normalised SSE against the converged march (log); each method (FOLAR's thesis variant, its plus
variant, the ray-march) its own colour and series, each of its points its own marker, one legend; a
dotted line joins a method's ray-mapped texture resolutions, the black line the Pareto front (no other
point is both faster and more accurate).
timing: frame time against size for scenes A and B, this run (median, bars min-max) and the
thesis's 20-frame means (hollow, bars min-max); and the ray-march / FOLAR ratio against size.
failure: one method: SSE(L) against the converged march over view directions (a sky map coloured by
log SSE(L), and against the view-laser angle and the angle to the nearest group direction) and over
the laser's angle and offset (a grid); the colour scale is the same for every method.
variants: over the view directions, each one's SSE(L) of the plus variant against the thesis
variant's (log-log; the lines plus = thesis and plus = thesis / 2), and each method's SSE(L) over the
views in increasing order with its median and 90th percentile marked.
tables: max relative error of tau against ray-mapped texture resolution per render size, SSE(tau)
likewise, per noise amplitude and frequency, and max relative error of L against light-model
resolution per density; the bound as a line, the rule's pick as a star.
roll: error against the converged march against the head's roll, one line per method.
stereo: grouped bars per scene and method for the left eye, the right eye and the binocular
difference (left - right), panels tau and L.
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

FLOOR = 1e-5  # SSE values below this (a ray-march's tau is exact) are drawn at it


def number(v):
    try:
        x = float(v)
        return x if math.isfinite(x) else None
    except (TypeError, ValueError):
        return None


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(f))


MARKERS = "osD^v<>pP*XhH8d"


def pareto(points):
    """points: (x, y); the ones no other point beats in both, sorted by x."""
    front, best = [], math.inf
    for x, y in sorted(points):
        if y < best:
            front.append((x, y))
            best = y
    return front


def speed(csv_path, png_path):
    rows = rows_of(csv_path)
    scenes = list(dict.fromkeys(r["scene"] for r in rows))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    method_color = {m: f"C{i % 10}" for i, m in enumerate(methods)}
    style = {}
    for m in methods:
        labels = list(dict.fromkeys(r["variant"] for r in rows if r["method"] == m))
        for i, lab in enumerate(labels):
            style[(m, lab)] = (MARKERS[i % len(MARKERS)], method_color[m])
    fig, axes = plt.subplots(max(1, len(scenes)), 2, figsize=(12, 3.6 * max(1, len(scenes))), squeeze=False)
    for si, scene in enumerate(scenes):
        for ci, (metric, title) in enumerate((("sse_L", "L (G)"), ("sse_tau", "tau (R)"))):
            ax = axes[si][ci]
            pts = []
            for r in rows:
                if r["scene"] != scene or number(r[metric]) is None or number(r["median_ms"]) is None:
                    continue
                x, y = float(r["median_ms"]), max(FLOOR, float(r[metric]))
                lo, hi = number(r["min_ms"]) or x, number(r["max_ms"]) or x
                marker, color = style[(r["method"], r["variant"])]
                ax.errorbar([x], [y], xerr=[[x - lo], [hi - x]], fmt=marker, color=color, ms=7,
                            mfc="none" if r["method"] == "ray-march" else color, capsize=2,
                            label=f"{r['method']}: {r['variant']}")
                pts.append((x, y))
            for m in methods:  # a method's series over the ray-mapped texture resolutions
                series = sorted((float(r["median_ms"]), max(FLOOR, float(r[metric]))) for r in rows
                                if r["scene"] == scene and r["method"] == m and r["variant"].startswith("raymap ")
                                and number(r[metric]) is not None and number(r["median_ms"]) is not None)
                if len(series) > 1:
                    ax.plot([p[0] for p in series], [p[1] for p in series], ":", color=method_color[m], lw=1)
            front = pareto(pts)
            if len(front) > 1:
                ax.plot([p[0] for p in front], [p[1] for p in front], "k-", lw=0.8, alpha=0.6)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel("median ms per frame")
            ax.set_ylabel(f"SSE {title} vs converged")
            ax.set_title(f"{scene}: {title}", fontsize=9)
            ax.grid(True, which="both", alpha=0.3)
    handles, labels = [], []
    for ax in axes.flat:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="center right", fontsize=7)
    fig.suptitle(f"speed against accuracy (line: Pareto front; hollow: ray-march; SSE below {FLOOR:g} drawn at {FLOOR:g})")
    fig.tight_layout(rect=(0, 0, 0.8, 0.97))
    fig.savefig(png_path, dpi=100)


def timing(timing_csv, thesis_csv, ratio_csv, png_path):
    ours, thesis, ratios = rows_of(timing_csv), rows_of(thesis_csv), rows_of(ratio_csv)
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
    for ax, scene in ((axes[0], "A"), (axes[1], "B")):
        for method, color in (("FOLAR", "C0"), ("ray-march", "C3")):
            sel = sorted((r for r in ours if r["scene"] == scene and r["method"] == method), key=lambda r: int(r["size"]))
            if sel:
                xs = [int(r["size"]) for r in sel]
                ys = [float(r["median_ms"]) for r in sel]
                lo = [y - float(r["min_ms"]) for r, y in zip(sel, ys)]
                hi = [float(r["max_ms"]) - y for r, y in zip(sel, ys)]
                ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o-", color=color, capsize=3, label=f"{method}, this run (CPU)")
            sel = sorted((r for r in thesis if r["scene"] == scene and r["method"] == method), key=lambda r: int(r["size"]))
            if sel:
                xs = [int(r["size"]) for r in sel]
                ys = [float(r["mean_ms"]) for r in sel]
                lo = [y - float(r["min_ms"]) for r, y in zip(sel, ys)]
                hi = [float(r["max_ms"]) - y for r, y in zip(sel, ys)]
                ax.errorbar(xs, ys, yerr=[lo, hi], fmt="s--", color=color, mfc="none", capsize=3, alpha=0.7,
                            label=f"{method}, thesis (GPU, mean of 20)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("width = height (pixels)")
        ax.set_ylabel("ms per frame")
        ax.set_title(f"scene {scene}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    ax = axes[2]
    for scene, color in (("A", "C2"), ("B", "C4")):
        sel = sorted((r for r in ratios if r["scene"] == scene), key=lambda r: int(r["size"]))
        if sel:
            xs = [int(r["size"]) for r in sel]
            ys = [float(r["median_ratio"]) for r in sel]
            lo = [y - float(r["min_ratio"]) for r, y in zip(sel, ys)]
            hi = [float(r["max_ratio"]) - y for r, y in zip(sel, ys)]
            ax.errorbar(xs, ys, yerr=[lo, hi], fmt="o-", color=color, capsize=3, label=f"scene {scene}, this run")
        fol = {int(r["size"]): float(r["mean_ms"]) for r in thesis if r["scene"] == scene and r["method"] == "FOLAR"}
        ray = {int(r["size"]): float(r["mean_ms"]) for r in thesis if r["scene"] == scene and r["method"] == "ray-march"}
        both = sorted(set(fol) & set(ray))
        if both:
            ax.plot(both, [ray[s] / fol[s] for s in both], "s--", color=color, mfc="none", label=f"scene {scene}, thesis (means)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("width = height (pixels)")
    ax.set_ylabel("ray-march / FOLAR")
    ax.set_title("ratio")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)


def failure(views_csv, laser_csv, png_path, method):
    views = [r for r in rows_of(views_csv) if r["method"] == method]
    lasers = [r for r in rows_of(laser_csv) if r["method"] == method]
    norm = LogNorm(vmin=1e-3, vmax=4)
    fig, axes = plt.subplots(1, 4, figsize=(18, 4.3))
    pts = [(r, number(r["sse_L"])) for r in views]
    pts = [(r, v) for r, v in pts if v is not None]
    ax = axes[0]
    az = [math.degrees(math.atan2(float(r["z"]), float(r["x"]))) for r, _ in pts]
    el = [math.degrees(math.asin(max(-1.0, min(1.0, float(r["y"]))))) for r, _ in pts]
    sc = ax.scatter(az, el, c=[max(1e-3, v) for _, v in pts], norm=norm, cmap="inferno", s=14)
    ax.set_xlabel("view azimuth atan2(z, x) (deg)")
    ax.set_ylabel("view elevation (deg)")
    ax.set_title("view directions (laser along +-z: azimuth +-90, elevation 0)", fontsize=8)
    fig.colorbar(sc, ax=ax, label="SSE(L)")
    for ax, key, label in ((axes[1], "angle_laser_deg", "angle between view and laser (deg)"),
                           (axes[2], "angle_group_deg", "angle to the nearest group direction (deg)")):
        ax.scatter([float(r[key]) for r, _ in pts], [max(1e-3, v) for _, v in pts], s=10, alpha=0.7)
        ax.axhline(1.0, color="r", lw=0.8, ls="--", label="fails above (SSE(L) >= 1)")
        ax.set_yscale("log")
        ax.set_ylim(1e-3, 5)
        ax.set_xlabel(label)
        ax.set_ylabel("SSE(L) vs converged march")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    ax = axes[3]
    angles = sorted({float(r["angle_deg"]) for r in lasers})
    offsets = sorted({float(r["offset"]) for r in lasers})
    grid = [[math.nan] * len(offsets) for _ in angles]
    for r in lasers:
        v = number(r["sse_L"])
        if v is not None:
            grid[angles.index(float(r["angle_deg"]))][offsets.index(float(r["offset"]))] = max(1e-3, v)
    if angles and offsets:
        im = ax.imshow(grid, origin="lower", aspect="auto", cmap="inferno", norm=norm)
        ax.set_xticks(range(len(offsets)))
        ax.set_xticklabels([f"{o:g}" for o in offsets])
        ax.set_yticks(range(len(angles)))
        ax.set_yticklabels([f"{a:g}" for a in angles])
        fig.colorbar(im, ax=ax, label="SSE(L)")
    ax.set_xlabel("laser offset from the centre (R)")
    ax.set_ylabel("laser angle to the view (deg)")
    ax.set_title("laser placements (Group 1's camera)", fontsize=8)
    fig.suptitle(f"where it fails: {method} against the converged march")
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)


def variants(views_csv, png_path, thesis, plus, march):
    rows = rows_of(views_csv)
    by = {}
    for r in rows:
        v = number(r["sse_L"])
        if v is not None:
            by.setdefault(r["method"], {})[r["view"]] = v
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.8))
    ax = axes[0]
    common = [k for k in by.get(thesis, {}) if k in by.get(plus, {})]
    xs = [max(FLOOR, by[thesis][k]) for k in common]
    ys = [max(FLOOR, by[plus][k]) for k in common]
    angle = {r["view"]: float(r["angle_laser_deg"]) for r in rows}
    if common:
        sc = ax.scatter(xs, ys, c=[angle[k] for k in common], cmap="viridis", s=12, vmin=0, vmax=90)
        fig.colorbar(sc, ax=ax, label="view-laser angle (deg)")
        lo, hi = min(xs + ys), max(xs + ys)
        ax.plot([lo, hi], [lo, hi], "k-", lw=0.8, label="plus = thesis")
        ax.plot([lo, hi], [lo / 2, hi / 2], "k--", lw=0.8, label="plus = thesis / 2")
        ax.legend(fontsize=7)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(f"SSE(L), {thesis}")
    ax.set_ylabel(f"SSE(L), {plus}")
    ax.set_title(f"per view direction ({len(common)}), against the converged march", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax = axes[1]
    for i, m in enumerate((thesis, plus, march)):
        vals = sorted(by.get(m, {}).values())
        if not vals:
            continue
        n = len(vals)
        ax.plot([(k + 0.5) / n for k in range(n)], [max(FLOOR, v) for v in vals], color=f"C{i}", label=m)
        for q, ls in ((0.5, "o"), (0.9, "s")):
            at = q * (n - 1)
            j = int(at)
            v = vals[j] + (at - j) * (vals[j + 1] - vals[j]) if j + 1 < n else vals[-1]
            ax.plot([q], [max(FLOOR, v)], ls, color=f"C{i}", ms=6)
    ax.axhline(1.0, color="r", lw=0.8, ls="--", label="fails above (SSE(L) >= 1)")
    ax.set_yscale("log")
    ax.set_xlabel("share of the view directions (circle: median, square: 90th percentile)")
    ax.set_ylabel("SSE(L) vs converged march")
    ax.set_title("each method's SSE(L) over the views, increasing", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.suptitle(f"{plus} beside {thesis} and {march}, over the failure map's view directions")
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)


def tables(raymap_csv, light_csv, png_path):
    rm, light = rows_of(raymap_csv), rows_of(light_csv)

    def worst(rows, key, group_keys):
        out = {}
        for r in rows:
            v = number(r[key])
            if v is None:
                continue
            k = tuple(r[g] for g in group_keys) + (int(r["resolution"]),)
            out[k] = max(out.get(k, 0.0), v)
        return out

    fig, axes = plt.subplots(1, 4, figsize=(19, 4.4))
    base = [r for r in rm if float(r["alpha"]) == 1 and float(r["s0"]) == 1]
    for ax, key, bound, ylabel in ((axes[0], "rel_tau", 0.01, "max |tau - tau_thesis| / max tau"),
                                   (axes[1], "sse_tau", 1e-3, "SSE(tau) vs the thesis's tables")):
        w = worst(base, key, ["size"])
        picks = {r["size"]: int(r["rule_resolution"]) for r in base}
        for i, size in enumerate(sorted({r["size"] for r in base}, key=int)):
            xs = sorted(n for (s, n) in w if s == size)
            ys = [max(1e-9, w[(size, n)]) for n in xs]
            ax.plot(xs, ys, marker=MARKERS[i], color=f"C{i}", label=f"{size}^2")
            if picks[size] in xs:
                ax.plot([picks[size]], [max(1e-9, w[(size, picks[size])])], "*", color=f"C{i}", ms=14, mec="k")
        ax.axhline(bound, color="r", ls="--", lw=0.8, label="bound")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("ray-mapped texture resolution (thesis: 512)")
        ax.set_ylabel(ylabel)
        ax.set_title("ray-mapped textures, by render size (worst of groups 1-3)", fontsize=8)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, title="render size (star: rule)", title_fontsize=7)
    ax = axes[2]
    noise = [r for r in rm if r["size"] == "128"]
    w = worst(noise, "rel_tau", ["alpha", "s0"])
    picks = {(r["alpha"], r["s0"]): int(r["rule_resolution"]) for r in noise}
    for i, key in enumerate(sorted({(r["alpha"], r["s0"]) for r in noise})):
        xs = sorted(n for (a, s, n) in w if (a, s) == key)
        ax.plot(xs, [max(1e-9, w[key + (n,)]) for n in xs], marker=MARKERS[i], color=f"C{i}", label=f"alpha {key[0]}, s0 {key[1]}")
        if picks[key] in xs:
            ax.plot([picks[key]], [max(1e-9, w[key + (picks[key],)])], "*", color=f"C{i}", ms=14, mec="k")
    ax.axhline(0.01, color="r", ls="--", lw=0.8, label="bound")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("ray-mapped texture resolution")
    ax.set_ylabel("max |tau - tau_thesis| / max tau")
    ax.set_title("ray-mapped textures, by noise (128^2)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax = axes[3]
    for method, ls in (("FOLAR", "-"), ("ray-march", "--")):
        sel = [r for r in light if r["method"] == method]
        w = worst(sel, "rel_L", ["sigma"])
        picks = {r["sigma"]: int(r["rule_resolution"]) for r in sel}
        for i, sigma in enumerate(sorted({r["sigma"] for r in sel}, key=float)):
            xs = sorted(n for (s, n) in w if s == sigma)
            ax.plot(xs, [max(1e-9, w[(sigma, n)]) for n in xs], ls=ls, marker=MARKERS[i], color=f"C{i}",
                    label=f"{method}, sigma {sigma}")
            if picks[sigma] in xs:
                ax.plot([picks[sigma]], [max(1e-9, w[(sigma, picks[sigma])])], "*", color=f"C{i}", ms=12, mec="k")
    ax.axhline(0.01, color="r", ls="--", lw=0.8, label="bound")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("LSM and ILSM resolution (thesis: 256)")
    ax.set_ylabel("max |L - L_thesis| / max L")
    ax.set_title("light models, by density (worst of groups and sizes)", fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6, ncol=2)
    fig.suptitle("error against table resolution (against the same render with the thesis's tables)")
    fig.tight_layout()
    fig.savefig(png_path, dpi=90)


def roll(csv_path, png_path):
    rows = rows_of(csv_path)
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    panels = ((axes[0], "tau", "sse", "normalised SSE, tau (R)"), (axes[1], "L", "sse", "normalised SSE, L (G)"),
              (axes[2], "L", "rmse", "RMSE, L (G)"))
    methods = list(dict.fromkeys(r["method"] for r in rows))
    for ax, channel, metric, title in panels:
        for i, method in enumerate(methods):
            pts = sorted((float(r["roll_deg"]), number(r[metric])) for r in rows
                         if r["method"] == method and r["channel"] == channel and number(r[metric]) is not None)
            ax.plot([p[0] for p in pts], [max(FLOOR, p[1]) for p in pts], marker=MARKERS[i], label=method)
        ax.set_xlabel("head roll (deg)")
        ax.set_ylabel(title)
        ax.set_yscale("log")
        ax.set_title(title + " against the converged march", fontsize=9)
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("head roll: error against the converged march of the same pose (Group 1)")
    fig.tight_layout()
    fig.savefig(png_path, dpi=100)


def stereo(csv_path, png_path):
    rows = rows_of(csv_path)
    scenes = sorted({r["scene"] for r in rows})
    methods = list(dict.fromkeys(r["method"] for r in rows))
    eyes = ("left", "right", "left-right")
    fig, axes = plt.subplots(1, 2, figsize=(15, 5.2))
    width = 0.8 / (len(methods) * len(eyes))
    for ax, channel in ((axes[0], "tau"), (axes[1], "L")):
        for mi, method in enumerate(methods):
            for ei, eye in enumerate(eyes):
                xs, ys = [], []
                for si, scene in enumerate(scenes):
                    for r in rows:
                        if (r["scene"], r["method"], r["eye"], r["channel"]) == (scene, method, eye, channel):
                            v = number(r["sse"])
                            if v is not None:
                                xs.append(si - 0.4 + (mi * len(eyes) + ei + 0.5) * width)
                                ys.append(max(FLOOR, v))
                ax.bar(xs, ys, width, label=f"{method}, {eye}", color=f"C{mi}", alpha=(1.0, 0.7, 0.4)[ei],
                       hatch=("", "", "//")[ei])
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(scenes)
        ax.set_yscale("log")
        ax.set_ylabel("normalised SSE against the converged march")
        ax.set_title(f"stereo eyes: {channel}")
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, ncol=len(methods), loc="lower center")
    fig.suptitle("stereo: each eye and the binocular difference (left - right) against the converged march")
    fig.tight_layout(rect=(0, 0.18, 1, 1))
    fig.savefig(png_path, dpi=100)


if __name__ == "__main__":
    kinds = {"speed": speed, "timing": timing, "failure": failure, "variants": variants, "tables": tables, "roll": roll,
             "stereo": stereo}
    kinds[sys.argv[1]](*sys.argv[2:])
