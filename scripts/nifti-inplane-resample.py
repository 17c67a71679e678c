#!/usr/bin/python3
"""A 3-D or 4-D NIfTI-1 image resampled in-plane (its first two axes) by FACTOR, as a scanner with another pixel
size would have acquired it: the slices' spectra cropped (FACTOR < 1: coarser pixels) or zero-padded (FACTOR > 1:
finer, as a scanner's zero-filled interpolation makes them), to see how the method behaves on another study's
pixel size. With --labels the grid is resampled by the nearest sample instead (a label map, on the same new grid).

The new grid has round(n * FACTOR) pixels along each of the two axes, spacing s * n / round(n * FACTOR), and the
same first voxel centre (origin); the slices, the frames and the rest of the header are kept (the s-form's first
two columns are scaled with the spacing). Only axis-aligned images (no rotation in the s-form) are taken.

Usage: /usr/bin/python3 scripts/nifti-inplane-resample.py IN.nii[.gz] OUT.nii[.gz] FACTOR [--labels]
"""
import sys

import numpy as np

from nifti_image import NiftiImage, refuse_existing


def spectral(slice_, shape):
    """One slice resampled to shape by cropping or zero-padding its centred 2-D spectrum (same mean grey value)."""
    spectrum = np.fft.fftshift(np.fft.fft2(slice_))
    out = np.zeros(shape, dtype=complex)
    # The zero frequency sits at n // 2 after the shift: the block kept round it keeps it there.
    rows, cols = min(shape[0], slice_.shape[0]), min(shape[1], slice_.shape[1])
    source = [slice_.shape[0] // 2 - rows // 2, slice_.shape[1] // 2 - cols // 2]
    target = [shape[0] // 2 - rows // 2, shape[1] // 2 - cols // 2]
    out[target[0]:target[0] + rows, target[1]:target[1] + cols] = \
        spectrum[source[0]:source[0] + rows, source[1]:source[1] + cols]
    scale = (shape[0] * shape[1]) / (slice_.shape[0] * slice_.shape[1])
    return np.real(np.fft.ifft2(np.fft.ifftshift(out))) * scale


def main():
    args = [a for a in sys.argv[1:] if a != "--labels"]
    labels = "--labels" in sys.argv[1:]
    if len(args) != 3:
        sys.exit(__doc__ + "\nerror: give IN, OUT and FACTOR (and --labels for a label map)")
    source, target = args[0], args[1]
    try:
        factor = float(args[2])
    except ValueError:
        sys.exit(f"error: FACTOR must be a number between 0.25 and 4, not '{args[2]}'")
    if not 0.25 <= factor <= 4.0:
        sys.exit(f"error: FACTOR must lie between 0.25 and 4, not {factor}")
    refuse_existing(target)
    image = NiftiImage(source)
    axes = image.srow[:, :3]
    if np.count_nonzero(axes - np.diag(np.diag(axes))) != 0:
        sys.exit(f"error: {source}'s s-form rotates its axes; only axis-aligned images are taken")
    frames, slices, ny, nx = image.data.shape
    data = image.data.reshape(frames * slices, ny, nx)
    mx, my = max(2, int(round(nx * factor))), max(2, int(round(ny * factor)))
    if labels:
        # Nearest sample: the new pixel j lies at old pixel j * n / m (the same first centre); a tie goes up, always
        # (np.rint's ties to even would give old pixels two new ones, then one, then three, alternately).
        iy = np.minimum(np.floor(np.arange(my) * ny / my + 0.5).astype(int), ny - 1)
        ix = np.minimum(np.floor(np.arange(mx) * nx / mx + 0.5).astype(int), nx - 1)
        out = data[:, iy][:, :, ix]
    else:
        out = image.as_type(np.stack([spectral(s.astype(np.float64), (my, mx)) for s in data]))
    # The header written is the image's: its spacing and s-form follow the new grid.
    image.pixdim[1] *= nx / mx
    image.pixdim[2] *= ny / my
    image.srow[:, 0] *= nx / mx
    image.srow[:, 1] *= ny / my
    image.write(target, out.reshape(frames, slices, my, mx))
    pixdim = image.pixdim
    print(f"{target}: {nx} x {ny} pixels of {pixdim[1] * mx / nx:.4f} x {pixdim[2] * my / ny:.4f} mm -> "
          f"{mx} x {my} of {pixdim[1]:.4f} x {pixdim[2]:.4f} mm")


if __name__ == "__main__":
    main()
