#!/usr/bin/python3
"""Per slice of a Sunnybrook study, two candidate tests for whether the program's mesh there is the ventricle or the
atrium above it (docs/ACCURACY.md, session 28: neither separates them on SC-HF-I-1):

1. the mesh cut's area over the cycle, and its correlation with the mesh's volume (the atrium fills while the
   ventricle empties);
2. at the given phases, the dark ring around the cut: along rays out of it (every other cut vertex, along the
   outward normal), the length of the first run of voxels below the study's split (2-means of the image's central
   square at that phase), as the share of rays with under 3 mm and with at least 5 mm of dark.

Usage: PYTHONPATH=build/python /usr/bin/python3 scripts/sunnybrook-basal-slices.py STUDY_DIR RUN [PHASE...]
RUN holds the program's output for the study as RUN/<study name>.
"""
import glob
import os
import sys

import numpy as np
import vtk

import mesh_cut
from sunnybrook_study import Study, bilinear


def two_means_split(values):
    """The 2-means split of values capped at their 99th percentile, as BloodPoolLevels takes it (C++, not wrapped)."""
    values = np.minimum(values, np.percentile(values, 99))
    split = values.mean()
    for _ in range(100):
        new = 0.5 * (values[values <= split].mean() + values[values > split].mean())
        if abs(new - split) < 1e-6:
            break
        split = new
    return split


def dark_runs(image, loop, split, pixel, reach_mm=15.0, step=0.25):
    """The first run below the split along each ray out of the loop (mm)."""
    centre = loop.mean(0)
    steps = np.arange(0.5, reach_mm / pixel, step)
    runs = []
    for i in range(0, len(loop), 2):
        tangent = loop[(i + 1) % len(loop)] - loop[i - 1]
        normal = np.array([tangent[1], -tangent[0]]) / (np.linalg.norm(tangent) + 1e-12)
        if np.dot(normal, loop[i] - centre) < 0:
            normal = -normal
        dark = bilinear(image, loop[i, 0] + normal[0] * steps, loop[i, 1] + normal[1] * steps) < split
        if not dark.any():
            runs.append(0.0)
            continue
        first = int(np.argmax(dark))
        rest = ~dark[first:]
        runs.append((int(np.argmax(rest)) if rest.any() else len(rest)) * step * pixel)
    return np.array(runs)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    study, run = Study(sys.argv[1]), sys.argv[2]
    phases_to_ring = [int(p) for p in sys.argv[3:]]
    images = study.images
    slices, height, width = images.shape[1:]
    files = sorted(glob.glob(os.path.join(run, study.name, "frame_*.vtp")))

    areas = np.zeros((len(files), slices))
    volumes = np.zeros(len(files))
    cuts = {}
    for t, path in enumerate(files):
        mesh = mesh_cut.read_mesh(path)
        properties = vtk.vtkMassProperties()
        properties.SetInputData(mesh)
        properties.Update()
        volumes[t] = properties.GetVolume() / 1000.0
        for z in range(slices):
            loops = mesh_cut.slice_cut(mesh, study.origin, study.direction, study.spacing, z)
            areas[t, z] = sum(mesh_cut.centroid_and_area(l)[1] for l in loops) * study.spacing[0] * study.spacing[1]
            if loops and t in phases_to_ring:
                cuts[(t, z)] = loops[0]
    print(f"{study.name}: mesh volume per frame (ml): " + " ".join(f"{v:.0f}" for v in volumes))
    for z in range(slices):
        a = areas[:, z]
        if a.max() == 0:
            continue
        r = np.corrcoef(a, volumes)[0, 1] if a.std() > 0 else float("nan")
        print(f"  slice {z:2d}: cut area {a.min():5.0f}-{a.max():5.0f} mm^2, correlation with the volume {r:+.2f}")
    centre = (slice(height // 2 - 35, height // 2 + 35), slice(width // 2 - 35, width // 2 + 35))
    for phase in phases_to_ring:
        split = two_means_split(images[phase][:, centre[0], centre[1]].ravel())
        print(f"{study.name} phase {phase}: split {split:.0f}; the dark ring along rays out of the cut:")
        for z in range(slices):
            if (phase, z) not in cuts:
                continue
            runs = dark_runs(images[phase, z], cuts[(phase, z)], split, study.spacing[0])
            print(f"  slice {z:2d}: {len(runs):3d} rays, median {np.median(runs):4.1f} mm, under 3 mm "
                  f"{np.mean(runs < 3):.2f}, at least 5 mm {np.mean(runs >= 5):.2f}")


if __name__ == "__main__":
    main()
