#!/usr/bin/python3
"""How far the experts' cavity in one slice reaches beyond their cavity in the slice next to it towards the largest
one: the bound a slice's pool may grow beyond its inner neighbour's (SeededBloodPoolImageFilter's
MaximumSliceWidening).

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/expert-slice-widening.py [--every-start] STUDY_DIR...
STUDY_DIR is an ACDC patient (ed_gt.nii.gz, es_gt.nii.gz; the LV cavity is label 3) or a Sunnybrook study
(contours/i-contours). Per frame the experts drew: each slice's largest and 95th-percentile distance (mm) of its
cavity's pixels outside its inner neighbour's cavity from that cavity; last, the largest over all. --every-start: the
walk may start at any slice (SeededBloodPoolImageFilter walks from the seed's), so every slice is measured against
both of its neighbours, and the largest of each frame is printed with the pair it came from.
"""
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


def acdc_cavities(study_dir):
    """{frame name: (cavity masks [z][y][x], in-plane spacing (row, column) in mm)} of an ACDC patient."""
    out = {}
    for name in ("ed_gt", "es_gt"):
        reader = vtk.vtkNIFTIImageReader()
        reader.SetFileName(os.path.join(study_dir, name + ".nii.gz"))
        reader.Update()
        image = reader.GetOutput()
        nx, ny, nz = image.GetDimensions()
        labels = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)
        spacing = image.GetSpacing()
        out[name] = ({z: labels[z] == 3 for z in range(nz) if (labels[z] == 3).any()}, np.array([spacing[1], spacing[0]]))
    return out


def inside_polygon(polygon, shape):
    """Pixels (rows y, columns x) whose centres lie inside the closed polygon of (x, y) points (even-odd rule)."""
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]]
    x, y = xx.ravel().astype(float), yy.ravel().astype(float)
    inside = np.zeros(x.size, bool)
    px, py = polygon[:, 0], polygon[:, 1]
    for i in range(len(px)):
        j = i - 1
        crosses = (py[i] > y) != (py[j] > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            at = (px[j] - px[i]) * (y - py[i]) / (py[j] - py[i]) + px[i]
        inside ^= crosses & (x < at)
    return inside.reshape(shape)


def sunnybrook_cavities(study_dir):
    from sunnybrook_study import Study

    study = Study(study_dir)
    out = {}
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        masks, _ = out.setdefault(f"phase {phase}", ({}, study.spacing[:2][::-1]))
        masks[z] = inside_polygon(points, study.images.shape[2:])
    return out


def beyond(masks, spacing, z, inner):
    """(largest, 95th percentile distance in mm) of slice z's cavity pixels outside slice inner's cavity."""
    kept = np.argwhere(masks[inner]) * spacing
    outside = np.argwhere(masks[z] & ~masks[inner]) * spacing
    if len(outside) == 0:
        return 0.0, 0.0
    distance = np.sqrt(((outside[:, None, :] - kept[None]) ** 2).sum(-1)).min(1)
    return distance.max(), np.percentile(distance, 95)


def widening(masks, spacing):
    """[(slice, largest, 95th percentile distance in mm)] walking out from the largest slice."""
    largest = max(masks, key=lambda z: masks[z].sum())
    rows = []
    for z in sorted(masks):
        inner = z - 1 if z > largest else z + 1
        if z == largest or inner not in masks:
            continue
        rows.append((z,) + beyond(masks, spacing, z, inner))
    return largest, rows


def widening_from_every_start(masks, spacing):
    """(largest distance in mm, slice, neighbour) over every slice measured against both of its neighbours."""
    pairs = [(z, n) for z in masks for n in (z - 1, z + 1) if n in masks]
    return max(((beyond(masks, spacing, z, n)[0], z, n) for z, n in pairs), default=(0.0, None, None))


def main():
    arguments = sys.argv[1:]
    every_start = "--every-start" in arguments
    arguments = [a for a in arguments if a != "--every-start"]
    if not arguments:
        sys.exit(__doc__)
    overall = 0.0
    for study_dir in arguments:
        name = os.path.basename(os.path.normpath(study_dir))
        sunnybrook = os.path.isdir(os.path.join(study_dir, "contours"))
        frames = sunnybrook_cavities(study_dir) if sunnybrook else acdc_cavities(study_dir)
        for frame, (masks, spacing) in sorted(frames.items()):
            if every_start:
                distance, z, n = widening_from_every_start(masks, spacing)
                overall = max(overall, distance)
                print(f"{name} {frame}: largest {distance:.1f} mm, slice {z} beyond slice {n}")
                continue
            largest, rows = widening(masks, spacing)
            overall = max([overall] + [r[1] for r in rows])
            print(f"{name} {frame}: largest slice {largest}; " +
                  " ".join(f"{z}: {m:.1f}/{p:.1f}" for z, m, p in rows))
    print(f"largest over all: {overall:.1f} mm")


if __name__ == "__main__":
    main()
