#!/usr/bin/env python3
"""Per-ISA table of ns per fragment (median, min-max over the repetitions) from folar_isa_bench's
JSON output:
  build/benchmarks/folar_isa_bench --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true \
      --benchmark_format=json > isa.json && python3 benchmarks/isa_table.py isa.json"""
import json
import statistics
import sys

runs = [b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("run_type") == "iteration"]
rows, isas = {}, []
for b in runs:
    name = b["run_name"]
    stage, isa = name.split("/")[0][3:], name.split("/")[1]
    if isa not in isas:
        isas.append(isa)
    if "time_per_fragment" in b:
        value = b["time_per_fragment"] * 1e9
    elif "fragment_over_density" in b:
        value = b["fragment_over_density"]
    elif "plus_over_thesis" in b:
        value = b["plus_over_thesis"]
    else:
        continue
    rows.setdefault(stage, {}).setdefault(isa, []).append(value)

order = ["scalar", "sse4", "avx2", "avx512"]
isas.sort(key=lambda i: order.index(i) if i in order else len(order))
print("| stage | " + " | ".join(isas) + " |")
print("| --- |" + " ---: |" * len(isas))
stages = ["Noise", "Fbm", "FbmFormTable", "FbmFormArithmetic", "FbmFormGradient49", "FbmFormTableGradient49",
          "Density", "DensityTile", "FacetTracing", "RaymapSample", "FacetSample", "FacetSampleTile", "IlsmSample",
          "LaserStagesTile", "Coloring", "FolarFragment", "FolarFragmentTile", "FolarFragmentTile2Threads",
          "FolarPlusFragment", "FolarPlusFragmentTile", "ParticleFragment", "FragmentOverDensity",
          "FragmentOverDensityTile", "PlusOverThesis", "PlusOverThesisTile"]
for stage in sorted(rows, key=lambda s: stages.index(s) if s in stages else len(stages)):
    per = rows[stage]
    cells = []
    for isa in isas:
        v = per.get(isa)
        if not v:
            cells.append("")
            continue
        fmt = "%.2f" if "Over" in stage else "%.1f"
        cells.append((fmt + " (" + fmt + "-" + fmt + ")") % (statistics.median(v), min(v), max(v)))
    print("| " + stage + " | " + " | ".join(cells) + " |")
