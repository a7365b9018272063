#!/usr/bin/python3
"""Draws the speed-against-accuracy chart of `folar reproduce` from its CSV.

usage: plot_speed_accuracy.py speed_accuracy.csv out.png

The CSV has columns method,variant,scene,ms,sse_tau,sse_L (SSE against the converged march).
One panel per metric: x = milliseconds per frame (log), y = normalised SSE, one series per method.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, metric, title in ((axes[0], "sse_L", "L (G)"), (axes[1], "sse_tau", "tau (R)")):
        for method, marker in (("FOLAR", "o"), ("ray-march", "s")):
            pts = [r for r in rows if r["method"] == method and r[metric] not in ("", "undefined")]
            for scene in sorted({r["scene"] for r in pts}):
                sel = sorted((r for r in pts if r["scene"] == scene), key=lambda r: float(r["ms"]))
                xs = [float(r["ms"]) for r in sel]
                ys = [float(r[metric]) for r in sel]
                ax.plot(xs, ys, marker=marker, linestyle="-" if method == "ray-march" else "none",
                        label=f"{method} {scene}")
                for r, x, y in zip(sel, xs, ys):
                    ax.annotate(r["variant"], (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("time per frame (ms, 2-core CPU)")
        ax.set_ylabel("normalised SSE against the converged march")
        ax.set_title(f"speed against accuracy: {title}")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
