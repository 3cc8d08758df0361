#!/usr/bin/env python3
"""The figures of runs on the Mitsuba test set (docs/MITSUBA.md), one row per run, against issue 24's targets.

    python3 bench/mitsuba_table.py runs/gold runs/steel ...        # each RUN/metrics.json written by `eval`

A figure the run's metrics lack prints as a dash; a figure that misses its target is marked with a cross.
"""

import json
import sys
from pathlib import Path

# (column, path into metrics.json, target test, format)
COLUMNS = [
    ("Chamfer ÷ radius", ("chamfer", "fraction_of_gt_radius", "chamfer"), lambda v: v <= 0.01, lambda v: f"{100 * v:.2f} %"),
    ("masked test PSNR", ("mean_masked_psnr",), lambda v: v >= 28, lambda v: f"{v:.2f} dB"),
    ("median normal error", ("normals", "median_deg"), lambda v: v <= 5, lambda v: f"{v:.1f}°"),
    ("albedo PSNR (aligned)", ("materials", "albedo", "psnr_least_squares"), None, lambda v: f"{v:.2f} dB"),
    ("mean albedo", ("materials", "albedo_mean", "predicted"), None, lambda v: "(" + ", ".join(f"{c:.2f}" for c in v) + ")"),
    ("roughness MSE", ("materials", "roughness_mse"), lambda v: v <= 0.02, lambda v: f"{v:.3f}"),
    ("F₀ PSNR", ("materials", "specular_reflectance", "psnr"), lambda v: v >= 20, lambda v: f"{v:.2f} dB"),
    ("mean F₀", ("materials", "specular_reflectance", "mean_predicted"), None,
     lambda v: "(" + ", ".join(f"{c:.2f}" for c in v) + ")"),
    ("relit PSNR (masked)", ("materials", "relit", "mean_masked_psnr"), lambda v: v >= 26, lambda v: f"{v:.2f} dB"),
]


def dig(doc, path):
    for key in path:
        if not isinstance(doc, dict) or key not in doc:
            return None
        doc = doc[key]
    return doc


def is_metal(run):
    meta = dig(json.loads((run / "run.json").read_text()), ("dataset", "data"))
    meta = Path(meta) / "metadata.json" if meta else None
    if meta and meta.is_file():
        return json.loads(meta.read_text()).get("material", {}).get("metallic", [0, 0])[0] > 0.5
    return False


def row(run):
    metrics = json.loads((run / "metrics.json").read_text())
    metal = is_metal(run)
    cells = [run.name]
    for name, path, target, fmt in COLUMNS:
        v = dig(metrics, path)
        if v is None:
            cells.append("—")
            continue
        if name == "albedo PSNR (aligned)" and not metal:
            target = lambda x: x >= 25  # noqa: E731
        if name == "mean albedo":
            target = (lambda x: max(x) <= 0.05) if metal else None
        mark = "" if target is None or target(v) else " ✗"
        cells.append(fmt(v) + mark)
    return "| " + " | ".join(cells) + " |"


def main():
    runs = [Path(a) for a in sys.argv[1:]]
    if not runs:
        sys.exit(__doc__)
    missing = [str(r) for r in runs if not (r / "metrics.json").is_file()]
    if missing:
        sys.exit(f"mitsuba_table.py: no metrics.json in {', '.join(missing)} (run `factored-neus eval RUN` first)")
    print("| run | " + " | ".join(c[0] for c in COLUMNS) + " |")
    print("|---|" + "---:|" * len(COLUMNS))
    for r in runs:
        print(row(r))


if __name__ == "__main__":
    main()
