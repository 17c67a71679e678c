#!/usr/bin/python3
"""Every STEP-th frame of a 4-D NIfTI-1 image, from frame 0, written as a new image with the same header otherwise
(geometry, data type): a cine of the same heart at a lower frame rate, to see how a step of the method behaves on
fewer frames per cycle. Frame k of the output is frame k * STEP of the input.

Usage: /usr/bin/python3 scripts/nifti-frame-subsample.py IN.nii[.gz] OUT.nii[.gz] STEP
"""
import gzip
import os
import struct
import sys

import numpy as np

TYPES = {2: np.uint8, 4: np.int16, 8: np.int32, 16: np.float32, 64: np.float64, 256: np.int8, 512: np.uint16,
         768: np.uint32}


def main():
    if len(sys.argv) != 4 or not sys.argv[3].isdigit() or int(sys.argv[3]) < 1:
        sys.exit(__doc__ + "\nerror: give IN, OUT and a whole STEP of at least 1")
    source, target, step = sys.argv[1], sys.argv[2], int(sys.argv[3])
    if os.path.exists(target):
        sys.exit(f"error: {target} exists; give a new file")
    opener = gzip.open if source.endswith(".gz") else open
    with opener(source, "rb") as f:
        raw = f.read()
    if len(raw) < 352 or struct.unpack("<i", raw[0:4])[0] != 348:
        sys.exit(f"error: {source} is not a little-endian NIfTI-1 file")
    dim = list(struct.unpack("<8h", raw[40:56]))
    datatype = struct.unpack("<h", raw[70:72])[0]
    offset = int(struct.unpack("<f", raw[108:112])[0])
    if dim[0] != 4 or datatype not in TYPES:
        sys.exit(f"error: {source} has {dim[0]} dimensions and data type {datatype}; a 4-D image of one of the "
                 f"types {sorted(TYPES)} is needed")
    nx, ny, nz, nt = dim[1:5]
    data = np.frombuffer(raw[offset:], dtype=TYPES[datatype], count=nx * ny * nz * nt).reshape(nt, nz, ny, nx)
    kept = data[::step]
    dim[4] = kept.shape[0]
    header = bytearray(raw[:offset])
    header[40:56] = struct.pack("<8h", *dim)
    with (gzip.open if target.endswith(".gz") else open)(target, "wb") as f:
        f.write(bytes(header) + kept.tobytes())
    print(f"{target}: {nt} frames -> {kept.shape[0]} (every {step})")


if __name__ == "__main__":
    main()
