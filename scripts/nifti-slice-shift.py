#!/usr/bin/python3
"""A NIfTI-1 image (3-D, or a 4-D cine) whose slices are shifted in-plane against each other, as a short-axis stack
shows it when the breath-holds of its slices did not bring the heart to the same place: each slice (all of its
frames alike) is moved by its own offset, drawn uniformly from a disc of MM millimetres' radius and rounded to whole
pixels, with the background's 0 where the shift leaves nothing. The offsets are drawn from a generator seeded by
--seed (default 1) and depend on nothing else but the slice count, so that an image and its label maps given the
same MM and seed are shifted alike: the experts' labels stay those of the shifted image.

Usage: /usr/bin/python3 scripts/nifti-slice-shift.py IN.nii[.gz] OUT.nii[.gz] MM [--seed N]
"""
import sys

import numpy as np

from nifti_image import NiftiImage, pop_seed, refuse_existing


def shifted(plane, rows, columns):
    """plane (rows x columns, or frames x rows x columns) moved by rows and columns whole pixels, 0 where it leaves."""
    out = np.zeros_like(plane)
    height, width = plane.shape[-2:]
    source = (slice(max(0, -rows), height - max(0, rows)), slice(max(0, -columns), width - max(0, columns)))
    target = (slice(max(0, rows), height - max(0, -rows)), slice(max(0, columns), width - max(0, -columns)))
    out[(...,) + target] = plane[(...,) + source]
    return out


def main():
    args = sys.argv[1:]
    seed = pop_seed(args)
    if len(args) != 3:
        sys.exit(__doc__ + "\nerror: give IN, OUT and MM (and --seed N)")
    source, target = args[0], args[1]
    try:
        radius = float(args[2])
    except ValueError:
        sys.exit(f"error: MM must be a number of millimetres, not '{args[2]}'")
    if not 0.0 <= radius <= 50.0:
        sys.exit(f"error: MM must lie between 0 and 50, not {radius}")
    refuse_existing(target)
    image = NiftiImage(source)
    data = image.data
    slices = data.shape[1]
    generator = np.random.default_rng(seed)
    # Uniform in the disc: the radius as the square root of a uniform share.
    distance = radius * np.sqrt(generator.uniform(0.0, 1.0, slices))
    angle = generator.uniform(0.0, 2.0 * np.pi, slices)
    columns = np.rint(distance * np.cos(angle) / image.pixdim[1]).astype(int)
    rows = np.rint(distance * np.sin(angle) / image.pixdim[2]).astype(int)
    out = np.stack([shifted(data[:, z], rows[z], columns[z]) for z in range(slices)], axis=1)
    image.write(target, out)
    offsets = ", ".join(f"{z}: ({columns[z]}, {rows[z]})" for z in range(slices))
    print(f"{target}: slices shifted by (columns, rows) pixels {offsets} (within {radius:g} mm, seed {seed})")


if __name__ == "__main__":
    main()
