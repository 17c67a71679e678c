#!/usr/bin/python3
"""How much the program's result on one study depends on the box: the same run with the box as given and with it
grown, shrunk and moved in-plane by a few voxels, side by side.

Two users do not draw the same box, and the finder's box differs from the experts' (issue #15 asks the two runs to
agree within 0.02 Dice and 0.2 mm). A result that moves more than that when the box moves by a few voxels is not
yet a measurement; this script shows by how much, and which of the pool's decisions changed with the box (the
slices split alone or higher).

Usage:
  /usr/bin/python3 scripts/box-sensitivity.py OUT INPUT I0 J0 K0 I1 J1 K1 [--step PX] [--only NAME,...] [--reuse]
      [-- PROGRAM_ARGUMENTS...]

OUT gets one folder per variant (OUT/given, OUT/grown, OUT/shrunk, OUT/plusi, OUT/minusi, OUT/plusj, OUT/minusj),
its log beside it, and OUT/table.md; the last line of the table is the
largest change against the given box. --reuse: a variant whose folder already holds a summary.json is read, not run
again (its exit status and time are then shown as "-"). PROGRAM_ARGUMENTS go to every run, after the defaults
(--threshold auto): give the experts' outlines there so that the table has their distance and
Dice, e.g. for Sunnybrook `-- --reference STUDY/contours/i-contours`, for ACDC
`-- --reference-labels 0 ed_gt.nii.gz --reference-labels ES es_gt.nii.gz --reference-label 3`.
The program is this repository's build/bin/dynamic-surface, or $DYNAMIC_SURFACE_PROGRAM.
"""
import json
import math
import os
import subprocess
import sys
import time

VARIANTS = {
    # name: (change of i0, j0, i1, j1) in units of the step
    "given": (0, 0, 0, 0),
    "grown": (-1, -1, 1, 1),
    "shrunk": (1, 1, -1, -1),
    "+i": (1, 0, 1, 0),
    "-i": (-1, 0, -1, 0),
    "+j": (0, 1, 0, 1),
    "-j": (0, -1, 0, -1),
}


def program():
    here = os.path.dirname(os.path.abspath(__file__))
    return os.environ.get("DYNAMIC_SURFACE_PROGRAM", os.path.join(here, "..", "build", "bin", "dynamic-surface"))


def parse(argv):
    if "--" in argv:
        cut = argv.index("--")
        argv, extra = argv[:cut], argv[cut + 1:]
    else:
        extra = []
    step, only, reuse = 5, list(VARIANTS), False
    rest = []
    k = 0
    while k < len(argv):
        if argv[k] == "--step":
            try:
                step = int(argv[k + 1])
            except (IndexError, ValueError):
                step = 0
            if step < 1:
                sys.exit("error: --step needs a whole number of voxels >= 1")
            k += 2
        elif argv[k] == "--reuse":
            reuse = True
            k += 1
        elif argv[k] == "--only":
            if k + 1 >= len(argv):
                sys.exit(f"error: --only needs a comma-separated list of: {', '.join(VARIANTS)}")
            only = argv[k + 1].split(",")
            unknown = [v for v in only if v not in VARIANTS]
            if unknown:
                sys.exit(f"error: --only: unknown variant {unknown[0]!r}; allowed: {', '.join(VARIANTS)}")
            k += 2
        else:
            rest.append(argv[k])
            k += 1
    if len(rest) != 8:
        sys.exit(__doc__)
    try:
        box = [int(v) for v in rest[2:]]
    except ValueError:
        sys.exit("error: the box is six whole voxel indices I0 J0 K0 I1 J1 K1")
    if not os.path.exists(rest[1]):
        sys.exit(f"error: the input {rest[1]!r} does not exist (give an image file or a folder of DICOM files)")
    if not os.access(program(), os.X_OK):
        sys.exit(f"error: no program at {program()!r}: build it (./run build) or set DYNAMIC_SURFACE_PROGRAM")
    return rest[0], rest[1], box, step, only, reuse, extra


def measures(summary):
    """(mean distance over the reference frames, their mean Dice, EF in %, ED frame, ES frame)."""
    ref = summary.get("reference", {}).get("frames", [])
    distance = sum(f["mean_distance_mm"] for f in ref) / len(ref) if ref else float("nan")
    dice = sum(f["mean_slice_dice"] for f in ref) / len(ref) if ref else float("nan")
    return (distance, dice, 100 * summary["ejection_fraction"], summary["end_diastolic_frame"],
            summary["end_systolic_frame"])


def spread(results):
    """The largest change of each measure against the given box's run, over the other variants."""
    if "given" not in results or len(results) < 2:
        return ""
    d0, c0, e0, _, _ = results["given"]
    others = [m for name, m in results.items() if name != "given"]
    agreement = (f"distance {max(abs(m[0] - d0) for m in others):.2f} mm, Dice {max(abs(m[1] - c0) for m in others):.3f}, "
                 if all(math.isfinite(m[0]) for m in results.values()) else "")
    return (f"largest change against the given box over {len(others)} other boxes: {agreement}EF "
            f"{max(abs(m[2] - e0) for m in others):.1f} points; ED frames {sorted({m[3] for m in results.values()})}, "
            f"ES frames {sorted({m[4] for m in results.values()})}")


def row(name, box, status, seconds, s):
    """The table's row of one run; s its summary, None where the run wrote none."""
    cells = [name, " ".join(map(str, box)), str(status), seconds]
    if s is None:
        return cells + ["(no summary)"] + [""] * 5
    ref = sorted(s.get("reference", {}).get("frames", []), key=lambda f: f["frame"])
    agreement = "; ".join(f"{f['frame']}: {f['mean_distance_mm']:.2f} mm, {f['mean_slice_dice']:.3f}" for f in ref)
    alone = ",".join(str(d["slice"]) for d in s.get("pool_darkened_slices", []))
    higher = ",".join(str(b["slice"]) for b in s.get("pool_brightened_slices", []))
    return cells + [
        f"{s['settings']['threshold']:.1f}",
        f"{s['end_diastolic_frame']} / {s['end_systolic_frame']}",
        f"{100 * s['ejection_fraction']:.1f}",
        agreement or "(no reference given)",
        alone or "-",
        higher or "-",
    ]


def main():
    out, image, box, step, only, reuse, extra = parse(sys.argv[1:])
    os.makedirs(out, exist_ok=True)
    header = ["box", "index box", "exit", "s", "threshold", "ED / ES", "EF %", "frame: distance, Dice",
              "split alone", "split higher"]
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    results = {}
    for name in only:
        di0, dj0, di1, dj1 = (step * d for d in VARIANTS[name])
        variant = [box[0] + di0, box[1] + dj0, box[2], box[3] + di1, box[4] + dj1, box[5]]
        folder = os.path.join(out, name.replace("+", "plus").replace("-", "minus"))
        command = [program(), image, "-o", folder, "--overwrite", "--quiet", "--threshold", "auto",
                   "--bbox-index", *map(str, variant), *extra]
        summary_path = os.path.join(folder, "summary.json")
        if reuse and os.path.isfile(summary_path):
            status, seconds = "-", "-"
        else:
            start = time.monotonic()
            with open(folder + ".log", "w") as log:
                status = subprocess.call(command, stdout=log, stderr=subprocess.STDOUT)
            seconds = f"{time.monotonic() - start:.0f}"
        summary = json.load(open(summary_path)) if os.path.isfile(summary_path) else None
        lines.append("| " + " | ".join(row(name, variant, status, seconds, summary)) + " |")
        print(lines[-1], flush=True)
        if summary is not None:
            results[name] = measures(summary)
    lines.append("")
    lines.append(spread(results))
    print(lines[-1])
    open(os.path.join(out, "table.md"), "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
