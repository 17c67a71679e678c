#!/usr/bin/python3
"""Per program output folder, the blood pool's voxels per slice at the result's end-diastolic and end-systolic
frames (summary.json's pool_slice_voxels): each slice's end-systolic pool over its end-diastolic one, and its share
of the end-diastolic pool. The first and last slice the pool holds are starred: where one of them grows by 1.1 or
more and holds at least 5% of the pool, the program flags the result (BloodPoolEndSliceGrowth).

Usage: /usr/bin/python3 scripts/pool-end-slices.py RUN_DIR...
"""
import json
import os
import sys

import numpy as np


def main():
    if len(sys.argv) < 2 or any(not os.path.isfile(os.path.join(d, "summary.json")) for d in sys.argv[1:]):
        sys.exit(__doc__ + "\nerror: every RUN_DIR must hold a summary.json")
    for run in sys.argv[1:]:
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        voxels = np.array(summary["pool_slice_voxels"], float)[:, :, 0]  # frame, slice; [:, :, 1] the voxels its level is judged on
        slices = summary["pool_slices"]
        ed, es = summary["end_diastolic_frame"], summary["end_systolic_frame"]
        pool = voxels[ed].sum()
        held = [k for k in range(voxels.shape[1]) if voxels[ed, k] > 0 or voxels[es, k] > 0]
        cells = []
        for k in held:
            ratio = voxels[es, k] / voxels[ed, k] if voxels[ed, k] > 0 else float("inf")
            star = "*" if k in (held[0], held[-1]) else ""
            cells.append(f"{star}{slices[k]}: {ratio:.2f} ({voxels[es, k] / pool:.3f})")
        print(f"{run}: ED frame {ed}, ES frame {es}, EF {100 * summary['ejection_fraction']:.1f}%, "
              f"{len(summary['warnings'])} warnings; slice: ES/ED (ES share of the ED pool)")
        print("  " + ", ".join(cells))


if __name__ == "__main__":
    main()
