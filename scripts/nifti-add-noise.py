#!/usr/bin/python3
"""A magnitude MR image (3-D or 4-D NIfTI-1) with Rician noise added, as a scan of the same heart with a lower
signal-to-noise ratio would show it: every voxel v becomes |v + n1 + i n2|, n1 and n2 independent Gaussians of
standard deviation SIGMA (the noise of a magnitude image taken from complex data). SIGMA is given as a FRACTION of
the image's 99th percentile grey value, a level its bright blood reaches, so that one FRACTION means the same on
studies of different grey scales; a cine whose blood is 25 times its noise has a native FRACTION near 0.04. The
noise is drawn from a generator seeded by --seed (default 1): the same command writes the same image. The labels
of the study stay valid: only the grey values change.

Usage: /usr/bin/python3 scripts/nifti-add-noise.py IN.nii[.gz] OUT.nii[.gz] FRACTION [--seed N]
"""
import sys

import numpy as np

from nifti_image import NiftiImage, pop_seed, refuse_existing


def main():
    args = sys.argv[1:]
    seed = pop_seed(args)
    if len(args) != 3:
        sys.exit(__doc__ + "\nerror: give IN, OUT and FRACTION (and --seed N)")
    source, target = args[0], args[1]
    try:
        fraction = float(args[2])
    except ValueError:
        sys.exit(f"error: FRACTION must be a number between 0 and 1, not '{args[2]}'")
    if not 0.0 <= fraction <= 1.0:
        sys.exit(f"error: FRACTION must lie between 0 and 1, not {fraction}")
    refuse_existing(target)
    image = NiftiImage(source)
    values = image.data.astype(np.float64)
    bright = float(np.percentile(values, 99))
    sigma = fraction * bright
    generator = np.random.default_rng(seed)
    real = values + generator.normal(0.0, sigma, values.shape)
    imaginary = generator.normal(0.0, sigma, values.shape)
    image.write(target, image.as_type(np.hypot(real, imaginary)))
    print(f"{target}: Rician noise of sigma {sigma:.1f} ({fraction:g} of the 99th percentile {bright:.1f}), "
          f"seed {seed}")


if __name__ == "__main__":
    main()
