#!/usr/bin/python3
"""Plots of `shadeproof formulas` JSON: bits of error per formula and variant (worst set), and
error against time per formula. Usage: formulas_plot.py formulas.json OUT_DIR"""
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(path, out):
    report = json.loads(Path(path).read_text())
    rows = report["measurements"]
    formulas = [f["name"] for f in report["formulas"]]
    variants = report["variants"]
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)

    # Bits of error: per formula and variant the worst set's max bits (NaN-free points only).
    fig, ax = plt.subplots(figsize=(12, 5))
    width = 0.8 / len(variants)
    for k, v in enumerate(variants):
        xs, ys = [], []
        for i, f in enumerate(formulas):
            bits = [r["max_bits"] for r in rows if r["formula"] == f and r["variant"] == v]
            if bits:
                xs.append(i + k * width)
                ys.append(max(bits))
        ax.bar(xs, ys, width, label=v)
    ax.set_xticks([i + 0.4 for i in range(len(formulas))])
    ax.set_xticklabels(formulas, rotation=60, ha="right", fontsize=8)
    ax.set_ylabel("max bits of error, worst input set")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "formulas_bits.png", dpi=110)

    # Error against time: each variant a point per formula (mean over its sets).
    fig, ax = plt.subplots(figsize=(8, 6))
    for v in variants:
        xs, ys = [], []
        for f in formulas:
            sel = [r for r in rows if r["formula"] == f and r["variant"] == v and r["ns_per_eval"] is not None]
            if sel:
                xs.append(sum(r["ns_per_eval"] for r in sel) / len(sel))
                ys.append(sum(r["mean_bits"] for r in sel) / len(sel))
        ax.scatter(xs, ys, label=v, s=18)
    ax.set_xscale("log")
    ax.set_xlabel("ns per evaluation (" + report["machine"] + ")")
    ax.set_ylabel("mean bits of error, averaged over the sets")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "formulas_error_vs_time.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
