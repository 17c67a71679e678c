#!/usr/bin/python3
"""Where the experts' LV cavity ends, as a fraction of the way from the wall's grey level up to the blood's, measured
as SeededBloodPoolImageFilter measures the two levels: the blood the median inside the cavity (label 3), the wall
the median of a ring 2 to 6 mm outside it. Per slice and per sector of angle about the cavity's centroid, the level
that best tells the voxels either side of the experts' outline apart (cavity voxels touching another label, other
voxels touching the cavity) is found by counting, and its fraction printed as a median and quartiles over all
slices (sectors) of the studies at ED and ES: the defaults of WallFraction per slice and with LocalEdgeLevels.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/edge-level-calibration.py [--sectors N] STUDY_DIR...
STUDY_DIR is an ACDC patient (e.g. ../shared/data/acdc/patient008: image.nii.gz, ed_gt.nii.gz, es_gt.nii.gz,
info.json) or a Sunnybrook study (e.g. ../shared/data/sunnybrook/SC-HF-I-1: dicom/, contours/i-contours/; the
cavity the pixels whose centres lie inside the experts' contour). Each study's values are printed, then all's.
"""
import json
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

RING_FROM_MM, RING_TO_MM = 2.0, 6.0  # the filter's BridgeRadius and BridgeRadius + RingWidth
MINIMUM_SECTOR_VOXELS = 10  # as the filter's


def read(path):
    """The NIfTI file as an array [z][y][x] or, for a 4-D image, [z][y][x][t]."""
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.TimeAsVectorOn()  # else only the first frame is read
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    values = vtk_to_numpy(scalars)
    components = scalars.GetNumberOfComponents()
    return values.reshape(nz, ny, nx, components) if components > 1 else values.reshape(nz, ny, nx)


def dilate(mask, radius):
    """mask dilated in-plane by a disc of radius pixels."""
    out = mask.copy()
    reach = int(np.ceil(radius))
    for dy in range(-reach, reach + 1):
        for dx in range(-reach, reach + 1):
            if dx * dx + dy * dy <= radius * radius:
                out |= np.roll(np.roll(mask, dy, 0), dx, 1)
    return out


def best_level(inside, outside):
    """The level L for which (value > L) misclassifies fewest of the two sets; where several levels do equally well
    (a sharp edge leaves a gap between the two sides' values), the middle of their range, not its foot."""
    values = np.concatenate([inside, outside])
    is_inside = np.concatenate([np.ones(len(inside), bool), np.zeros(len(outside), bool)])
    errors = [(np.sum((values > level) != is_inside), level) for level in np.unique(values)]
    fewest = min(errors)[0]
    tied = [level for error, level in errors if error == fewest]
    return 0.5 * (min(tied) + max(tied))


def fractions(image, cavity, spacing, sectors):
    """The fraction for the slice, and one per sector that holds enough voxels of every kind."""
    ring = dilate(cavity, RING_TO_MM / spacing) & ~dilate(cavity, RING_FROM_MM / spacing)
    interior = cavity & np.roll(cavity, 1, 0) & np.roll(cavity, -1, 0) & np.roll(cavity, 1, 1) & np.roll(cavity, -1, 1)
    edge_in, edge_out = cavity & ~interior, ~cavity & dilate(cavity, 1.0)
    blood, wall = np.median(image[cavity]), np.median(image[ring])
    per_slice = (best_level(image[edge_in], image[edge_out]) - wall) / (blood - wall)
    rows, columns = np.nonzero(cavity)
    y, x = np.mgrid[0:cavity.shape[0], 0:cavity.shape[1]]
    turns = (np.arctan2(y - rows.mean(), x - columns.mean()) / (2 * np.pi)) % 1.0
    sector = np.minimum((turns * sectors).astype(int), sectors - 1)
    per_sector = []
    for s in range(sectors):
        here = sector == s
        if min((cavity & here).sum(), (ring & here).sum()) < MINIMUM_SECTOR_VOXELS:
            continue
        if min((edge_in & here).sum(), (edge_out & here).sum()) < 3:
            continue
        blood_s, wall_s = np.median(image[cavity & here]), np.median(image[ring & here])
        if blood_s > wall_s:
            level = best_level(image[edge_in & here], image[edge_out & here])
            per_sector.append((level - wall_s) / (blood_s - wall_s))
    return per_slice, per_sector


def inside_polygon(shape, polygon):
    """The pixels (rows y, columns x) whose centres lie inside the polygon (x, y), by the even-odd rule."""
    y, x = np.mgrid[0:shape[0], 0:shape[1]]
    x, y = x.ravel().astype(float), y.ravel().astype(float)
    inside = np.zeros(x.shape, bool)
    x0, y0 = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    for ax, ay, bx, by in zip(x0, y0, x1, y1):
        if ay == by:
            continue
        crosses = (ay > y) != (by > y)
        at = ax + (y - ay) * (bx - ax) / (by - ay)
        inside ^= crosses & (x < at)
    return inside.reshape(shape)


def acdc_slices(patient_dir):
    """(image slice, cavity mask, pixel spacing) of every slice the experts labelled at ED and ES."""
    info = json.load(open(os.path.join(patient_dir, "info.json")))
    image = read(os.path.join(patient_dir, "image.nii.gz")).astype(float)
    for name, frame in (("ed", info["ed_frame"]), ("es", info["es_frame"])):
        labels = read(os.path.join(patient_dir, f"{name}_gt.nii.gz"))
        for z in range(labels.shape[0]):
            yield image[z, :, :, frame], labels[z] == 3, info["spacing"][0]


def sunnybrook_slices(study_dir):
    """(image slice, cavity mask, pixel spacing) of every slice the experts contoured."""
    import sunnybrook_study  # beside this script; reads the DICOM through the project's Python module

    study = sunnybrook_study.Study(study_dir)
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        image = study.images[phase, z]
        yield image, inside_polygon(image.shape, points), study.spacing[0]


def main():
    args = sys.argv[1:]
    sectors = 12
    if args[:1] == ["--sectors"]:
        sectors, args = int(args[1]), args[2:]
    if not args:
        sys.exit(__doc__)
    everything = ([], [])
    for study_dir in args:
        is_acdc = os.path.exists(os.path.join(study_dir, "info.json"))
        study = (acdc_slices if is_acdc else sunnybrook_slices)(study_dir)
        values = ([], [])
        for image, cavity, spacing in study:
            if cavity.sum() < 20:
                continue
            per_slice, per_sector = fractions(image, cavity, spacing, sectors)
            values[0].append(per_slice)
            values[1].extend(per_sector)
        report(os.path.basename(os.path.normpath(study_dir)), values, sectors)
        everything[0].extend(values[0])
        everything[1].extend(values[1])
    report("all", everything, sectors)


def report(name, values, sectors):
    for kind, v in (("per slice", values[0]), (f"per sector ({sectors})", values[1])):
        q1, median, q3 = np.percentile(v, [25, 50, 75])
        print(f"{name} {kind}: {len(v)} values, median {median:.3f}, quartiles {q1:.3f} and {q3:.3f}")


if __name__ == "__main__":
    main()
