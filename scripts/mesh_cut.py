"""A program output's mesh cut by one slice plane of its image, in the image's pixel index (for the scripts beside)."""
import numpy as np
import vtk


def read_mesh(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def slice_cut(mesh, origin, direction, spacing, z):
    """The cut's closed polylines as arrays of (x, y) pixel index, largest first. origin, spacing: 3 values;
    direction: 3 x 3, columns the image's axes."""
    plane = vtk.vtkPlane()
    plane.SetOrigin(*(origin + direction @ (np.array([0.0, 0.0, z]) * spacing)))
    plane.SetNormal(*direction[:, 2])
    cutter = vtk.vtkCutter()
    cutter.SetCutFunction(plane)
    cutter.SetInputData(mesh)
    stripper = vtk.vtkStripper()
    stripper.SetInputConnection(cutter.GetOutputPort())
    stripper.Update()
    lines = stripper.GetOutput()
    loops = []
    for k in range(lines.GetNumberOfCells()):
        ids = lines.GetCell(k).GetPointIds()
        points = np.array([np.linalg.solve(direction, np.array(lines.GetPoint(ids.GetId(i))) - origin) / spacing
                           for i in range(ids.GetNumberOfIds())])
        if len(points) >= 3:
            loops.append(points[:, :2])
    return sorted(loops, key=lambda p: -centroid_and_area(p)[1])


def centroid_and_area(polygon):
    """The centroid and the (unsigned) area of a closed polygon given as an N x 2 array."""
    x, y = polygon[:, 0], polygon[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cross = x * y1 - x1 * y
    area = cross.sum() / 2
    if area == 0:
        return polygon.mean(0), 0.0
    return np.array([((x + x1) * cross).sum(), ((y + y1) * cross).sum()]) / (6 * area), abs(area)


def distances_to_loops(points, loops):
    """Each point's distance to the nearest segment of the loops (same units as both)."""
    segments = np.concatenate([np.stack([loop, np.roll(loop, -1, axis=0)], axis=1) for loop in loops])
    a, b = segments[:, 0], segments[:, 1]
    ab = b - a
    length2 = np.maximum((ab**2).sum(1), 1e-12)
    t = np.clip(((points[:, None, :] - a[None]) * ab[None]).sum(2) / length2[None], 0.0, 1.0)
    nearest = a[None] + t[..., None] * ab[None]
    return np.sqrt(((points[:, None, :] - nearest)**2).sum(2)).min(1)
