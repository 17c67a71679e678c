"""The cohort table: one row per study, read and checked before any job starts.

Columns (a header line names them, in any order; lines starting with '#' are comments):

  study            the study's id: letters, digits, '.', '_' or '-' (the name of its output folder); required
  input            a 4-D image file or a DICOM folder; relative paths are relative to the table's folder.
                   Required unless `phantom` is given
  phantom          instead of an input: dynamic-surface-phantom's options (e.g. "--frames 25 --seed 11"); the
                   workflow makes the phantom and scores the study against its exact truth
  bbox_index       the box, "I0 J0 K0 I1 J1 K1" (voxel indices, corners included); or
  bbox             the box, "X0 Y0 Z0 X1 Y1 Z1" (mm, LPS). Neither: the program finds the left ventricle itself
  seed_index       the seed, "I J K"; or
  seed             the seed, "X Y Z" (mm)
  threshold        auto (the default) or a grey-value step
  reference        for scoring: a Sunnybrook contour folder or a 4-D label image (the program's --reference),
                   or experts' label images per frame, "FRAME=PATH;FRAME=PATH" (--reference-labels)
  reference_label  the cavity's label in the reference (ACDC: 3)
  options          further program options, as on a command line (e.g. "--enrichment off")
  threads, mem_mb, runtime   this study's resources (runtime in minutes), instead of the workflow's defaults

Everything is checked here, so that a typo in row 9,000 stops the workflow before it starts, naming the row,
instead of failing that study after hours of others.
"""
import csv
import os
import re
import shlex

COLUMNS = ("study", "input", "phantom", "bbox_index", "bbox", "seed_index", "seed", "threshold", "reference",
           "reference_label", "options", "threads", "mem_mb", "runtime")
STUDY_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]*$")
# Options the workflow sets itself: a row may not set them too.
RESERVED = {"-o", "--output", "--overwrite", "--threads", "--demo", "-h", "--help"}


class CohortError(Exception):
    pass


def _numbers(text, count, integer, where):
    words = text.split()
    try:
        values = [int(w) if integer else float(w) for w in words]
    except ValueError:
        values = None
    if values is None or len(values) != count:
        kind = "integers" if integer else "numbers"
        raise CohortError(f"{where}: expected {count} {kind}, got {text!r}")
    return words


def _path(text, table_folder):
    text = os.path.expanduser(text)
    return os.path.normpath(text if os.path.isabs(text) else os.path.join(table_folder, text))


class Study:
    """One row: what the program is given and what the workflow needs to schedule and score it."""

    def __init__(self, row, table_folder, where):
        self.id = row["study"]
        if not STUDY_ID.match(self.id):
            raise CohortError(f"{where}: study id {self.id!r}: use letters, digits, '.', '_' or '-'")
        self.phantom = shlex.split(row.get("phantom", "")) if row.get("phantom") else None
        if self.phantom is not None:
            if row.get("input"):
                raise CohortError(f"{where}: give either input or phantom, not both")
            if any(w in ("-o", "--output", "--overwrite") for w in self.phantom):
                raise CohortError(f"{where}: phantom options may not set the output folder")
            # The phantom rule writes it into the work directory; the path is relative to it.
            self.input = os.path.join("phantoms", self.id, "phantom.mha")
        elif row.get("input"):
            self.input = _path(row["input"], table_folder)
        else:
            raise CohortError(f"{where}: no input (nor phantom)")
        self.arguments = []
        if row.get("bbox_index") and row.get("bbox"):
            raise CohortError(f"{where}: give bbox_index or bbox, not both")
        if row.get("bbox_index"):
            self.arguments += ["--bbox-index"] + _numbers(row["bbox_index"], 6, True, f"{where}, bbox_index")
        if row.get("bbox"):
            self.arguments += ["--bbox"] + _numbers(row["bbox"], 6, False, f"{where}, bbox")
        if row.get("seed_index") and row.get("seed"):
            raise CohortError(f"{where}: give seed_index or seed, not both")
        if row.get("seed_index"):
            self.arguments += ["--seed-index"] + _numbers(row["seed_index"], 3, False, f"{where}, seed_index")
        if row.get("seed"):
            self.arguments += ["--seed"] + _numbers(row["seed"], 3, False, f"{where}, seed")
        threshold = row.get("threshold") or "auto"
        if threshold != "auto":
            _numbers(threshold, 1, False, f"{where}, threshold")
        self.arguments += ["--threshold", threshold]
        # Reference files are inputs of the job (a changed reference re-scores the study).
        self.reference_files = []
        reference = row.get("reference", "")
        if reference:
            if "=" in reference:
                for item in reference.split(";"):
                    frame, _, path = item.partition("=")
                    if not frame.strip().isdigit() or not path.strip():
                        raise CohortError(f"{where}, reference: expected FRAME=PATH;FRAME=PATH, got {reference!r}")
                    path = _path(path.strip(), table_folder)
                    self.arguments += ["--reference-labels", frame.strip(), path]
                    self.reference_files.append(path)
            else:
                path = _path(reference, table_folder)
                self.arguments += ["--reference", path]
                self.reference_files.append(path)
        if row.get("reference_label"):
            _numbers(row["reference_label"], 1, True, f"{where}, reference_label")
            self.arguments += ["--reference-label", row["reference_label"]]
        options = shlex.split(row.get("options", "")) if row.get("options") else []
        clash = RESERVED.intersection(options)
        if clash:
            raise CohortError(f"{where}, options: {sorted(clash)} are set by the workflow")
        self.arguments += options
        self.resources = {}
        for key in ("threads", "mem_mb", "runtime"):
            if row.get(key):
                value = row[key]
                if not value.isdigit() or int(value) < 1:
                    raise CohortError(f"{where}, {key}: expected a positive integer, got {value!r}")
                self.resources[key] = int(value)
        self.reference_kind = ("phantom truth" if self.phantom is not None else
                               "labels" if "=" in reference else
                               ("contours" if os.path.isdir(self.reference_files[0]) else "label image")
                               if reference else "")


def read(table):
    """The studies of a cohort table, in its order; CohortError names the first bad row."""
    folder = os.path.dirname(os.path.abspath(table))
    with open(table, newline="") as f:
        lines = [line for line in f if line.strip() and not line.lstrip().startswith("#")]
    reader = csv.DictReader(lines, skipinitialspace=True)
    if reader.fieldnames is None or "study" not in reader.fieldnames:
        raise CohortError(f"{table}: the first line that is not a comment must be a header with a 'study' column")
    unknown = [c for c in reader.fieldnames if c not in COLUMNS]
    if unknown:
        raise CohortError(f"{table}: unknown column(s) {unknown}; known: {', '.join(COLUMNS)}")
    studies, seen = [], set()
    for n, row in enumerate(reader, start=1):
        row = {k: (v or "").strip() for k, v in row.items() if k is not None}
        where = f"{table}, study {n} ({row.get('study') or 'no id'})"
        study = Study(row, folder, where)
        if study.id in seen:
            raise CohortError(f"{where}: study id {study.id!r} is given twice")
        seen.add(study.id)
        studies.append(study)
    if not studies:
        raise CohortError(f"{table}: no studies")
    return studies
