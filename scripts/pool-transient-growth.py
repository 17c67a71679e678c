#!/usr/bin/python3
"""Per program output folder, the runs of frames in which a slice's blood pool grew and fell back: those the program
cut as a neighbour taken in (summary.json's pool_transient_growth), and, over the pool as it was written
(pool_slice_voxels, after the cut), the largest growth left in any run of up to MAX_FRAMES frames (default 4): how
far each study lies from the bound (SeededBloodPoolImageFilter's MinimumTransientGrowth, 1.2).

Usage: /usr/bin/python3 scripts/pool-transient-growth.py [--max-frames N] RUN_DIR...
"""
import json
import os
import sys


def largest_growth(voxels, max_frames):
    """(growth, slice index in the box, first frame, run length, frames of the cycle) of the largest run left: every frame of the run over
    the larger of the two frames either side (cyclically)."""
    frames, slices = len(voxels), len(voxels[0])
    best = (0.0, None, None, None, frames)
    for z in range(slices):
        area = [voxels[t][z][0] for t in range(frames)]
        for length in range(1, min(max_frames, frames - 2) + 1):
            for first in range(frames):
                sides = max(area[(first - 1) % frames], area[(first + length) % frames])
                if sides <= 0:
                    continue
                growth = min(area[(first + k) % frames] for k in range(length)) / sides
                if growth > best[0]:
                    best = (growth, z, first, length, frames)
    return best


def main():
    args = sys.argv[1:]
    max_frames = 4
    if args[:1] == ["--max-frames"]:
        if len(args) < 2 or not args[1].isdigit() or int(args[1]) < 1:
            sys.exit(__doc__ + "\nerror: --max-frames takes a whole number of frames, at least 1")
        max_frames, args = int(args[1]), args[2:]
    if not args or any(not os.path.isfile(os.path.join(d, "summary.json")) for d in args):
        sys.exit(__doc__ + "\nerror: every RUN_DIR must hold a summary.json")
    for run in args:
        with open(os.path.join(run, "summary.json")) as f:
            summary = json.load(f)
        cut = summary.get("pool_transient_growth", [])
        print(run)
        for c in cut:
            last = (c["first_frame"] + c["frames"] - 1) % len(summary["pool_slice_voxels"])
            print(f"  cut: slice {c['slice']}, frames {c['first_frame']}-{last}, "
                  f"growth {c['growth']:.2f}, {c['dropped_voxels']} voxels taken out")
        if not cut:
            print("  cut: none")
        growth, z, first, length, frames = largest_growth(summary["pool_slice_voxels"], max_frames)
        slices = summary["pool_slices"]
        if z is None:
            print("  left: no run")
        else:
            print(f"  left: largest growth {growth:.2f} (slice {slices[z]}, frames {first}-{(first + length - 1) % frames})")


if __name__ == "__main__":
    main()
