#!/usr/bin/python3
"""Lays PNG pictures out in a grid, one --row of files per row, each cell padded (white) to the largest picture,
and writes it as one PNG: for putting the tests' and benchmarks' slice pictures side by side in docs/.

    scripts/picture-grid.py OUT.png --row A.png B.png --row C.png D.png
"""
import argparse
import sys

import numpy as np
import vtk
from vtk.util import numpy_support


def read_png(path):
    reader = vtk.vtkPNGReader()
    if not reader.CanReadFile(path):
        sys.exit(f"error: {path} is not a PNG file that can be read")
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = numpy_support.vtk_to_numpy(image.GetPointData().GetScalars())
    rgb = scalars.reshape(height, width, -1)[:, :, :3]
    # VTK's rows run bottom to top.
    return rgb[::-1]


def write_png(path, rgb):
    height, width, _ = rgb.shape
    image = vtk.vtkImageData()
    image.SetDimensions(width, height, 1)
    array = numpy_support.numpy_to_vtk(np.ascontiguousarray(rgb[::-1]).reshape(-1, 3), deep=True,
                                       array_type=vtk.VTK_UNSIGNED_CHAR)
    image.GetPointData().SetScalars(array)
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(image)
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("output")
    parser.add_argument("--row", nargs="+", action="append", required=True, metavar="PNG")
    parser.add_argument("--gap", type=int, default=4, help="white pixels between cells (default 4)")
    args = parser.parse_args()
    rows = [[read_png(p) for p in row] for row in args.row]
    cell_h = max(p.shape[0] for row in rows for p in row)
    cell_w = max(p.shape[1] for row in rows for p in row)
    columns = max(len(row) for row in rows)
    gap = args.gap
    grid = np.full((len(rows) * (cell_h + gap) - gap, columns * (cell_w + gap) - gap, 3), 255, np.uint8)
    for r, row in enumerate(rows):
        for c, picture in enumerate(row):
            y, x = r * (cell_h + gap), c * (cell_w + gap)
            grid[y:y + picture.shape[0], x:x + picture.shape[1]] = picture
    write_png(args.output, grid)
    print(f"wrote {args.output}: {len(rows)} rows, {columns} columns of {cell_w} x {cell_h}")


if __name__ == "__main__":
    main()
