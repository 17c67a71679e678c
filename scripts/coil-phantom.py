"""The phantom under a surface receive coil's falloff: the reconstruction against the analytic surface, per box.

  PYTHONPATH=build/python /usr/bin/python3 scripts/coil-phantom.py DISTANCE RADIUS [--direction X Y Z]
      [--shifts -5,0,5] [--picture OUT.png --frame F --slices 4,8,12,16]

DISTANCE, RADIUS (mm): the coil's plane from the ventricle's centre and its loop's radius (the phantom's
coil_distance and coil_radius); --direction: from the centre towards the coil (default the phantom's, towards the right
ventricle). Each box is the truth's box (its surface's extent + 4 mm) moved by SHIFT mm along x. Per box: the
automatic threshold, the mean symmetric distance of the ED and ES meshes to the true surfaces (mm), the volumes, EF,
the ED and ES frames and how many of its own checks the result failed. --picture: the true surface's cut (green) and
the mesh's (red) over the given slices of one frame, for the first box.
"""
import argparse
import importlib.util
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy

import dynamicsurface as ds

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from mesh_cut import slice_cut  # noqa: E402


def poly_data(mesh):
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(np.asarray(mesh["points"], float), deep=True))
    triangles = np.asarray(mesh["triangles"], np.int64)
    cells = vtk.vtkCellArray()
    cells.SetCells(len(triangles), numpy_to_vtkIdTypeArray(
        np.hstack([np.full((len(triangles), 1), 3, np.int64), triangles]).ravel(), deep=True))
    out = vtk.vtkPolyData()
    out.SetPoints(points)
    out.SetPolys(cells)
    return out


def mean_symmetric_distance(a, b):
    """The mean of the two meshes' mean point-to-surface distances (mm)."""
    distance = vtk.vtkDistancePolyDataFilter()
    distance.SetInputData(0, a)
    distance.SetInputData(1, b)
    distance.SignedDistanceOff()
    distance.ComputeSecondDistanceOn()
    distance.Update()
    first = vtk_to_numpy(distance.GetOutput().GetPointData().GetArray("Distance"))
    second = vtk_to_numpy(distance.GetSecondDistanceOutput().GetPointData().GetArray("Distance"))
    return 0.5 * (np.abs(first).mean() + np.abs(second).mean())


def picture(phantom, result, frame, slices, path):
    here = os.path.dirname(os.path.abspath(__file__))
    spec = importlib.util.spec_from_file_location("cut_pictures", os.path.join(here, "sunnybrook-cut-pictures.py"))
    cut_pictures = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(cut_pictures)
    spacing, origin = np.array(phantom["spacing"][:3]), np.array(phantom["origin"][:3])
    direction = np.array(phantom["direction"]).reshape(4, 4)[:3, :3]
    scale, panels = 4, []
    for z in slices:
        image = phantom["array"][frame, z].astype(float)
        grey = np.clip(image / np.percentile(image, 99.5) * 255, 0, 255)
        rgb = np.kron(np.repeat(grey[..., None], 3, -1), np.ones((scale, scale, 1)))
        for mesh, colour in ((phantom["truth"]["meshes"][frame], (0, 255, 0)), (result.meshes[frame], (255, 0, 0))):
            for loop in slice_cut(poly_data(mesh), origin, direction, spacing, z):
                closed = np.vstack([loop, loop[:1]])
                for a, b in zip(closed[:-1], closed[1:]):
                    for t in np.linspace(0.0, 1.0, 12):
                        x, y = ((a + t * (b - a)) + 0.5) * scale
                        if 0 <= int(y) < rgb.shape[0] and 0 <= int(x) < rgb.shape[1]:
                            rgb[int(y), int(x)] = colour
        panels += [rgb, np.full((rgb.shape[0], 6, 3), 255.0)]
    cut_pictures.write_png(path, np.concatenate(panels[:-1], axis=1).astype(np.uint8))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("distance", type=float)
    parser.add_argument("radius", type=float)
    parser.add_argument("--direction", type=float, nargs=3, default=(-0.95, -0.3, 0.0))
    parser.add_argument("--shifts", default="0")
    parser.add_argument("--size", type=int, nargs=4, default=(96, 96, 20, 25))
    parser.add_argument("--picture")
    parser.add_argument("--frame", type=int, default=0)
    parser.add_argument("--slices", default="4,8,12,16")
    args = parser.parse_args()
    phantom = ds.phantom(size=args.size, coil_distance=args.distance, coil_radius=args.radius,
                         coil_direction=args.direction)
    truth = phantom["truth"]
    es = truth["end_systolic_frame"]
    volumes = truth["volumes_ml"]
    true_ef = 1.0 - min(volumes) / max(volumes)
    print(f"coil {args.distance:g} mm away, radius {args.radius:g} mm, towards {tuple(args.direction)}; "
          f"true ED {volumes[0]:.1f} ml, ES (frame {es}) {volumes[es]:.1f} ml, EF {100 * true_ef:.1f}%")
    print("| box shift (mm) | threshold | distance ED / ES (mm) | volume ED / ES (ml) | EF | ED / ES frame | checks failed |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for k, shift in enumerate(int(s) for s in args.shifts.split(",")):
        box = list(truth["bbox"])
        box[0] += shift
        box[3] += shift
        result = ds.reconstruct(phantom["array"], "auto", bbox=box, spacing=phantom["spacing"],
                                origin=phantom["origin"], direction=phantom["direction"])
        distance = [mean_symmetric_distance(poly_data(result.meshes[f]), poly_data(truth["meshes"][f])) for f in (0, es)]
        print(f"| {shift:+d} | {result.threshold:.1f} | {distance[0]:.2f} / {distance[1]:.2f} | "
              f"{result.volumes_ml[0]:.1f} / {result.volumes_ml[es]:.1f} | {100 * result.ef:.1f}% | "
              f"{result.ed_frame} / {result.es_frame} | {len(result.warnings)} |", flush=True)
        if k == 0 and args.picture:
            picture(phantom, result, args.frame, [int(z) for z in args.slices.split(",")], args.picture)


if __name__ == "__main__":
    main()
