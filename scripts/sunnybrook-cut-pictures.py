#!/usr/bin/python3
"""Image slices of a Sunnybrook study with a run's mesh cut (red) and the experts' endocardial contour (green), one
row per run, one column per slice: to see which structure each run's surface followed.

Usage:
  PYTHONPATH=build/python /usr/bin/python3 scripts/sunnybrook-cut-pictures.py STUDY_DIR OUT.png PHASE Z,Z,... RUN...
      [--crop X0 X1 Y0 Y1]

STUDY_DIR is e.g. ../shared/data/sunnybrook/SC-HF-I-2; PHASE the frame and Z the slices along the 4-D image's third
axis (the contour's instance is found from them, as the data's README places them); each RUN is a program output
folder holding frame_NNN.vtp. --crop: the pixel window shown (default 80 180 80 180), drawn four times enlarged.
Contour points are drawn at their pixel coordinates with pixel centres on integers, as the tests read them.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk

import mesh_cut
import sunnybrook_study

SCALE = 4
GAP = 8


def panel(study, contours, run, phase, z, crop):
    x0, x1, y0, y1 = crop
    images = study.images[phase]
    lo, hi = np.percentile(images[:, y0:y1, x0:x1], [1, 99.5])
    grey = np.clip((images[z, y0:y1, x0:x1] - lo) / (hi - lo) * 255, 0, 255).astype(np.uint8)
    grey = np.kron(grey, np.ones((SCALE, SCALE), np.uint8))
    rgb = np.stack([grey, grey, grey], -1)

    def draw(loop, colour):
        closed = np.vstack([loop, loop[:1]])
        for a, b in zip(closed[:-1], closed[1:]):
            for t in np.linspace(0.0, 1.0, 4 * SCALE):
                u = int(round((a[0] + t * (b[0] - a[0]) - x0 + 0.5) * SCALE))
                v = int(round((a[1] + t * (b[1] - a[1]) - y0 + 0.5) * SCALE))
                if 0 <= u < rgb.shape[1] and 0 <= v < rgb.shape[0]:
                    rgb[v, u] = colour

    if (phase, z) in contours:
        draw(contours[(phase, z)], (0, 220, 0))
    mesh = mesh_cut.read_mesh(f"{run}/frame_{phase:03d}.vtp")
    for loop in mesh_cut.slice_cut(mesh, study.origin, study.direction, study.spacing, z):
        draw(loop, (255, 0, 0))
    return rgb


def write_png(path, rgb):
    """rgb (rows from the top, 8-bit) as a PNG, by VTK's writer (whose rows run from the bottom)."""
    height, width = rgb.shape[:2]
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    image.GetPointData().SetScalars(numpy_to_vtk(np.ascontiguousarray(rgb[::-1]).reshape(-1, 3), deep=True))
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def main():
    args = sys.argv[1:]
    crop = (80, 180, 80, 180)
    if "--crop" in args:
        k = args.index("--crop")
        try:
            crop = tuple(int(v) for v in args[k + 1:k + 5])
        except ValueError:
            sys.exit("error: --crop needs four whole pixel numbers X0 X1 Y0 Y1")
        del args[k:k + 5]
    if len(args) < 5:
        sys.exit(__doc__)
    try:
        study_dir, out, phase, slices, runs = args[0], args[1], int(args[2]), [int(z) for z in args[3].split(",")], args[4:]
    except ValueError:
        sys.exit("error: PHASE is a whole frame number and Z a comma-separated list of whole slice numbers")
    for run in runs:
        if not os.path.isfile(f"{run}/frame_{phase:03d}.vtp"):
            sys.exit(f"error: {run} holds no frame_{phase:03d}.vtp (give the program's output folders, PHASE < frames)")
    study = sunnybrook_study.Study(study_dir)
    frames, depth, height, width = study.images.shape
    if not 0 <= phase < frames or not all(0 <= z < depth for z in slices):
        sys.exit(f"error: the study has {frames} phases and {depth} slices: PHASE in 0..{frames - 1}, Z in 0..{depth - 1}")
    if len(crop) != 4 or not (0 <= crop[0] < crop[1] <= width and 0 <= crop[2] < crop[3] <= height):
        sys.exit(f"error: --crop X0 X1 Y0 Y1 must lie in the image's {width} x {height} pixels with X0 < X1, Y0 < Y1")
    contours = {study.place(instance): points for instance, _, points in study.contours("i")}
    rows = []
    for run in runs:
        panels = [panel(study, contours, run, phase, z, crop) for z in slices]
        gap = np.full((panels[0].shape[0], GAP, 3), 255, np.uint8)
        rows.append(np.concatenate(sum([[p, gap] for p in panels], [])[:-1], axis=1))
    gap = np.full((GAP, rows[0].shape[1], 3), 255, np.uint8)
    write_png(out, np.concatenate(sum([[r, gap] for r in rows], [])[:-1], axis=0))
    print(f"{out}: {len(runs)} runs x {len(slices)} slices, phase {phase}")


if __name__ == "__main__":
    main()
