"""A Sunnybrook study as the scripts beside read it: the 4-D image, its geometry, its contour files."""
import glob
import os

import numpy as np

import dynamicsurface


class Study:
    def __init__(self, study_dir):
        self.name = os.path.basename(os.path.normpath(study_dir))
        self.folder = study_dir
        cine = dynamicsurface.read_dicom_cine(os.path.join(study_dir, "dicom"))
        self.images = np.asarray(cine["array"], float)  # t, z, y, x
        self.spacing = np.array(cine["spacing"][:3])
        self.origin = np.array(cine["origin"][:3])
        self.direction = np.array(cine["direction"]).reshape(4, 4)[:3, :3]  # columns: the image's axes

    def place(self, instance):
        """(phase, z of the 4-D image) of a DICOM instance: instance - 1 = phases * acquisition slice + phase, and the
        image's z runs the other way (the data's README)."""
        phases, slices = self.images.shape[:2]
        return (instance - 1) % phases, slices - 1 - (instance - 1) // phases

    def contours(self, kind):
        """(instance, path, points) per contour file of kind "i" (endocardial) or "o" (epicardial), by instance."""
        found = []
        for path in sorted(glob.glob(os.path.join(self.folder, "contours", f"{kind}-contours", "*.txt"))):
            found.append((int(os.path.basename(path).split("-")[2]), path, np.loadtxt(path)))
        return found


def bilinear(image, x, y):
    """image (rows y, columns x) at the points (x, y), bilinear, clamped to the image."""
    height, width = image.shape
    x0 = np.clip(np.floor(x).astype(int), 0, width - 2)
    y0 = np.clip(np.floor(y).astype(int), 0, height - 2)
    fx, fy = np.clip(x - x0, 0, 1), np.clip(y - y0, 0, 1)
    return (image[y0, x0] * (1 - fx) * (1 - fy) + image[y0, x0 + 1] * fx * (1 - fy) +
            image[y0 + 1, x0] * (1 - fx) * fy + image[y0 + 1, x0 + 1] * fx * fy)
