"""Markdown tables of a report's metrics.json, for docs/measurements.md.

    python3 scripts/report_tables.py out/metrics.json

Per scene, the main methods' error against f64 Phong (8-bit LSB: max,
p99, mean, pixels over 1 LSB, arithmetic max) and host ns per covered
pixel; then ns/px per scene against the euc peer's, measured in the
same run.
"""
import json
import sys

METHODS = [
    "flat", "gouraud", "phong", "adaptive", "direct", "second-diff", "forward-diff",
    "segments-auto", "segments-2", "segments-4", "bisection-4", "peer-euc",
]
report = json.load(open(sys.argv[1]))
fmt = lambda x, p: "-" if x is None else f"{x:.{p}f}"
for scene in report["scenes"]:
    print(
        f"**{scene['name']}** ({scene['triangles']} triangles, {scene['pixels']} px, "
        f"coverage mismatch {scene['coverage_mismatch']})\n"
    )
    print("| method | max | p99 | mean | px > 1 LSB | arith max | ns/px |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    by = {m["method"]: m for m in scene["methods"]}
    for name in METHODS:
        m = by.get(name)
        if m is None:
            continue
        print(
            f"| {name} | {fmt(m['max_err'], 2)} | {fmt(m['p99_err'], 2)} | {fmt(m['mean_err'], 3)} "
            f"| {m['pixels_over_1lsb']} | {fmt(m['max_arith_err'], 4)} | {fmt(m['ns_per_px'], 1)} |"
        )
    print()
print("Host ns per covered pixel, prepare included, against the euc peer's (same run):\n")
print("| scene | gouraud | forward-diff | adaptive | phong | peer-euc | gouraud / euc | forward-diff / euc |")
print("|---|---:|---:|---:|---:|---:|---:|---:|")
for scene in report["scenes"]:
    ns = {m["method"]: m["ns_per_px"] for m in scene["methods"]}
    e = ns["peer-euc"]
    print(
        f"| {scene['name']} | {ns['gouraud']:.1f} | {ns['forward-diff']:.1f} | {ns['adaptive']:.1f} "
        f"| {ns['phong']:.1f} | {e:.1f} | {ns['gouraud'] / e:.2f} | {ns['forward-diff'] / e:.2f} |"
    )
