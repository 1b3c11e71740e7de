#!/usr/bin/python3
"""Error against run time, from a shadeproof summary.json (docs/harness.md).

    plot_error_time.py OUT_DIR

Reads OUT_DIR/summary.json and writes, log-log, one point per configuration:
  OUT_DIR/error_time.png                 all scenes: total median time of the scenes the
                                         configuration rendered, largest max_abs among them;
  OUT_DIR/scenes/<scene>/error_time.png  each scene: its median time and max_abs.
The error is the largest absolute channel error against the truth of the same visibility
over the pixels both cover: the truth, or the render's "error-against" (POV-Ray against
reference-raycast, the truth in raycast visibility; its point is labelled "(vs ...)"). The
truth and reference-raycast have error 0 by definition and an exact match has 0 too: all are drawn on
the floor line (ERROR_FLOOR) and labelled. The Pareto front (no other point both faster and
at most as wrong) is drawn as a line and its points ringed.

Exit codes: 0 written, 3 matplotlib is not installed (message on stderr), 2 bad input.
"""
import json
import math
import os
import sys

ERROR_FLOOR = 1e-10  # where error 0 is drawn on the log axis


def pareto_front(points):
    """Indices of points (t, e) not dominated: no other with t' <= t and e' <= e, one strictly."""
    front = []
    for i, (t, e) in enumerate(points):
        dominated = any((t2 <= t and e2 <= e) and (t2 < t or e2 < e)
                        for j, (t2, e2) in enumerate(points) if j != i)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: points[i][0])


def series(scenes):
    """{configuration: (seconds, max_abs error)} over the given scenes."""
    seconds, errors, count = {}, {}, {}
    for scene in scenes:
        for render in scene["renders"]:
            if render["status"] != "rendered":
                continue
            name = render["configuration"]
            # The truth and reference-raycast (the truth in raycast visibility) are truths
            # themselves: "error-against" is null. Older summaries have no such key.
            against = render.get("error-against", None if name == "truth" else "truth")
            if against is None:
                error = 0.0
            elif not render["error"]:
                continue  # no truth to measure against
            else:
                error = float(render["error"].get("max_abs", "nan"))
                if against != "truth":
                    name = f"{name} (vs {against})"

            seconds[name] = seconds.get(name, 0.0) + float(render["timing"]["median"])
            errors[name] = max(errors.get(name, 0.0), error)
            count[name] = count.get(name, 0) + 1
    return {n: (seconds[n], errors[n]) for n in seconds}


def plot(plt, data, title, path):
    names = sorted(data)
    points = [(max(data[n][0], 1e-6), data[n][1]) for n in names]
    drawn = [(t, e if e > 0 and math.isfinite(e) else (ERROR_FLOOR if e == 0 else 1.0))
             for t, e in points]
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=100)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.scatter([p[0] for p in drawn], [p[1] for p in drawn], color="tab:blue", zorder=3)
    on_floor = 0
    for name, (t, e), (_, raw) in zip(names, drawn, points):
        label = name + (" (error 0)" if raw == 0 else "")
        # Labels of points on the floor line are stacked, so that truths of similar times
        # (the truth, reference-raycast) do not print over each other.
        lift = 4
        if raw == 0:
            lift += 11 * on_floor
            on_floor += 1
        ax.annotate(label, (t, e), textcoords="offset points", xytext=(5, lift), fontsize=8)
    front = pareto_front(drawn)
    ax.plot([drawn[i][0] for i in front], [drawn[i][1] for i in front], color="tab:red",
            linestyle="--", zorder=2, label="Pareto front")
    ax.scatter([drawn[i][0] for i in front], [drawn[i][1] for i in front], s=120,
               facecolors="none", edgecolors="tab:red", zorder=4)
    ax.axhline(ERROR_FLOOR, color="0.7", linewidth=0.8)
    ax.set_xlabel("run time, seconds (median)")
    ax.set_ylabel("max abs error against the truth\n(of the same visibility)")
    ax.set_title(title)
    ax.legend(loc="best", fontsize=8)  # the least overlap with the points
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main(argv):
    if len(argv) != 2:
        print("usage: plot_error_time.py OUT_DIR", file=sys.stderr)
        return 2
    out = argv[1]
    try:
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)
    except (OSError, ValueError) as e:
        print(f"{out}/summary.json: {e}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (Debian: python3-matplotlib)", file=sys.stderr)
        return 3
    scenes = summary["scenes"]
    overall = series(scenes)
    if overall:
        plot(plt, overall, f"all {len(scenes)} scenes: error against run time",
             os.path.join(out, "error_time.png"))
    for scene in scenes:
        data = series([scene])
        folder = os.path.join(out, "scenes", scene["name"])
        if data and os.path.isdir(folder):
            plot(plt, data, f"{scene['name']}: error against run time",
                 os.path.join(folder, "error_time.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
