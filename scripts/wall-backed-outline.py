#!/usr/bin/python3
"""Is a cavity's outline backed by compact wall all round? A probe for a rule that would cut a neighbour (the outflow
tract at the base) off a slice's pool: the part of the outline with no thick dark wall behind it would be the opening.

Per slice, 90 rays leave the cavity's centroid. A ray is backed where, beyond the point it leaves the cavity, at least
T mm (default 5) of the slice lie below its split, (blood + wall) / 2: the blood the cavity's median, the wall the
median of a ring 2-6 mm outside it (as SeededBloodPoolImageFilter measures them). An ellipse is fitted to the backed
rays' exit points (direct least squares); what of the cavity lies more than M mm (default 2) outside it is the share
a cut to that ellipse would take off.

Usage:
  PYTHONPATH=build/python /usr/bin/python3 scripts/wall-backed-outline.py sunnybrook STUDY_DIR [RUN]
  PYTHONPATH=build/python /usr/bin/python3 scripts/wall-backed-outline.py acdc PATIENT_DIR...
  (environment: T, M in mm)
Sunnybrook: each contoured slice, the experts' cavity and, with RUN (a program output), the mesh's cut at that phase:
the backed share, the share cut, and the cut's Dice with the experts' before and after. ACDC: the experts' cavity
of every labelled slice (a cut there would be wrong): the mean backed share and share cut.
"""
import importlib.util
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
_spec = importlib.util.spec_from_file_location("calibration", os.path.join(HERE, "edge-level-calibration.py"))
calibration = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(calibration)
from sunnybrook_study import bilinear  # noqa: E402 (beside this script)

BACKING_MM = float(os.environ.get("T", "5"))
MARGIN_MM = float(os.environ.get("M", "2"))
RAYS = 90
STEP_PX = 0.25


def fit_ellipse(x, y):
    """Conic coefficients (a, b, c, d, e, f) of the least-squares ellipse through the points (Fitzgibbon et al.,
    in Halir and Flusser's form), or None."""
    d1 = np.stack([x * x, x * y, y * y], 1)
    d2 = np.stack([x, y, np.ones_like(x)], 1)
    s1, s2, s3 = d1.T @ d1, d1.T @ d2, d2.T @ d2
    t = -np.linalg.solve(s3, s2.T)
    m = np.linalg.solve(np.array([[0, 0, 2], [0, -1, 0], [2, 0, 0]], float), s1 + s2 @ t)
    _, vectors = np.linalg.eig(m)
    vectors = np.real(vectors)
    elliptic = vectors[:, 4 * vectors[0] * vectors[2] - vectors[1] ** 2 > 0]
    if elliptic.shape[1] == 0:
        return None
    a = elliptic[:, 0]
    return np.concatenate([a, t @ a])


def analyse(image, cavity, spacing):
    """(backed share of the rays, share of the cavity a cut to the backed rays' ellipse takes off, the cut cavity)."""
    ring = calibration.dilate(cavity, 6.0 / spacing) & ~calibration.dilate(cavity, 2.0 / spacing)
    split = 0.5 * (np.median(image[cavity]) + np.median(image[ring]))
    rows, columns = np.nonzero(cavity)
    cy, cx = rows.mean(), columns.mean()
    steps = np.arange(0.0, 60.0, STEP_PX)
    exits, backed = [], []
    for angle in np.linspace(0.0, 2 * np.pi, RAYS, endpoint=False):
        x, y = cx + np.cos(angle) * steps, cy + np.sin(angle) * steps
        keep = (x >= 0) & (y >= 0) & (x < cavity.shape[1] - 1) & (y < cavity.shape[0] - 1)
        x, y = x[keep], y[keep]
        outside = np.nonzero(~cavity[np.round(y).astype(int), np.round(x).astype(int)])[0]
        if len(outside) == 0:
            continue
        e = outside[0]
        exits.append((x[e], y[e]))
        dark = bilinear(image, x[e:], y[e:]) < split
        run = np.argmax(~dark) if (~dark).any() else len(dark)
        backed.append(run * STEP_PX * spacing >= BACKING_MM)
    exits, backed = np.array(exits), np.array(backed)
    if backed.sum() < 10:
        return backed.mean(), 0.0, cavity
    conic = fit_ellipse(exits[backed, 0] - cx, exits[backed, 1] - cy)
    if conic is None:
        return backed.mean(), 0.0, cavity
    yy, xx = np.mgrid[0:cavity.shape[0], 0:cavity.shape[1]]
    x, y = xx - cx, yy - cy
    q = conic[0] * x * x + conic[1] * x * y + conic[2] * y * y + conic[3] * x + conic[4] * y + conic[5]
    inside = (q < 0) if conic[0] > 0 else (q > 0)
    cut = cavity & calibration.dilate(inside, MARGIN_MM / spacing)
    return backed.mean(), 1.0 - cut.sum() / cavity.sum(), cut


def dice(a, b):
    return 2.0 * (a & b).sum() / max(1, a.sum() + b.sum())


def sunnybrook(study_dir, run):
    import mesh_cut
    import sunnybrook_study

    study = sunnybrook_study.Study(study_dir)
    spacing = study.spacing[0]
    print("phase slice | experts: backed, cut | mesh: backed, cut, Dice before -> after")
    for instance, _, points in study.contours("i"):
        phase, z = study.place(instance)
        image = study.images[phase, z]
        experts = calibration.inside_polygon(image.shape, points)
        b, c, _ = analyse(image, experts, spacing)
        line = f"{phase:5d} {z:5d} | {b:.2f}, {c:.3f}"
        if run:
            mesh = mesh_cut.read_mesh(os.path.join(run, f"frame_{phase:03d}.vtp"))
            loops = mesh_cut.slice_cut(mesh, study.origin, study.direction, study.spacing, z)
            if loops:
                cavity = np.zeros(image.shape, bool)
                for loop in loops:
                    cavity ^= calibration.inside_polygon(image.shape, loop)
                b, c, cut = analyse(image, cavity, spacing)
                line += f" | {b:.2f}, {c:.3f}, {dice(cavity, experts):.3f} -> {dice(cut, experts):.3f}"
        print(line)


def acdc(patient_dirs):
    rows = []
    for patient_dir in patient_dirs:
        for image, cavity, spacing in calibration.acdc_slices(patient_dir):
            if cavity.sum() >= 30:
                rows.append(analyse(image, cavity, spacing)[:2])
    rows = np.array(rows)
    print(f"{len(rows)} slices: mean backed share {rows[:, 0].mean():.2f}, mean share cut {rows[:, 1].mean():.3f}, "
          f"slices cut by over 2%: {(rows[:, 1] > 0.02).sum()}")


def main():
    if len(sys.argv) < 3 or sys.argv[1] not in ("sunnybrook", "acdc"):
        sys.exit(__doc__)
    if sys.argv[1] == "sunnybrook":
        sunnybrook(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else None)
    else:
        acdc(sys.argv[2:])


if __name__ == "__main__":
    main()
