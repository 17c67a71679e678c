#!/usr/bin/python3
"""Where a Sunnybrook study's expert contours sit on its images, and what that does to the scores.

The contour files give "x y" pixel coordinates without saying where a pixel's centre lies: the tests read them
as ITK's continuous index (centres on integers). This script measures, from the images alone, which common
in-plane shift of the contours puts them best on the anatomy:

1. the endocardial contours on the strongest edge: the mean gradient magnitude of the slice (Gaussian, 1 px)
   along each contour, summed over the contours;
2. the myocardial band at end-diastole: the mean grey value between the endocardial and the epicardial contour
   (lowest where the band lies on the dark myocardium), and the cavity's inside the endocardial contour;
3. with RUN (a folder holding the program's output for STUDY as RUN/STUDY), the centroid of the end-diastolic
   and end-systolic meshes' cuts minus the contours' (mean over the contoured slices), and the mean distance of
   the contours' points to the cut, as DynamicSurfaceSunnybrookContourTest measures it, with the contours
   shifted by 0, -0.5 and -1 px along both axes.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/sunnybrook-contour-registration.py STUDY_DIR [RUN]
STUDY_DIR is e.g. ../shared/data/sunnybrook/SC-HF-I-1 (dicom/, contours/i-contours/, contours/o-contours/).
"""
import os
import sys

import numpy as np

import mesh_cut
from sunnybrook_study import Study, bilinear


def smoothed(image, sigma=1.0):
    radius = np.arange(-3, 4)
    kernel = np.exp(-radius**2 / (2 * sigma * sigma))
    kernel /= kernel.sum()
    image = np.apply_along_axis(lambda v: np.convolve(v, kernel, "same"), 0, image)
    return np.apply_along_axis(lambda v: np.convolve(v, kernel, "same"), 1, image)


def inside(polygon, xs, ys):
    """Even-odd rule at the pixel centres (xs, ys)."""
    x, y = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    result = np.zeros(xs.shape, bool)
    for i in range(len(x)):
        crosses = (y[i] > ys) != (y1[i] > ys)
        result ^= crosses & (xs < (x1[i] - x[i]) * (ys - y[i]) / (y1[i] - y[i] + 1e-12) + x[i])
    return result


def best(table, shifts, largest=True):
    iy, ix = np.unravel_index(np.argmax(table) if largest else np.argmin(table), table.shape)
    return shifts[ix], shifts[iy]


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    study = Study(sys.argv[1])
    run = sys.argv[2] if len(sys.argv) == 3 else None
    images = study.images

    shifts = np.arange(-2.0, 2.01, 0.25)
    edge = np.zeros((len(shifts), len(shifts)))
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        gy, gx = np.gradient(smoothed(images[phase, z]))
        magnitude = np.hypot(gx, gy)
        table = np.array([[bilinear(magnitude, points[:, 0] + sx, points[:, 1] + sy).mean() for sx in shifts]
                          for sy in shifts])
        edge += table / table.max()
    print(f"{study.name}: endocardial contours on the strongest edge when shifted by dx %+.2f dy %+.2f px" %
          best(edge, shifts))

    band_shifts = np.arange(-2.0, 2.01, 0.5)
    band = np.zeros((len(band_shifts), len(band_shifts)))
    cavity = np.zeros_like(band)
    ys, xs = np.mgrid[0:images.shape[2], 0:images.shape[3]].astype(float)
    for instance, path, outer in study.contours("o"):
        inner_path = path.replace("o-contours", "i-contours").replace("ocontour", "icontour")
        if not os.path.exists(inner_path):
            continue
        inner = np.loadtxt(inner_path)
        phase, z = study.place(instance)
        image = images[phase, z]
        low = np.percentile(image, 50)
        image = (image - low) / (np.percentile(image[image > low], 90) - low)  # comparable across slices
        for iy, sy in enumerate(band_shifts):
            for ix, sx in enumerate(band_shifts):
                cavity_mask = inside(inner + [sx, sy], xs, ys)
                band_mask = inside(outer + [sx, sy], xs, ys) & ~cavity_mask
                band[iy, ix] += image[band_mask].mean()
                cavity[iy, ix] += image[cavity_mask].mean()
    centre = len(band_shifts) // 2
    print(f"{study.name}: myocardial band (ED) darkest when shifted by dx %+.1f dy %+.1f px" %
          best(band, band_shifts, largest=False) +
          f" ({100 * (band[centre, centre] / band.min() - 1):.1f}% brighter unshifted)")
    print(f"{study.name}: cavity minus band largest when shifted by dx %+.1f dy %+.1f px" %
          best(cavity - band, band_shifts))

    if run is None:
        return
    spacing = study.spacing
    distances = {0.0: [], -0.5: [], -1.0: []}
    offsets = []
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        mesh = mesh_cut.read_mesh(os.path.join(run, study.name, f"frame_{phase:03d}.vtp"))
        loops = mesh_cut.slice_cut(mesh, study.origin, study.direction, spacing, z)
        if not loops:
            continue  # the mesh does not reach this slice; the test counts it apart
        offsets.append(mesh_cut.centroid_and_area(loops[0])[0] - mesh_cut.centroid_and_area(points)[0])
        for shift in distances:
            distances[shift].append(
                mesh_cut.distances_to_loops((points + shift) * spacing[:2], [l * spacing[:2] for l in loops]).mean())
    offset = np.mean(offsets, axis=0)
    print(f"{study.name}: the mesh's cut's centroid minus the contour's, mean over {len(offsets)} slices: "
          f"dx {offset[0]:+.2f} dy {offset[1]:+.2f} px")
    for shift, values in distances.items():
        print(f"{study.name}: contours shifted by {shift:+.1f} px: mean distance to the mesh's cut {np.mean(values):.2f} mm"
              f" over {len(values)} slices")


if __name__ == "__main__":
    main()
