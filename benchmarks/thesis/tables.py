#!/usr/bin/env python3
"""Markdown tables for RESULTS.md from the output of run_all.sh (standard library only).

    benchmarks/thesis/tables.py RESULTS_DIR [--eta EXPERIMENT …]

Prints: valid counts per experiment (with the split by α > λ and by β, the thesis' qualitative
findings of docs/experiment.md, for thesis-compatible sweeps how many valid paths also pass the capsule
body and motion check, the safety margin and how many valid paths graze an obstacle), the valid and
grazing counts of each experiment side by side for every safety margin it was run with (mode
directories MODE-marginM/ beside MODE/), the octant of valid weights as a 7 × 9 grid per experiment, and for each
experiment named with --eta (e.g. thesis-compat/planar-eq49-obs1; default: every δ = 1 planar
experiment) the η1…η6 of its valid paths, raw and normalised to [0, 1] across those paths
(min → 0, max → 1; a measure equal on every path gives 0), like the thesis' Tables 4.3/4.4.
"""
import csv
import json
import math
import pathlib
import statistics
import sys

ETAS = [f"eta{k}" for k in range(1, 7)]
GRAZING = 1e-6  # cm: a clearance this small is numerically zero (crplan::kGrazingClearance)


def load(directory):
    """{name: (summary, rows)} for every finished sweep under `directory`, in name order."""
    experiments = {}
    for summary_path in sorted(directory.glob("**/summary.json")):
        name = str(summary_path.parent.relative_to(directory))
        with open(summary_path) as f:
            summary = json.load(f)
        with open(summary_path.parent / "runs.csv", newline="") as f:
            rows = list(csv.DictReader(f))
        for row in rows:
            for key in row:
                row[key] = int(row[key]) if key in ("index", "states_leg1", "states_leg2", "valid") else float(row[key])
        experiments[name] = (summary, rows)
    return experiments


def share(rows):
    valid = sum(r["valid"] for r in rows)
    return f"{valid}/{len(rows)}" if rows else "–"


def capsule_clean(summary):
    """Thesis-compatible sweeps: how many valid paths also pass the capsule body and motion check."""
    runs = [r for r in summary["runs"] if r["valid"]]
    if not summary["thesis_compat"]:
        return "(same)"
    return f"{sum(r['capsule_check'] == 'valid' for r in runs)}/{len(runs)}"


def margin(summary):
    """The sweep's safety margin (cm); sweeps from before the key had none, i.e. 0."""
    return summary.get("safety_margin", 0.0)


def grazing(rows):
    """Valid paths whose least capsule clearance is numerically zero; '–' for sweeps that did not record it."""
    if not rows or "min_clearance" not in rows[0]:
        return "–"
    return str(sum(r["valid"] and r["min_clearance"] < GRAZING for r in rows))


def counts_table(experiments):
    lines = [
        "| experiment | δ | margin (cm) | valid | grazing | α > λ | α ≤ λ | β ≤ α | β > α | valid, capsule-clean | "
        "sweep time (s) | median run (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, (summary, rows) in experiments.items():
        lines.append(
            "| {} | {:g} | {:g} | {}/{} | {} | {} | {} | {} | {} | {} | {:.1f} | {:.2f} |".format(
                name, summary["step"], margin(summary), summary["valid_count"], summary["runs_count"],
                grazing(rows),
                share([r for r in rows if r["alpha"] > r["lambda"]]),
                share([r for r in rows if r["alpha"] <= r["lambda"]]),
                share([r for r in rows if r["beta"] <= r["alpha"]]),
                share([r for r in rows if r["beta"] > r["alpha"]]),
                capsule_clean(summary),
                summary["time_s"], statistics.median(r["time_s"] for r in rows)))
    return "\n".join(lines)


def margin_table(experiments):
    """Valid and grazing counts per experiment and margin, side by side; None without a margin > 0."""
    by_experiment = {}
    for name, (summary, rows) in experiments.items():
        mode, experiment = name.split("/", 1)
        mode = mode.split("-margin")[0]
        by_experiment.setdefault(f"{mode}/{experiment}", {})[margin(summary)] = (summary, rows)
    margins = sorted({m for runs in by_experiment.values() for m in runs})
    if margins == [0.0]:
        return None
    head = "| experiment | " + " | ".join(f"valid at {m:g} cm | grazing at {m:g} cm" for m in margins) + " |"
    lines = [head, "|---|" + "---|---|" * len(margins)]
    for name, runs in by_experiment.items():
        if len(runs) < 2:
            continue
        cells = []
        for m in margins:
            summary, rows = runs.get(m, (None, None))
            cells += ["–", "–"] if summary is None else \
                [f"{summary['valid_count']}/{summary['runs_count']}", grazing(rows)]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def octant(rows):
    """Rows a = 7π/16 (top, λ large) … π/16, labelled a=7 … a=1; columns b = 0 … 8π/16 (β grows to
    the right); '●' valid, '·' not, ' ' not run; the last line is (0, 0, 1)."""
    valid = {r["index"]: r["valid"] for r in rows}
    mark = lambda i: " " if i not in valid else ("●" if valid[i] else "·")
    lines = []
    for a in range(7, 0, -1):
        cells = " ".join(mark(9 * (a - 1) + b) for b in range(9))
        lines.append(f"a={a}  {cells}")
    lines.append(f"0,0,1 {mark(63)}")
    return lines


def octant_grids(experiments):
    names = list(experiments)
    out = ["```"]
    for start in range(0, len(names), 3):
        group = names[start:start + 3]
        grids = [octant(experiments[n][1]) for n in group]
        width = max(len(line) for grid in grids for line in grid) + 3
        width = max(width, max(len(n) for n in group) + 2)
        out.append("".join(n.ljust(width) for n in group))
        for k in range(len(grids[0])):
            out.append("".join(grid[k].ljust(width) for grid in grids))
        out.append("")
    out[-1] = "```"
    return "\n".join(out)


def normalised(rows):
    """Each η rescaled to [0, 1] over `rows`."""
    scaled = [{} for _ in rows]
    for eta in ETAS:
        values = [r[eta] for r in rows]
        low, high = min(values), max(values)
        for s, v in zip(scaled, values):
            s[eta] = 0.0 if high == low or not math.isfinite(high - low) else (v - low) / (high - low)
    return scaled


def eta_table(rows):
    valid = [r for r in rows if r["valid"]]
    if not valid:
        return "no valid paths"
    head = "| # | α | β | λ | states | " + " | ".join(f"η{k}" for k in range(1, 7)) + " | " + \
        " | ".join(f"η̂{k}" for k in range(1, 7)) + " |"
    lines = [head, "|" + "---|" * 17]
    for r, s in zip(valid, normalised(valid)):
        raw = " | ".join(f"{r[e]:.4g}" for e in ETAS)
        norm = " | ".join(f"{s[e]:.2f}" for e in ETAS)
        lines.append(f"| {r['index']} | {r['alpha']:.3f} | {r['beta']:.3f} | {r['lambda']:.3f} | "
                     f"{r['states_leg1'] + r['states_leg2']} | {raw} | {norm} |")
    return "\n".join(lines)


def main(argv):
    if len(argv) < 2:
        sys.exit(__doc__)
    experiments = load(pathlib.Path(argv[1]))
    if not experiments:
        sys.exit(f"{argv[1]}: no finished sweeps (summary.json) found")
    chosen = argv[argv.index("--eta") + 1:] if "--eta" in argv else \
        [n for n, (s, _) in experiments.items() if s["experiment"] == "planar" and s["step"] == 1]
    print("## Valid paths per experiment\n")
    print(counts_table(experiments))
    margins = margin_table(experiments)
    if margins:
        print("\n## Valid and grazing paths per safety margin\n")
        print(margins)
    print("\n## Which weights gave valid paths\n")
    print("Rows a = 7π/16 (top, λ = sin a large) … π/16; columns b = 0 … 8π/16 (β/α = tan b grows to the")
    print("right); ● valid, · not; the last line is (0, 0, 1).\n")
    print(octant_grids(experiments))
    for name in chosen:
        if name not in experiments:
            sys.exit(f"--eta {name}: no such finished sweep")
        print(f"\n### η of the valid paths: {name}\n")
        print(eta_table(experiments[name][1]))


if __name__ == "__main__":
    main(sys.argv)
