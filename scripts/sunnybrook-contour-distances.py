#!/usr/bin/python3
"""Per expert contour of a Sunnybrook study: the mean distance from the contour's points to the program's mesh cut by
that slice (mm), and the cut's area over the contour's, for one or more runs side by side.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/sunnybrook-contour-distances.py STUDY_DIR RUN...
STUDY_DIR is e.g. ../shared/data/sunnybrook/SC-HF-I-1; RUN a folder the program wrote (frame_NNN.vtp).
"""
import sys

import mesh_cut
import sunnybrook_study


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    study = sunnybrook_study.Study(sys.argv[1])
    runs = sys.argv[2:]
    pixel_area = study.spacing[0] ** 2
    print("phase  slice  contour area (mm^2)" + "".join(f" | {run}: distance (mm), area ratio" for run in runs))
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        area = mesh_cut.centroid_and_area(points)[1] * pixel_area
        row = f"{phase:5d}  {z:5d}  {area:19.0f}"
        for run in runs:
            mesh = mesh_cut.read_mesh(f"{run}/frame_{phase:03d}.vtp")
            loops = mesh_cut.slice_cut(mesh, study.origin, study.direction, study.spacing, z)
            if not loops:
                row += " | no cut"
                continue
            distance = mesh_cut.distances_to_loops(points, loops).mean() * study.spacing[0]
            cut = sum(mesh_cut.centroid_and_area(loop)[1] for loop in loops) * pixel_area
            row += f" | {distance:5.2f} {cut / area:5.2f}"
        print(row)


if __name__ == "__main__":
    main()
