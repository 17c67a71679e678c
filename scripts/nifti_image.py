"""Reading and writing the single-file NIfTI-1 images the study scripts transform (a study's image or label map),
with numpy only (Debian's Python has no NIfTI package). The header is kept as read, byte for byte, except for the
fields a script changes (dim, pixdim, srow), so the geometry the program reads stays the input's.
"""
import gzip
import os
import struct
import sys

import numpy as np

TYPES = {2: np.uint8, 4: np.int16, 8: np.int32, 16: np.float32, 64: np.float64, 256: np.int8, 512: np.uint16,
         768: np.uint32}


def pop_seed(args, default=1):
    """The value of --seed N in args (removed from them), or default: the random generator's seed of a script that
    draws, so that the same command writes the same image."""
    if "--seed" not in args:
        return default
    at = args.index("--seed")
    if at + 1 >= len(args) or not args[at + 1].isdigit():
        sys.exit("error: --seed takes a whole number of at least 0")
    seed = int(args[at + 1])
    del args[at:at + 2]
    return seed


def refuse_existing(path):
    """Exit before any work if path exists: a script never overwrites a file."""
    if os.path.exists(path):
        sys.exit(f"error: {path} exists; give a new file")


class NiftiImage:
    """A NIfTI-1 image: its header bytes, dim (8 values), pixdim (8), the s-form rows (3 x 4), and its voxels as an
    array indexed [frame][slice][row][column] (numpy's order of the file's x, y, z, t)."""

    def __init__(self, path, dimensions=(3, 4)):
        with (gzip.open if path.endswith(".gz") else open)(path, "rb") as f:
            raw = f.read()
        if len(raw) < 352 or struct.unpack("<i", raw[0:4])[0] != 348 or raw[344:348] != b"n+1\0":
            sys.exit(f"error: {path} is not a little-endian single-file NIfTI-1 image (.nii or .nii.gz)")
        self.dim = list(struct.unpack("<8h", raw[40:56]))
        self.pixdim = list(struct.unpack("<8f", raw[76:108]))
        self.srow = np.array(struct.unpack("<12f", raw[280:328]), dtype=np.float64).reshape(3, 4)
        self.datatype = struct.unpack("<h", raw[70:72])[0]
        offset = int(struct.unpack("<f", raw[108:112])[0])
        if self.dim[0] not in dimensions or self.datatype not in TYPES:
            sys.exit(f"error: {path} has {self.dim[0]} dimensions and data type {self.datatype}; a "
                     f"{' or '.join(f'{d}-D' for d in dimensions)} image of one of the types {sorted(TYPES)} is needed")
        shape = list(reversed(self.dim[1:self.dim[0] + 1]))
        if self.dim[0] == 3:
            shape.insert(0, 1)
        count = int(np.prod(shape))
        if len(raw) < offset + count * np.dtype(self.type).itemsize:
            sys.exit(f"error: {path} holds fewer pixel bytes than its header's {' x '.join(map(str, shape))} pixels")
        self.header = bytearray(raw[:offset])
        self.data = np.frombuffer(raw[offset:], dtype=self.type, count=count).reshape(shape)

    @property
    def type(self):
        return TYPES[self.datatype]

    def as_type(self, values):
        """values rounded and clipped to the image's data type, where it is an integer type."""
        if np.issubdtype(self.type, np.integer):
            info = np.iinfo(self.type)
            values = np.clip(np.rint(values), info.min, info.max)
        return values.astype(self.type)

    def write(self, path, data):
        """data, indexed as self.data, written with this header; dim follows data's shape."""
        refuse_existing(path)
        frames, slices, rows, columns = data.shape
        self.dim[1:4] = [columns, rows, slices]
        if self.dim[0] == 4:
            self.dim[4] = frames
        header = bytearray(self.header)
        header[40:56] = struct.pack("<8h", *self.dim)
        header[76:108] = struct.pack("<8f", *self.pixdim)
        header[280:328] = struct.pack("<12f", *self.srow.ravel())
        with (gzip.open if path.endswith(".gz") else open)(path, "wb") as f:
            f.write(bytes(header) + np.ascontiguousarray(data, dtype=self.type).tobytes())
