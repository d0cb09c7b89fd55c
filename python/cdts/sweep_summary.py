"""``python -m cdts.sweep summarize DIR``: a sweep's rates with 95 % Wilson intervals, as a
Markdown table (``summary.md``) and a figure (``summary.png``, ``summary.svg``), written into DIR.

balance-plate: the success rate per push magnitude, for each algebra and backend. ik-basin: the
convergence rate and the median iterations per start spread, for each task's formulations. Both
then say where two intervals at one level do not overlap, and how often algebras that solve the
same problem by the same formulation disagree on its outcome."""

import json
import math
import os
from collections import defaultdict

from .sweep import KEYS, read_table

#: The normal quantile of a two-sided 95 % interval.
Z95 = 1.959963984540054


def wilson(successes, n, z=Z95):
    """The Wilson score interval ``(low, high)`` of a binomial proportion."""
    if n == 0:
        return (0.0, 1.0)
    p, z2 = successes / n, z * z
    centre = (p + z2 / (2 * n)) / (1 + z2 / n)
    half = z * math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / (1 + z2 / n)
    # At no success (every success) the bound is exactly 0 (1); rounding would leave 1e-17 off.
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    return (low, 1.0 if successes == n else min(1.0, centre + half))


def _median(values):
    values = sorted(v for v in values if v is not None and math.isfinite(v))
    if not values:
        return None
    mid = len(values) // 2
    return values[mid] if len(values) % 2 else 0.5 * (values[mid - 1] + values[mid])


def _fmt(x, digits=3):
    return "–" if x is None else f"{x:.{digits}g}"


def _groups(rows, series, level, outcome):
    """``{series: {level: [rows]}}`` and each cell's ``(n, k, low, high)``."""
    cells = defaultdict(lambda: defaultdict(list))
    for r in rows:
        cells[tuple(r[s] for s in series)][r[level]].append(r)
    stats = {}
    for name, levels in cells.items():
        for x, rs in levels.items():
            k = sum(bool(r[outcome]) for r in rs)
            stats[name, x] = (len(rs), k, *wilson(k, len(rs)))
    return cells, stats


def _separations(stats, label, panel=lambda name: ()):
    """The pairs of series of one panel whose intervals at one level do not overlap."""
    found = []
    levels = sorted({x for _, x in stats})
    for x in levels:
        at = sorted((name, s) for (name, lx), s in stats.items() if lx == x)
        for i, (a, sa) in enumerate(at):
            for b, sb in at[i + 1:]:
                if panel(a) == panel(b) and (sa[3] < sb[2] or sb[3] < sa[2]):
                    found.append(f"at {label} {x:g}: {' '.join(a)} {sa[1]}/{sa[0]} vs {' '.join(b)} {sb[1]}/{sb[0]}")
    return found


def _disagreements(rows, problem, same, outcome):
    """``(disagreeing, compared)``: problems (same ``problem`` fields) on which rows that share
    ``same`` fields (and differ in algebra or backend) disagree on ``outcome``."""
    outcomes = defaultdict(set)
    for r in rows:
        outcomes[tuple(r[k] for k in problem + same)].add(bool(r[outcome]))
    return sum(len(v) > 1 for v in outcomes.values()), len(outcomes)


def _figure(cells, stats, panels, level_label, rate_label, path_stem):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plt.rcParams["svg.hashsalt"] = "cdts-sweep"
    names = sorted(cells)
    panel_names = sorted({panels(n) for n in names})
    cols = min(3, len(panel_names))
    rows = math.ceil(len(panel_names) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.flat[len(panel_names):]:
        ax.set_visible(False)
    for ax, panel in zip(axes.flat, panel_names):
        series = [n for n in names if panels(n) == panel]
        for i, name in enumerate(series):
            xs = sorted(cells[name])
            offset = (i - (len(series) - 1) / 2) * 0.012 * (max(xs) - min(xs) or 1)
            rate = [stats[name, x][1] / stats[name, x][0] for x in xs]
            low = [r - stats[name, x][2] for r, x in zip(rate, xs)]
            high = [stats[name, x][3] - r for r, x in zip(rate, xs)]
            ax.errorbar([x + offset for x in xs], rate, yerr=[low, high], marker="o", capsize=3,
                        label=" ".join(n for n in name if n != panel))
        ax.set_title(panel)
        ax.set_xlabel(level_label)
        ax.set_ylabel(rate_label)
        ax.set_ylim(-0.05, 1.05)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path_stem + ".png", dpi=110)
    fig.savefig(path_stem + ".svg", metadata={"Date": None})
    plt.close(fig)


def _table(cells, stats, header, passed, medians):
    """The Markdown rows: the series' fields and level (``header`` names them), the episodes and
    those that ``passed`` (its column's name), the rate with its interval, and the median of each
    of ``medians`` (``{row field: column name}``)."""
    names = header + ["episodes", passed, "rate", "95 % interval"] + [f"median {m}" for m in medians.values()]
    lines = ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]
    for name in sorted(cells):
        for x in sorted(cells[name]):
            n, k, low, high = stats[name, x]
            middle = [_fmt(_median([r[m] for r in cells[name][x]])) for m in medians]
            lines.append(f"| {' | '.join(name)} | {x:g} | {n} | {k} | {k / n:.2f} | [{low:.2f}, {high:.2f}] | "
                         + " | ".join(middle) + " |")
    return lines


def _balance(rows, out):
    cells, stats = _groups(rows, ("plant", "algebra", "backend"), "magnitude", "success")
    lines = _table(cells, stats, ["plant", "algebra", "backend", "push (N)"], "succeeded",
                   {"max_tilt_deg": "max tilt (deg)", "step_us_median": "MPC step (µs)"})
    _figure(cells, stats, lambda n: "balance-plate", "push magnitude (N)", "success rate (95 % Wilson interval)",
            os.path.join(out, "summary"))
    return lines, _separations(stats, "push (N)"), _disagreements(rows, ["seed", "magnitude", "pushes"], ["plant"], "success")


def _ik(rows, out):
    cells, stats = _groups(rows, ("task", "formulation", "algebra", "backend"), "spread", "converged")
    lines = _table(cells, stats, ["task", "formulation", "algebra", "backend", "spread (rad)"], "converged",
                   {"iterations": "iterations", "solve_us": "solve (µs)"})
    _figure(cells, stats, lambda n: n[0], "start spread (rad)", "convergence rate (95 % Wilson interval)",
            os.path.join(out, "summary"))
    problem = ["seed", "spread", "task"]
    return lines, _separations(stats, "spread (rad)", lambda n: n[0]), _disagreements(rows, problem, ["formulation"], "converged")


def summarize(out):
    """Writes ``summary.md``, ``summary.png`` and ``summary.svg`` into the sweep's directory
    ``out``; returns the Markdown."""
    if not os.path.isfile(os.path.join(out, "_sweep.json")):
        raise SystemExit(f"{out}: not a sweep's directory (no _sweep.json)")
    try:
        with open(os.path.join(out, "_sweep.json")) as f:
            kind = json.load(f)["kind"]
        rows = read_table(out).to_pylist()
    except (OSError, ValueError, KeyError) as e:  # pyarrow's errors are ValueErrors or OSErrors
        raise SystemExit(f"{out}: not a readable sweep: {e}") from None
    if not rows:
        raise SystemExit(f"{out}: no episodes yet")
    lines, separated, (disagree, compared) = (_balance if kind == "balance-plate" else _ik)(rows, out)
    keys = {tuple(r[k] for k in KEYS[kind]) for r in rows}
    text = [f"# {kind}: {len(rows)} episodes", "", *lines, "",
            f"Rows: {len(rows)}, distinct episodes: {len(keys)}.", ""]
    what = "succeeded" if kind == "balance-plate" else "converged"
    text.append(f"Algebras and backends solving the same problem by the same formulation disagree on whether it {what} "
                f"in {disagree} of {compared} problems.")
    text.append("")
    if separated:
        text.append("Intervals that do not overlap (95 % Wilson):")
        text.extend(f"- {s}" for s in separated)
    else:
        text.append("No two 95 % intervals at one level fail to overlap.")
    markdown = "\n".join(text) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(markdown)
    return markdown
