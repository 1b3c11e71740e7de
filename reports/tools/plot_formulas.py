#!/usr/bin/python3
"""The plots of `shadeproof formulas --out DIR` (run by the command itself):

  formulas_bits.png        max bits of error, per formula (row) and variant (column), over the
                           formula's input sets (the nan_inf_inputs set is reported apart);
  formulas_error_time.png  per formula, each variant as one point: ns per evaluation (mean over
                           the sets) against max bits of error.

Usage: plot_formulas.py formulas.json OUT_DIR
"""
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

SKIP_SETS = {"nan_inf_inputs"}


def per_formula(rows, formula, variant):
    mine = [r for r in rows if r["formula"] == formula and r["variant"] == variant]
    if any("failure" in r for r in mine):
        return None, None  # a user's variant that crashed or hung on a set: no figure at all
    sel = [r for r in mine if r["input_set"] not in SKIP_SETS and r["compared"] > 0]
    if not sel:
        return None, None
    bits = max(r["max_bits"] for r in sel)
    times = [r["ns_per_eval"] for r in sel if r["ns_per_eval"] is not None]
    return bits, (sum(times) / len(times) if times else None)


def short(variant):
    return variant.replace("fast_accurate_", "acc/").replace("fast_fast_", "fast/")


def bits_plot(report, out):
    formulas = [f["name"] for f in report["formulas"]]
    variants = report["variants"]
    rows = report["measurements"]
    grid = [[per_formula(rows, f, v)[0] for v in variants] for f in formulas]
    fig, ax = plt.subplots(figsize=(1.1 * len(variants) + 3, 0.26 * len(formulas) + 1.2))
    values = [[math.nan if b is None else b for b in row] for row in grid]
    image = ax.imshow(values, aspect="auto", cmap="viridis_r", vmin=0, vmax=24)
    for i, row in enumerate(grid):
        for j, b in enumerate(row):
            label = "—" if b is None else f"{b:.1f}"
            ax.text(j, i, label, ha="center", va="center", fontsize=6,
                    color="white" if b is not None and b > 12 else "black")
    ax.set_xticks(range(len(variants)))
    ax.set_xticklabels([short(v) for v in variants], rotation=30, ha="right", fontsize=7)
    ax.set_yticks(range(len(formulas)))
    ax.set_yticklabels(formulas, fontsize=7)
    ax.set_title("max bits of error (log2(1 + ulp)), worst input set; — not measured", fontsize=8)
    fig.colorbar(image, ax=ax, fraction=0.04, pad=0.02).ax.tick_params(labelsize=6)
    fig.tight_layout()
    fig.savefig(out / "formulas_bits.png", dpi=72)
    plt.close(fig)


def error_time_plot(report, out):
    formulas = [f["name"] for f in report["formulas"]]
    variants = report["variants"]
    rows = report["measurements"]
    cols = 6
    nrows = math.ceil(len(formulas) / cols)
    fig, axes = plt.subplots(nrows, cols, figsize=(2.2 * cols, 1.7 * nrows), squeeze=False)
    markers = "os^vDP*X"
    timed = False
    for k, f in enumerate(formulas):
        ax = axes[k // cols][k % cols]
        for j, v in enumerate(variants):
            bits, ns = per_formula(rows, f, v)
            if bits is None or ns is None:
                continue
            timed = True
            ax.scatter([ns], [bits], s=14, marker=markers[j % len(markers)], label=short(v))
        ax.set_xscale("log")
        # Narrow ranges of a log axis get crowded minor labels: keep the major ones only.
        ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
        ax.xaxis.set_major_locator(matplotlib.ticker.LogLocator(numticks=3))
        ax.set_title(f, fontsize=6)
        ax.tick_params(labelsize=5)
    for k in range(len(formulas), nrows * cols):
        axes[k // cols][k % cols].axis("off")
    handles, labels = [], []
    for ax in axes.flat:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    fig.legend(handles, labels, loc="lower right", fontsize=7, ncol=2)
    fig.suptitle("max bits of error (y) against ns per evaluation (x, log) — "
                 + report.get("machine", ""), fontsize=7)
    fig.tight_layout(rect=(0, 0, 1, 0.97))
    if timed:
        fig.savefig(out / "formulas_error_time.png", dpi=72)
    plt.close(fig)


def main(path, out):
    report = json.loads(Path(path).read_text())
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    bits_plot(report, out)
    error_time_plot(report, out)
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
