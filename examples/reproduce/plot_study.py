#!/usr/bin/python3
"""Draws the charts of `folar reproduce` from its CSV files (Debian's python3-matplotlib).

usage: plot_study.py speed speed_accuracy.csv out.png
       plot_study.py failure failure_map.csv out.png

speed: columns method,variant,scene,ms,sse_tau,sse_L (SSE against the converged march); one panel
per metric, x = milliseconds per frame (log), y = normalised SSE, one series per method and scene.
failure: columns x,y,z,angle_group_deg,angle_laser_deg,sse_tau,sse_L,sse_L_thesis; SSE(L) of FOLAR
against the ray-march over view directions, against the angle to the nearest parallel-group
direction and against the angle to the laser, for the default and the thesis's attenuation.
roll: columns method,roll_deg,channel,sse,rmse; error against the ray-march of the same pose
against the head's roll, one line per method, panels SSE tau, SSE L, RMSE L.
stereo: columns scene,method,eye,channel,sse,rmse; grouped bars per scene and method for the left
eye, the right eye and the binocular difference (left - right), panels tau and L.
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(v):
    try:
        return float(v)
    except ValueError:
        return None


def speed(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, metric, title in ((axes[0], "sse_L", "L (G)"), (axes[1], "sse_tau", "tau (R)")):
        for method, marker in (("FOLAR", "o"), ("ray-march", "s")):
            pts = [r for r in rows if r["method"] == method and number(r[metric]) is not None]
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


def failure(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    for ax, key, label in ((axes[0], "angle_group_deg", "angle to the nearest parallel-group direction (deg)"),
                           (axes[1], "angle_laser_deg", "angle between view and laser (deg)")):
        for metric, name, marker in (("sse_L", "attenuation scaled (default)", "o"),
                                     ("sse_L_thesis", "attenuation thesis", "x")):
            pts = [(float(r[key]), number(r[metric])) for r in rows if number(r[metric]) is not None]
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, marker=marker, label=name, alpha=0.7)
        ax.set_xlabel(label)
        ax.set_ylabel("SSE(L), FOLAR vs ray-march step 0.01")
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("where FOLAR fails: view directions around the particle")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


def roll(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    panels = ((axes[0], "tau", "sse", "normalised SSE, tau (R)"), (axes[1], "L", "sse", "normalised SSE, L (G)"),
              (axes[2], "L", "rmse", "RMSE, L (G)"))
    for ax, channel, metric, title in panels:
        for method, marker in (("FOLAR", "o"), ("particle", "s")):
            pts = sorted((float(r["roll_deg"]), number(r[metric])) for r in rows
                         if r["method"] == method and r["channel"] == channel and number(r[metric]) is not None)
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=marker,
                    label="FOLAR" if method == "FOLAR" else "classic particle fog")
        ax.set_xlabel("head roll (deg)")
        ax.set_ylabel(title + " against the ray-march")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("head roll: error against the ray-march of the same pose (Group 1)")
    fig.tight_layout()
    fig.savefig(png_path, dpi=110)


def stereo(csv_path, png_path):
    rows = list(csv.DictReader(open(csv_path)))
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
                                ys.append(v)
                ax.bar(xs, ys, width, label=f"{method}, {eye}", color=f"C{mi}", alpha=(1.0, 0.7, 0.4)[ei],
                       hatch=("", "", "//")[ei])
        ax.set_xticks(range(len(scenes)))
        ax.set_xticklabels(scenes)
        ax.set_ylabel("normalised SSE against the ray-march")
        ax.set_title(f"stereo eyes: {channel}")
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=7, ncol=len(methods), loc="lower center")
    fig.suptitle("stereo: each eye and the binocular difference (left - right) against the ray-march")
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    fig.savefig(png_path, dpi=110)


if __name__ == "__main__":
    {"speed": speed, "failure": failure, "roll": roll, "stereo": stereo}[sys.argv[1]](sys.argv[2], sys.argv[3])
