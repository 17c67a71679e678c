"""The Python module: phantom round trip, numpy in equals file in, geometry, errors, the README example."""

import filecmp
import json
import os
import pathlib
import re
import subprocess
import warnings

import numpy as np
import pytest

import dynamicsurface as ds

ROOT = pathlib.Path(__file__).resolve().parents[3]
# The real studies, as the C++ tests find them: the environment's DYNAMIC_SURFACE_DATA_DIR, else ../shared/data.
REAL_DATA = pathlib.Path(os.environ.get("DYNAMIC_SURFACE_DATA_DIR") or ROOT.parent / "shared" / "data")
PROGRAM = pathlib.Path(ds.__file__).resolve().parents[2] / "bin" / "dynamic-surface"


@pytest.fixture(scope="module")
def small_phantom():
    # The default acquisition (1.67 mm pixels, 5 mm slices, 25 frames) over a smaller field of view.
    return ds.phantom(size=(96, 96, 20, 25))


@pytest.fixture(scope="module")
def result(small_phantom):
    p = small_phantom
    return ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], spacing=p["spacing"],
                          origin=p["origin"], direction=p["direction"])


def test_phantom_round_trip_volumes_and_ejection_fraction(small_phantom, result):
    truth = small_phantom["truth"]["volumes_ml"]
    assert len(result.meshes) == 25
    # The seeded pool's edge sits outside the phantom's 50% edge (the experts' convention on the real studies,
    # docs/ACCURACY.md): up to +6.7% at end-systole since session 36, as in the command-line test.
    for frame, (volume, true_volume) in enumerate(zip(result.volumes_ml, truth)):
        assert abs(volume - true_volume) / true_volume < 0.075, frame
    assert result.warnings == []
    true_ef = 1 - min(truth) / max(truth)
    assert abs(result.ef - true_ef) < 0.03
    assert result.es_frame == small_phantom["truth"]["end_systolic_frame"]
    # The phantom starts at end-diastole, where its pool reaches every slice: meshed first there.
    assert result.first_mesh_frame == 0
    mesh = result.meshes[0]
    assert mesh["points"].shape[1] == 3 and mesh["triangles"].shape[1] == 3
    assert mesh["vertex_ids"].shape == (mesh["points"].shape[0],)
    assert result.times[1] == pytest.approx(0.04)


def test_fine_pixels_get_the_lengths_of_a_one_and_a_third_millimetre_pixel(tmp_path):
    # 1 mm pixels (the same anatomy over the same field of view): the automatic kernel radius, edge and enrichment
    # are those of a 1.33 mm pixel (docs/ACCURACY.md, "Fine pixels"), and the result is still the phantom's. Its
    # volumes lie 1.065-1.106 times the truth (the pool's edge outside the 50% edge, more on finer pixels), the EF
    # 1.8 points low.
    p = ds.phantom(size=(160, 160, 20, 25), pixel_spacing=1.0)
    fine = ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], spacing=p["spacing"],
                          origin=p["origin"], direction=p["direction"])
    fine.write(tmp_path / "run", report=False)
    settings = json.loads((tmp_path / "run" / "summary.json").read_text())["settings"]
    assert settings["kernel_radius_mm"] == pytest.approx(2.0)
    assert settings["edge_mm"] == pytest.approx(1.6)
    assert settings["target_edge_mm"] == 0
    assert settings["inserted_slices"] == 2
    truth = p["truth"]["volumes_ml"]
    for frame, (volume, true_volume) in enumerate(zip(fine.volumes_ml, truth)):
        assert abs(volume - true_volume) / true_volume < 0.12, frame
    assert fine.warnings == []
    assert abs(fine.ef - (1 - min(truth) / max(truth))) < 0.03
    assert fine.es_frame == p["truth"]["end_systolic_frame"]


def test_a_noisy_phantom_is_smoothed_in_plane_and_keeps_its_volumes(tmp_path):
    # Noise 40 against the default 10 (0.32 of the blood-wall contrast, the phantom's default 0.087): the cine is
    # smoothed in-plane down to 0.12 of the contrast before the pool (docs/ACCURACY.md, "Noisier scans"). Measured:
    # volumes 0.120 off the truth on average (at most 0.143), ES right, no warning; as given (keep_noise) 0.236 off
    # and ES a frame late (its warnings are not what this test is about).
    p = ds.phantom(size=(96, 96, 20, 25), noise=40.0)
    truth = p["truth"]["volumes_ml"]

    def run(keep_noise):
        r = ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], spacing=p["spacing"],
                           origin=p["origin"], direction=p["direction"], keep_noise=keep_noise)
        folder = tmp_path / ("kept" if keep_noise else "smoothed")
        r.write(folder, report=False)
        errors = [abs(v - t) / t for v, t in zip(r.volumes_ml, truth)]
        return r, json.loads((folder / "summary.json").read_text())["settings"], errors

    smoothed, settings, errors = run(False)
    assert settings["noise_adaptive_smoothing"] is True
    assert settings["noise_ratio"] > 0.3
    assert 0 < settings["noise_smoothing_sigma_mm"] < 3 * p["spacing"][0]
    assert max(errors) < 0.16
    assert smoothed.warnings == []
    assert abs(smoothed.ef - (1 - min(truth) / max(truth))) < 0.03
    assert smoothed.es_frame == p["truth"]["end_systolic_frame"]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        _, kept_settings, kept_errors = run(True)
    assert kept_settings["noise_adaptive_smoothing"] is False and "noise_ratio" not in kept_settings
    assert sum(kept_errors) > 1.5 * sum(errors)


def test_slices_shifted_between_breath_holds_are_aligned_and_the_meshes_moved_back(tmp_path, small_phantom, result):
    # Two slices of the phantom moved in-plane by whole pixels in every frame (numpy's roll: the strip it wraps is
    # background), as breath-holds that left the heart elsewhere put them: the default run finds the moves and gives
    # the phantom's volumes; keep_slice_positions takes the slices as they are.
    p = small_phantom
    moved = np.array(p["array"])  # t, z, y, x
    shifts = {8: (3, -2), 12: (-2, 2)}  # (x, y) pixels
    for z, (dx, dy) in shifts.items():
        moved[:, z] = np.roll(moved[:, z], (dy, dx), axis=(1, 2))

    def run(**settings):
        r = ds.reconstruct(moved, threshold=60, bbox=p["truth"]["bbox"], spacing=p["spacing"], origin=p["origin"],
                           direction=p["direction"], **settings)
        folder = tmp_path / ("kept" if settings else "aligned")
        r.write(folder, report=False)
        return r, json.loads((folder / "summary.json").read_text())["settings"]

    aligned, settings = run()
    assert settings["align_breath_holds"] is True
    offsets = settings["slice_offsets_px"]
    for z, offset in enumerate(offsets):
        assert tuple(offset) == shifts.get(z, (0, 0)), z
    for volume, steady in zip(aligned.volumes_ml, result.volumes_ml):
        assert abs(volume - steady) < 0.015 * steady
    _, kept = run(keep_slice_positions=True)
    assert kept["align_breath_holds"] is False and not any(any(o) for o in kept["slice_offsets_px"])


def test_numpy_in_equals_file_in(tmp_path, small_phantom, result):
    p = small_phantom
    image = tmp_path / "phantom.mha"
    ds.write_image(p["array"], p["spacing"], p["origin"], p["direction"], image)
    bbox = [str(b) for b in p["truth"]["bbox"]]
    cli = tmp_path / "cli"
    run = subprocess.run([str(PROGRAM), str(image), "-o", str(cli), "--threshold", "60", "--bbox", *bbox, "--quiet"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    python = tmp_path / "python"
    result.write(python)
    assert filecmp.cmp(cli / "volumes.csv", python / "volumes.csv", shallow=False)
    for frame in range(25):
        name = f"frame_{frame:03d}.vtp"
        assert filecmp.cmp(cli / name, python / name, shallow=False), name


def test_report_shows_the_results_numbers_and_write_includes_it_unless_told(tmp_path, result):
    page = tmp_path / "page.html"
    result.report(page)
    html = page.read_text()
    assert f"<th>EF</th><td>{100 * result.ef:.1f} %</td>" in html
    edv = result.volumes_ml[result.ed_frame]
    assert f"<th>EDV</th><td>{edv:.1f} ml</td>" in html
    assert html.count("<figure>") == 2 * 20  # every slice at ED and ES
    result.report(page, every_frame=True)
    assert page.read_text().count("<figure>") == 2 * 20 + 20 * 25  # and every frame of every slice
    result.write(tmp_path / "with")
    assert (tmp_path / "with" / "report.html").exists()
    result.write(tmp_path / "without", report=False)
    assert not (tmp_path / "without" / "report.html").exists()
    assert (tmp_path / "without" / "summary.json").exists()
    with pytest.raises(ValueError, match="could not write the report"):
        result.report(tmp_path / "no-such-folder" / "page.html")


def test_report_draws_reference_labels_and_refuses_ones_that_do_not_fit(tmp_path, small_phantom, result):
    p = small_phantom
    frames, slices, rows, columns = p["array"].shape
    # A reference of the right grid: the brightest blood of the ED frame in the box's slices (a rough cavity).
    ed = result.ed_frame
    labels = (p["array"][ed] > 0.8 * p["array"][ed].max()).astype(np.uint16) * 3
    page = tmp_path / "reference.html"
    result.report(page, reference_labels={ed: labels})
    html = page.read_text()
    assert "<h2>Against the reference</h2>" in html
    assert f'<tr><td class="n">{ed}</td>' in html
    with pytest.raises(ValueError, match="grid"):
        result.report(page, reference_labels={ed: labels[:-1]})
    with pytest.raises(ValueError, match="frame"):
        result.report(page, reference_labels={frames: labels})
    with pytest.raises(ValueError, match="label 4"):
        result.report(page, reference_labels={ed: labels}, reference_label=4)
    with pytest.raises(ValueError, match="axes"):
        result.report(page, reference_labels={ed: labels[0]})
    with pytest.raises(ValueError, match="whole labels"):
        result.report(page, reference_labels={ed: labels - 5.5})
    # Contours: a square on one slice of the ES frame, in pixel coordinates.
    es = result.es_frame
    square = [(40, 40), (56, 40), (56, 56), (40, 56)]
    result.report(page, reference_contours={es: {slices // 2: square}})
    assert f'<tr><td class="n">{es}</td>' in page.read_text()
    with pytest.raises(ValueError, match="slice 99 is not one of the image's slices"):
        result.report(page, reference_contours={es: {99: square}})
    with pytest.raises(ValueError, match="at least three points"):
        result.report(page, reference_contours={es: {1: square[:2]}})
    with pytest.raises(ValueError, match="already has a reference label image"):
        result.report(page, reference_labels={es: labels}, reference_contours={es: {1: square}})


def test_axis_order_and_physical_placement():
    # A bright ellipsoid with semi-axes 14, 10, 7 mm along physical x, y, z, centred at a known point of an
    # image with an origin, anisotropic spacing and six static frames.
    spacing = (1.2, 1.5, 2.0, 0.05)
    origin = (10.0, -20.0, 30.0, 0.0)
    shape = (6, 24, 36, 48)  # t, z, y, x
    centre = (38.0, 7.0, 52.0)
    z, y, x = np.meshgrid(*[origin[2 - k] + spacing[2 - k] * np.arange(shape[1 + k]) for k in range(3)], indexing="ij")
    inside = ((x - centre[0]) / 14) ** 2 + ((y - centre[1]) / 10) ** 2 + ((z - centre[2]) / 7) ** 2 <= 1
    rng = np.random.default_rng(1)
    volume = np.where(inside, 200.0, 50.0) + rng.normal(0, 5, inside.shape)
    array = np.repeat(volume[None], shape[0], axis=0).astype(np.float32)
    bbox = [centre[0] - 17, centre[1] - 13, centre[2] - 10, centre[0] + 17, centre[1] + 13, centre[2] + 10]
    # Static frames: the result's own check says the EF (0%) is no ventricle's; the geometry is what is tested here.
    with pytest.warns(RuntimeWarning, match="outside 5-85%"):
        r = ds.reconstruct(array, threshold=60, bbox=bbox, spacing=spacing, origin=origin)
    points = r.meshes[0]["points"]
    assert np.allclose(points.mean(axis=0), centre, atol=0.5)
    extent = points.max(axis=0) - points.min(axis=0)
    assert np.allclose(extent, (28, 20, 14), atol=1.5)


def test_image_objects_are_recognised_without_importing_their_package(small_phantom):
    p = small_phantom

    class ImageLike:  # what SimpleITK and ITK images offer: geometry getters and an array view
        def GetSpacing(self):
            return p["spacing"]

        def GetOrigin(self):
            return p["origin"]

        def GetDirection(self):
            return p["direction"]

        def __array__(self, dtype=None):
            return p["array"]

    faces = ds.boundary_probability(ImageLike(), threshold=60)
    assert faces.shape == p["array"].shape + (4,)
    assert 0 < faces.max() <= 1


def test_estimated_threshold_is_half_the_blood_wall_step(small_phantom, result):
    # Blood 220, myocardium 60: half the step is 80; partial volume and other tissue in the box pull the
    # split down (the C++ test measured 61.9 on this phantom's first frame).
    p = small_phantom
    tau = ds.estimate_threshold(p["array"], p["truth"]["bbox"], spacing=p["spacing"], origin=p["origin"],
                                direction=p["direction"])
    assert 50 < tau < 90
    assert result.threshold == 60
    with pytest.raises(ValueError, match="outside the image's 25 frames"):
        ds.estimate_threshold(p["array"], p["truth"]["bbox"], frame=25, spacing=p["spacing"], origin=p["origin"])


def test_phantom_receive_coil_brightens_the_near_side_and_refuses_bad_settings():
    size = (48, 48, 4, 2)
    plain = ds.phantom(size=size, noise=0, bias=0)
    coil = ds.phantom(size=size, noise=0, bias=0, coil_distance=50, coil_radius=40, coil_direction=(1, 0, 0))
    ratio = coil["array"] / np.maximum(plain["array"], 1e-6)
    x = plain["origin"][0] + plain["spacing"][0] * np.arange(size[0])  # the ventricle's centre lies at x = 0
    near, far = np.argmin(abs(x - 20)), np.argmin(abs(x + 20))
    field = lambda depth: (1 + (depth / 40) ** 2) ** -1.5  # noqa: E731
    assert ratio[0, 2, size[1] // 2, near] == pytest.approx(field(50 - x[near]) / field(50), rel=1e-4)
    assert ratio[0, 2, size[1] // 2, far] == pytest.approx(field(50 - x[far]) / field(50), rel=1e-4)
    assert ratio[0, 2, size[1] // 2, near] > 1.5 > 1 > 0.7 > ratio[0, 2, size[1] // 2, far]
    with pytest.raises(ValueError, match="coil_distance must be from 0"):
        ds.phantom(size=size, coil_distance=-1)
    with pytest.raises(ValueError, match="coil_radius must be from 1 to 1000 mm"):
        ds.phantom(size=size, coil_distance=50, coil_radius=0.5)
    with pytest.raises(ValueError, match="coil_direction must be 3 finite numbers"):
        ds.phantom(size=size, coil_distance=50, coil_direction=(0, 0, 0))
    with pytest.raises(ValueError, match="coil_direction must be 3 finite numbers"):
        ds.phantom(size=size, coil_distance=50, coil_direction=(1, 0))


def test_bad_input_raises_with_the_cpp_message(small_phantom):
    p = small_phantom
    geometry = dict(spacing=p["spacing"], origin=p["origin"], direction=p["direction"])
    with pytest.raises(ValueError, match="step threshold tau must be > 0"):
        ds.reconstruct(p["array"], threshold=0, bbox=p["truth"]["bbox"], **geometry)
    with pytest.raises(ValueError, match="must be 4-D"):
        ds.reconstruct(p["array"][0], threshold=60, bbox=p["truth"]["bbox"], **geometry)
    with pytest.raises(ValueError, match="bbox needs 6 numbers"):
        ds.reconstruct(p["array"], threshold=60, bbox=[0, 0, 0, 1, 1], **geometry)
    with pytest.raises(ValueError, match="does not overlap the image"):
        ds.reconstruct(p["array"], threshold=60, bbox=[500, 500, 500, 600, 600, 600], **geometry)
    # Lengths that used to kill the interpreter (inf), hang (1e-6) or be taken as automatic (nan).
    for name, value in (("edge_length", float("inf")), ("edge_length", 1e-6), ("kernel_radius", float("nan")),
                        ("time_scale", 1e300)):
        with pytest.raises(ValueError, match=name + r"\) .* mm is outside the range this image allows"):
            ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], **geometry, **{name: value})
    with pytest.raises(ValueError, match="needs spacing and origin"):
        ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"])
    with pytest.raises(ValueError, match="threshold takes a number or 'auto'"):
        ds.reconstruct(p["array"], threshold="otsu", bbox=p["truth"]["bbox"], **geometry)
    with pytest.raises(ValueError, match="does not overlap the image"):
        ds.reconstruct(p["array"], threshold="auto", bbox=[500, 500, 500, 600, 600, 600], **geometry)
    with pytest.raises(ValueError, match="unknown settings"):
        ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], smoothness=3, **geometry)
    # A wrong word is told before the image is looked at (here a 3-D one, and no box: no finder runs).
    with pytest.raises(ValueError, match="enrichment takes auto, on or off; got 'maybe'"):
        ds.reconstruct(p["array"][0], threshold="auto", enrichment="maybe", **geometry)
    with pytest.raises(ValueError, match="interpolation takes linear or flow; got 'cubic'"):
        ds.reconstruct(p["array"][0], threshold="auto", interpolation="cubic", **geometry)


def test_a_box_that_runs_past_the_image_is_cut_to_it_with_a_warning(small_phantom):
    p = small_phantom
    geometry = dict(spacing=p["spacing"], origin=p["origin"], direction=p["direction"])
    x0, y0, z0, x1, y1, z1 = p["truth"]["bbox"]
    past = [x0, y0, z0 - 500.0, x1, y1, z1 + 500.0]
    # The image's extent along z: its voxels' outer faces (axis-aligned phantom).
    nz = p["array"].shape[1]
    first = p["origin"][2] - 0.5 * p["spacing"][2]
    clipped = ds._core.clip_box(p["array"], geometry["spacing"], geometry["origin"], geometry["direction"], past)
    assert clipped[0:2] == pytest.approx([x0, y0]) and clipped[3:5] == pytest.approx([x1, y1])
    assert clipped[2] == pytest.approx(first) and clipped[5] == pytest.approx(first + nz * p["spacing"][2])
    # The warning comes before the work (here cut short by a bad threshold).
    with pytest.warns(UserWarning, match="runs past the image; cut to"):
        with pytest.raises(ValueError, match="step threshold tau must be > 0"):
            ds.reconstruct(p["array"], threshold=0, bbox=past, **geometry)


def test_readme_example_runs():
    readme = (ROOT / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "README.md has no python example"
    namespace = {}
    exec(blocks[0], namespace)
    assert 0.45 < namespace["result"].ef < 0.56


def test_find_left_ventricle_holds_the_truth_and_its_box_serves_reconstruct(small_phantom):
    p = small_phantom
    found = ds.find_left_ventricle(p["array"], spacing=p["spacing"], origin=p["origin"], direction=p["direction"])
    assert len(found["bbox"]) == 15 and 0.5 <= found["confidence"] <= 1.0
    assert found["frame"] == 0
    lower, upper = found["bbox"][0:3], found["bbox"][3:6]
    assert found["bbox"][6:] == [1, 0, 0, 0, 1, 0, 0, 0, 1]  # the phantom's axes
    truth = p["truth"]["bbox"]  # the blood pool's extent grown by 4 mm
    for d in range(3):
        assert lower[d] <= truth[d] + 4 and upper[d] >= truth[3 + d] - 4, d
        assert lower[d] < found["seed"][d] < upper[d]
    # The found box in place of one's own: the same volumes as the run with the truth's box, within 2%.
    result = ds.reconstruct(p["array"], threshold="auto", bbox=None, spacing=p["spacing"], origin=p["origin"],
                            direction=p["direction"], enrichment="off", edge_length=3)
    given = ds.reconstruct(p["array"], threshold="auto", bbox=truth, spacing=p["spacing"], origin=p["origin"],
                           direction=p["direction"], enrichment="off", edge_length=3)
    assert result.left_ventricle["seed"] == found["seed"]
    assert given.left_ventricle is None
    assert result.warnings == []
    for a, b in zip(result.volumes_ml, given.volumes_ml):
        assert abs(a - b) / b < 0.02


def test_find_left_ventricle_refuses_a_still_stack(small_phantom):
    p = small_phantom
    still = np.repeat(p["array"][:1], p["array"].shape[0], axis=0)
    with pytest.raises(ValueError, match="frames are all the same"):
        ds.find_left_ventricle(still, spacing=p["spacing"], origin=p["origin"], direction=p["direction"])


def test_read_dicom_cine_chooses_a_series_by_its_uid():
    folder = REAL_DATA / "sunnybrook" / "SC-HF-I-1" / "dicom"
    if not folder.is_dir():
        pytest.skip(f"the Sunnybrook data is not at {folder}; skipped")
    with pytest.raises(ValueError, match="belongs to the series '9.9.9'; it holds") as refusal:
        ds.read_dicom_cine(folder, series="9.9.9")
    uid = re.search(r"it holds ([0-9.]+) \('", str(refusal.value)).group(1)
    chosen = ds.read_dicom_cine(folder, series=uid)
    assert chosen["array"].shape == ds.read_dicom_cine(folder)["array"].shape == (20, 12, 256, 256)


def test_one_and_two_threads_give_the_same_meshes(small_phantom):
    # threads= reaches every stage that runs in parallel (votes, projections, tracking, the remesher): the
    # meshes are the same to the bit, whatever the count.
    p = small_phantom
    runs = [ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], spacing=p["spacing"],
                           origin=p["origin"], direction=p["direction"], threads=n) for n in (1, 2)]
    assert len(runs[0].meshes) == len(runs[1].meshes) == 25
    for one, two in zip(runs[0].meshes, runs[1].meshes):
        assert np.array_equal(one["points"], two["points"])
        assert np.array_equal(one["triangles"], two["triangles"])
        assert np.array_equal(one["vertex_ids"], two["vertex_ids"])
    assert runs[0].volumes_ml == runs[1].volumes_ml


def test_progress_callback_rises_to_one_and_can_abort(small_phantom):
    p = small_phantom
    geometry = dict(spacing=p["spacing"], origin=p["origin"], direction=p["direction"])
    seen = []
    ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], progress=seen.append, **geometry)
    assert len(seen) > 20 and seen[-1] == 1.0
    assert all(b >= a for a, b in zip(seen, seen[1:]))
    with pytest.raises(RuntimeError, match="aborted"):
        ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], progress=lambda f: f < 0.5, **geometry)
    with pytest.raises(ZeroDivisionError):
        ds.reconstruct(p["array"], threshold=60, bbox=p["truth"]["bbox"], progress=lambda f: 1 / 0, **geometry)
