"""Dynamic surface reconstruction from 4D (3D + time) MR images, from Python.

A thin layer over the C++ filters of the DynamicSurface ITK module (Fenchel, Gumhold and Seidel,
VMV 2005): one closed triangle mesh per cardiac frame, the same vertices followed through the cycle.

Images are numpy arrays with axes (t, z, y, x), as SimpleITK and ITK's Python give them, with spacing,
origin and direction in ITK's (x, y, z, t) order; or any image object with GetSpacing, GetOrigin and
GetDirection and an array view (a SimpleITK or ITK image), recognised without importing those packages.
"""

import sys
import warnings

import numpy as np

from . import _dynamicsurface as _core

__all__ = ["reconstruct", "estimate_threshold", "boundary_probability", "phantom", "read_dicom_cine", "write_image", "Result"]


def _image_and_geometry(image, spacing, origin, direction):
    """The array (t, z, y, x) and the geometry of a numpy array or of an image object."""
    if hasattr(image, "GetSpacing") and hasattr(image, "GetOrigin") and hasattr(image, "GetDirection"):
        module = type(image).__module__.split(".")[0]
        if module == "SimpleITK" and "SimpleITK" in sys.modules:
            array = sys.modules["SimpleITK"].GetArrayViewFromImage(image)
        elif module == "itk" and "itk" in sys.modules:
            array = sys.modules["itk"].array_view_from_image(image)
        else:
            array = np.asarray(image)
        spacing = tuple(image.GetSpacing()) if spacing is None else spacing
        origin = tuple(image.GetOrigin()) if origin is None else origin
        direction = np.asarray(image.GetDirection(), dtype=float).ravel() if direction is None else direction
    else:
        array = np.asarray(image)
    if array.ndim != 4:
        raise ValueError(f"the image must be 4-D with axes (t, z, y, x); got shape {array.shape}")
    if spacing is None or origin is None:
        raise ValueError("a numpy image needs spacing and origin, 4 numbers each in (x, y, z, t) order")
    if direction is None:
        direction = np.eye(3)
    direction = np.asarray(direction, dtype=float).ravel()
    return (np.ascontiguousarray(array, dtype=np.float32), [float(s) for s in spacing],
            [float(o) for o in origin], [float(d) for d in direction])


class Result:
    """The meshes, volumes and ejection fraction of one reconstruction.

    meshes: one dict per frame with 'points' (n, 3) in mm, 'triangles' (m, 3) and 'vertex_ids' (n,),
    the persistent identifiers that follow a point through the cycle. volumes_ml, ef, ed_frame,
    es_frame, first_mesh_frame (the frame meshed first and tracked from), times (s), threshold (the tau
    used). warnings: what the result's own checks found wrong, one line each (a frame with no positive volume, or whose mesh's volume is over a quarter away from its blood
    pool's, or more than 1% of whose mesh lies over 5 mm outside its pool, or an end slice of the pool larger
    at end-systole than at end-diastole, past the valve, or an ef outside 5-85%); when it is not empty the
    volumes and ef are not a measurement, and reconstruct() has warned.
    write(outdir) writes the same files as the command-line program; report(path) the report alone.
    """

    def __init__(self, core, frame_seconds, time_origin):
        self._core = core
        self.meshes = [core.mesh(f) for f in range(core.number_of_frames)]
        self.volumes_ml = list(core.volumes_ml)
        self.threshold = core.threshold
        self.ef = core.ef
        self.ed_frame = core.ed_frame
        self.es_frame = core.es_frame
        self.first_mesh_frame = core.first_mesh_frame
        self.times = [time_origin + f * frame_seconds for f in range(core.number_of_frames)]
        self.stage_times = dict(core.stage_times)
        self.cycle_closure_mm = core.cycle_closure_mm
        self.warnings = list(core.warnings)
        self.left_ventricle = None

    def write(self, outdir, overwrite=False, format="", report=True):
        """frame_NNN.vtp, surface.pvd, volumes.csv, summary.json and (unless report=False) report.html in
        outdir (all or nothing)."""
        self._core.write(str(outdir), overwrite, format, report)

    def report(self, path, reference_labels=None, reference_label=None, reference_contours=None, every_frame=False):
        """The visual report as one self-contained HTML file at path: the numbers, the warnings, the volume
        curve and every slice at ED and ES with the mesh's cut drawn over the image.

        reference_labels: {frame: label array (z, y, x) in the image's grid}, experts' labels drawn beside the
        mesh's cut with each slice's Dice and distance; reference_label: the cavity's label in them (default:
        their only label; ACDC's left-ventricular cavity is 3). reference_contours: {frame: {slice: [(x, y),
        ...]}}, experts' closed contours in the slice's pixel coordinates (column, row), drawn the same way; a
        frame has labels or contours, not both. every_frame: also every frame of every slice, one strip per
        slice."""
        references = {int(f): np.asarray(a) for f, a in (reference_labels or {}).items()}
        for frame, array in references.items():
            if array.dtype.kind not in "iub" or (array.size and (array.min() < 0 or array.max() > 65535)):
                raise ValueError(f"reference_labels[{frame}] must hold whole labels from 0 to 65535")
        label = -1 if reference_label is None else int(reference_label)
        if reference_label is not None and not 1 <= label <= 65535:
            raise ValueError(f"reference_label must be from 1 to 65535; got {reference_label}")
        contours = {int(f): {int(k): [(float(x), float(y)) for x, y in polygon] for k, polygon in slices.items()}
                    for f, slices in (reference_contours or {}).items()}
        self._core.report(str(path), references, label, contours, bool(every_frame))


def _clipped_to_image(array, spacing, origin, direction, bbox):
    """The box cut to the image's extent along its axes, with a warning when it ran past the image (its
    centre, the default seed, would lie off the chamber); ValueError when it misses the image."""
    if len(bbox) not in (6, 15):
        return bbox  # refused by the reconstruction, which says what a box is
    original = list(bbox[0:6]) if len(bbox) == 15 else [min(bbox[0], bbox[3]), min(bbox[1], bbox[4]),
                                                          min(bbox[2], bbox[5]), max(bbox[0], bbox[3]),
                                                          max(bbox[1], bbox[4]), max(bbox[2], bbox[5])]
    if any(not (u > l) for l, u in zip(original[0:3], original[3:6])):
        return bbox  # an empty box is refused by the reconstruction, with its own message
    clipped = _core.clip_box(array, spacing, origin, direction, bbox)
    if any(not (u > l) for l, u in zip(clipped[0:3], clipped[3:6])):
        raise ValueError(f"the box {bbox} (mm) does not overlap the image")
    if any(abs(a - b) > 1e-3 for a, b in zip(original, clipped[0:6])):
        warnings.warn(f"the box {bbox} runs past the image; cut to {clipped[0:6]} (mm, along the box's axes)",
                      UserWarning, stacklevel=3)
        return clipped
    return bbox


def reconstruct(image, threshold, bbox=None, spacing=None, origin=None, direction=None, **settings):
    """One closed mesh per frame of a 4-D image.

    threshold: the grey-value step tau, or 'auto' for estimate_threshold's (at the reference frame);
    bbox: X0 Y0 Z0 X1 Y1 Z1 in mm (physical space); None: find_left_ventricle's box and (unless seed is given) its
    seed, kept in Result.left_ventricle (find_left_ventricle raises ValueError when it is not sure). settings:
    kernel_radius, time_scale, reference_frame, edge_length (mm, 0 = automatic), periodic, lloyd,
    enrichment ('auto', 'on', 'off'), interpolation ('linear', 'flow'), threads, seed (x, y, z in mm: a point
    in the cavity at the reference frame; default the box's centre), whole_box (True: every boundary in the box,
    the paper's method, instead of the seed's blood pool), one_split (True: one grey-value split for the whole
    box, even in slices a receive coil's falloff darkens below it or its nearness brightens, or shades across the
    slice; default: those are split at their own level, following the shading), keep_noise (True: the image as
    given, however noisy; default: where the noise in the box exceeds 0.12 of its blood-wall contrast, every slice
    is first smoothed in-plane just enough to bring it there), keep_slice_positions (True: the slices where they
    were acquired; default: a slice whose blood pool lies off the line through its two neighbours', as a breath-hold that
    left the heart elsewhere puts it, is moved onto it by whole pixels, and the meshes moved back to the slices as
    acquired),
    reference_frame (default 0: the frame the seed and 'auto' refer to and the pool is chosen at; also the frame
    meshed first unless its pool misses a slice another frame's reaches: Result.first_mesh_frame),
    progress (a callable given the fraction done, 0 to 1,
    from ITK's ProgressEvent; returning False aborts the run with RuntimeError). Raises ValueError with the C++
    message on bad input. The GIL is released while it runs (and taken for each progress call).
    """
    # The settings' names and words first: a mistake there is told before the image is converted or searched.
    known = {"kernel_radius", "time_scale", "reference_frame", "edge_length", "periodic", "lloyd",
             "enrichment", "interpolation", "threads", "seed", "whole_box", "one_split", "keep_noise",
             "keep_slice_positions", "progress"}
    unknown = set(settings) - known
    if unknown:
        raise ValueError(f"unknown settings {sorted(unknown)}; allowed: {sorted(known)}")
    _core.check_settings(**{k: settings[k] for k in ("enrichment", "interpolation") if k in settings})
    array, spacing, origin, direction = _image_and_geometry(image, spacing, origin, direction)
    found = None
    if bbox is None:
        found = _core.find_left_ventricle(array, spacing, origin, direction)
        bbox = found["bbox"]
        if not settings.get("whole_box", False):
            settings.setdefault("seed", found["seed"])
    bbox = [float(b) for b in bbox]
    if found is None:
        bbox = _clipped_to_image(array, spacing, origin, direction, bbox)
    if "seed" in settings:
        settings["seed"] = [float(v) for v in settings["seed"]]
    if isinstance(threshold, str):
        if threshold != "auto":
            raise ValueError(f"threshold takes a number or 'auto'; got '{threshold}'")
        threshold = _core.estimate_threshold(array, spacing, origin, direction, bbox,
                                             int(settings.get("reference_frame", 0)))
    core = _core.reconstruct(array, spacing, origin, direction, float(threshold), bbox, **settings)
    result = Result(core, spacing[3], origin[3])
    result.left_ventricle = found
    if result.warnings:
        warnings.warn(f"the result failed {len(result.warnings)} of its own checks, so its volumes and "
                      f"ejection fraction are not a measurement: {result.warnings[0]}", RuntimeWarning, stacklevel=2)
    return result


def find_left_ventricle(image, spacing=None, origin=None, direction=None):
    """The left ventricle in a cine short-axis stack, found without a box (LeftVentricleFinder): a dict with
    'bbox' (15 numbers: the box's lower and upper corners along its axes, then its direction row by row; every
    bbox argument takes it), 'seed' (x, y, z in mm, in the cavity), 'frame' (where the ventricle holds the most
    blood) and 'confidence' (0.5 to 1). Raises ValueError, asking for a box, when the frames do not change or
    it is not sure."""
    array, spacing, origin, direction = _image_and_geometry(image, spacing, origin, direction)
    return dict(_core.find_left_ventricle(array, spacing, origin, direction))


def estimate_threshold(image, bbox, frame=0, spacing=None, origin=None, direction=None):
    """A step threshold tau from the image alone: half the difference of the two 2-means cluster means of
    the voxels inside bbox (X0 Y0 Z0 X1 Y1 Z1, mm) in one frame. What --threshold auto uses."""
    array, spacing, origin, direction = _image_and_geometry(image, spacing, origin, direction)
    return _core.estimate_threshold(array, spacing, origin, direction, [float(b) for b in bbox], int(frame))


def boundary_probability(image, threshold, radius=1, lloyd=False, spacing=None, origin=None, direction=None):
    """Face probabilities of the 2-means voting, shape (t, z, y, x, 4): component d is the face towards +d
    in (x, y, z, t) order."""
    array, spacing, origin, direction = _image_and_geometry(image, spacing, origin, direction)
    return _core.boundary_probability(array, spacing, origin, direction, float(threshold), int(radius), bool(lloyd))


def phantom(size=(), pixel_spacing=1.67, slice_spacing=5.0, noise=10.0, bias=0.15, seed=0, coil_distance=0.0,
            coil_radius=60.0, coil_direction=(-0.95, -0.3, 0.0)):
    """The 4-D cardiac phantom: a dict with 'array' (t, z, y, x), 'spacing', 'origin', 'direction' and
    'truth' ('volumes_ml', 'meshes', 'bbox', 'end_systolic_frame'). size is (x, y, z, t).

    coil_distance (mm, 0: none): a surface receive coil, a loop of coil_radius (mm) whose plane lies that far from
    the ventricle's centre along coil_direction (default towards the right ventricle); its sensitivity falls with
    depth as the loop's on-axis field, 1 at the centre, brightening the cavity's near side and darkening its far
    side."""
    return _core.phantom(list(size), pixel_spacing, slice_spacing, noise, bias, seed, float(coil_distance),
                         float(coil_radius), [float(v) for v in coil_direction])


def read_dicom_cine(folder, series=None):
    """A DICOM cine folder as a dict with 'array' (t, z, y, x), 'spacing', 'origin', 'direction'.

    series: the SeriesInstanceUID to read where the folder holds several series over the same slices (the
    ValueError for such a folder lists them). A file cut short, or without PixelSpacing, is a ValueError."""
    return _core.read_dicom_cine(str(folder), "" if series is None else str(series))


def write_image(array, spacing, origin, direction, path):
    """Writes a 4-D array (t, z, y, x) with its geometry to an image file (.mha, .nrrd, .nii.gz)."""
    array, spacing, origin, direction = _image_and_geometry(array, spacing, origin, direction)
    _core.write_image(array, spacing, origin, direction, str(path))
