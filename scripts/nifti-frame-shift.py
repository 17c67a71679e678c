#!/usr/bin/python3
"""A 4-D NIfTI-1 cine started at another frame of its cycle: frame k of the output is frame (k + SHIFT) mod N of the
input (N frames), with the same header otherwise. A cine series covers one cycle, so this is the same heart
triggered at another moment: a study whose first frame is not end-diastole, to see how the method behaves when
its reference frame (frame 0 by default) falls elsewhere in the cycle. A study's frame F becomes (F - SHIFT) mod N.

Usage: /usr/bin/python3 scripts/nifti-frame-shift.py IN.nii[.gz] OUT.nii[.gz] SHIFT
"""
import sys

import numpy as np

from nifti_image import NiftiImage, refuse_existing


def main():
    if len(sys.argv) != 4 or not sys.argv[3].lstrip("-").isdigit():
        sys.exit(__doc__ + "\nerror: give IN, OUT and a whole SHIFT (frames; negative starts earlier)")
    source, target, shift = sys.argv[1], sys.argv[2], int(sys.argv[3])
    refuse_existing(target)
    image = NiftiImage(source, dimensions=(4,))
    frames = image.data.shape[0]
    image.write(target, np.roll(image.data, -shift, axis=0))
    print(f"{target}: {frames} frames, frame k = input frame (k + {shift}) mod {frames}")


if __name__ == "__main__":
    main()
