#!/usr/bin/python3
"""Every STEP-th frame of a 4-D NIfTI-1 image, from frame 0, written as a new image with the same header otherwise
(geometry, data type): a cine of the same heart at a lower frame rate, to see how a step of the method behaves on
fewer frames per cycle. Frame k of the output is frame k * STEP of the input.

Usage: /usr/bin/python3 scripts/nifti-frame-subsample.py IN.nii[.gz] OUT.nii[.gz] STEP
"""
import sys

from nifti_image import NiftiImage, refuse_existing


def main():
    if len(sys.argv) != 4 or not sys.argv[3].isdigit() or int(sys.argv[3]) < 1:
        sys.exit(__doc__ + "\nerror: give IN, OUT and a whole STEP of at least 1")
    source, target, step = sys.argv[1], sys.argv[2], int(sys.argv[3])
    refuse_existing(target)
    image = NiftiImage(source, dimensions=(4,))
    frames = image.data.shape[0]
    kept = image.data[::step]
    image.write(target, kept)
    print(f"{target}: {frames} frames -> {kept.shape[0]} (every {step})")


if __name__ == "__main__":
    main()
