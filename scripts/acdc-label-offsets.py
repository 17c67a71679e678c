#!/usr/bin/python3
"""The centroid of the program's mesh cut by each labelled slice of an ACDC study minus the centroid of the experts'
LV cavity (label 3) there, in pixels, at the study's end-diastolic and end-systolic frames.

The label maps' voxels need no coordinate convention, so these offsets show how far to one side the method itself
errs; scripts/sunnybrook-contour-registration.py measures the same on the Sunnybrook contours.

Usage: /usr/bin/python3 scripts/acdc-label-offsets.py RUN PATIENT_DIR...
PATIENT_DIR is e.g. ../shared/data/acdc/patient008 (image.nii.gz, ed_gt.nii.gz, es_gt.nii.gz, info.json); RUN holds
the program's output for it as RUN/patient008.
"""
import json
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import mesh_cut


def labels(path):
    """The label map as an array [z][y][x] (ITK's index order of the same file)."""
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    nx, ny, nz = image.GetDimensions()
    return vtk_to_numpy(image.GetPointData().GetScalars()).reshape(nz, ny, nx)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    run, offsets = sys.argv[1], []
    for patient_dir in sys.argv[2:]:
        patient = os.path.basename(os.path.normpath(patient_dir))
        info = json.load(open(os.path.join(patient_dir, "info.json")))
        origin, spacing = np.array(info["origin_lps"]), np.array(info["spacing"])
        direction = np.array(info["direction_lps"]).reshape(3, 3)
        for phase, frame in (("ed", info["ed_frame"]), ("es", info["es_frame"])):
            cavity = labels(os.path.join(patient_dir, f"{phase}_gt.nii.gz")) == 3
            if cavity.sum() != info["gt"][phase.upper()]["lv_voxels"]:
                sys.exit(f"{patient}: {phase}_gt.nii.gz holds {cavity.sum()} cavity voxels, info.json says "
                         f"{info['gt'][phase.upper()]['lv_voxels']}: the reader's index order is not ITK's")
            mesh = mesh_cut.read_mesh(os.path.join(run, patient, f"frame_{frame:03d}.vtp"))
            for z in range(cavity.shape[0]):
                ys, xs = np.nonzero(cavity[z])
                if len(xs) == 0:
                    continue
                loops = mesh_cut.slice_cut(mesh, origin, direction, spacing, z)
                if not loops:
                    print(f"{patient} {phase} slice {z}: not reached")
                    continue
                offset = mesh_cut.centroid_and_area(loops[0])[0] - np.array([xs.mean(), ys.mean()])
                offsets.append(offset)
                print(f"{patient} {phase} slice {z}: dx {offset[0]:+.2f} dy {offset[1]:+.2f} px")
    mean = np.mean(offsets, axis=0)
    print(f"mean over {len(offsets)} slices: dx {mean[0]:+.2f} dy {mean[1]:+.2f} px; "
          f"mean |dx| {np.abs(np.array(offsets)[:, 0]).mean():.2f}, |dy| {np.abs(np.array(offsets)[:, 1]).mean():.2f} px")


if __name__ == "__main__":
    main()
