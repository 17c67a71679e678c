"""What the cohort workflow's tests share: a small phantom cohort, running Snakemake on it, and the checks of its
results against the phantoms' exact truth."""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
WORKFLOW = os.path.dirname(HERE)
SNAKEFILE = os.path.join(WORKFLOW, "Snakefile")
SNAKEMAKE = shutil.which("snakemake", path="/usr/bin:/bin") or shutil.which("snakemake")

# The program's accuracy on the phantom: each frame's volume within 9% of the truth (the seeded pool's edge lies
# outside the phantom's 50% edge, the experts' convention: a fifth of the way from wall to blood since session 36;
# the end-systolic frames come out 7-8.4% large, p2 with noise 12 the most, against 5-6% before), EF within 3 points,
# the ED and ES frames right (below). A study given another's settings or scored against another's truth (they
# differ in frames) falls far outside.
VOLUME_TOLERANCE = 0.09
EF_TOLERANCE = 0.03
# The phantoms: the default acquisition (1.67 mm pixels, 5 mm slices), 20 slices (100 mm: the whole ventricle,
# 88 mm long, inside the stack, so that the truth's volumes are the stack's).
PHANTOM = "--slices 20"
# A MetaImage file cut short: its header promises 64 x 64 x 8 x 20 shorts and it holds 400 bytes.
BROKEN_HEADER = ("ObjectType = Image\nNDims = 4\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                 "CompressedData = False\nElementSpacing = 1.5 1.5 8 0.04\nDimSize = 64 64 8 20\n"
                 "ElementType = MET_SHORT\nElementDataFile = LOCAL\n")


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def write_broken(path):
    with open(path, "wb") as f:
        f.write(BROKEN_HEADER.encode() + bytes(400))


def write_cohort(path, rows):
    """rows: dicts with the table's columns."""
    columns = ["study", "input", "phantom", "bbox", "threshold", "options"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns)
        w.writeheader()
        for r in rows:
            w.writerow({c: r.get(c, "") for c in columns})


def snakemake(workdir, cohort, extra, config=(), env=None, log=None, **popen):
    """The workflow's command line; returns the Popen (the caller waits) so that a test can interrupt it."""
    command = [SNAKEMAKE, "-s", SNAKEFILE, "-d", workdir] + list(extra) + ["--config", f"cohort={cohort}"] + \
        list(config)
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env, **popen)


def run(workdir, cohort, extra, config=(), env=None, label="run", timeout=900):
    """Runs Snakemake to its end; returns (exit status, its output, seconds)."""
    log_path = os.path.join(os.path.dirname(workdir), f"snakemake-{label}.log")
    t0 = time.monotonic()
    with open(log_path, "w") as log:
        p = snakemake(workdir, cohort, extra, config, env=env, log=log)
        try:
            code = p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            p.terminate()
            p.wait()
            raise Failure(f"{label}: Snakemake did not finish within {timeout} s (log: {log_path})")
    with open(log_path) as f:
        output = f.read()
    return code, output, time.monotonic() - t0


def job_counts(output):
    """Snakemake's "Job stats" table: jobs per rule that this run set out to do (empty when nothing to do)."""
    counts = {}
    m = re.search(r"Job stats:\n.*?\n-+[ -]+\n(.*?)\n\n", output, re.S)
    if m:
        for line in m.group(1).splitlines():
            words = line.split()
            if len(words) >= 2 and words[0] != "total":
                counts[words[0]] = int(words[1])
    return counts


def read_cohort(workdir):
    with open(os.path.join(workdir, "cohort.csv"), newline="") as f:
        return list(csv.DictReader(f))


def check_phantom_study(workdir, row):
    """A phantom study's row against its own files and the phantom's truth: the row's numbers are the program's
    summary.json, its volumes within the program's phantom accuracy. Returns the worst volume error."""
    study = row["study"]
    check(row["status"] == "ok", f"{study}: status {row['status']!r} (error {row['error']!r}), expected ok")
    folder = os.path.join(workdir, "studies", study)
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(workdir, "phantoms", study, "phantom.json")) as f:
        truth = json.load(f)
    for key, column, scale in (("edv_ml", "edv_ml", 1), ("esv_ml", "esv_ml", 1), ("stroke_volume_ml", "sv_ml", 1),
                               ("ejection_fraction", "ef_percent", 100)):
        check(abs(float(row[column]) - scale * summary[key]) < 0.01,
              f"{study}: cohort.csv {column} {row[column]} is not summary.json's {scale * summary[key]}")
    check(int(row["ed_frame"]) == summary["end_diastolic_frame"] and
          int(row["es_frame"]) == summary["end_systolic_frame"], f"{study}: frames differ from summary.json")
    # The volumes from the program's own volumes.csv, frame by frame, against the truth's.
    with open(os.path.join(folder, "volumes.csv"), newline="") as f:
        volumes = [float(r["volume_ml"]) for r in csv.DictReader(f)]
    true_volumes = [fr["volume_ml"] for fr in truth["frames"]]
    check(len(volumes) == len(true_volumes), f"{study}: {len(volumes)} frames, the phantom has {len(true_volumes)}")
    errors = [abs(v - t) / t for v, t in zip(volumes, true_volumes)]
    worst = max(errors)
    frame = errors.index(worst)
    check(worst < VOLUME_TOLERANCE, f"{study}: frame {frame}: {volumes[frame]:.2f} ml against the truth's "
          f"{true_volumes[frame]:.2f} ml ({100 * worst:.1f}%, bound {100 * VOLUME_TOLERANCE}%)")
    check(abs(summary["ejection_fraction"] - truth["ejection_fraction"]) < EF_TOLERANCE,
          f"{study}: EF {summary['ejection_fraction']:.4f} against the truth's {truth['ejection_fraction']:.4f}")
    # ED and ES: the truth's frames, or where the cycle is flat there, a frame whose true volume is within 2% of
    # theirs (20 frames: frame 19 holds 87.0 ml, frame 0 88.0 ml).
    for name, key, extreme in (("ED", "end_diastolic_frame", max), ("ES", "end_systolic_frame", min)):
        frame = summary[key]
        check(abs(true_volumes[frame] - extreme(true_volumes)) <= 0.02 * extreme(true_volumes),
              f"{study}: {name} frame {frame} ({true_volumes[frame]:.2f} ml true), the truth's "
              f"{true_volumes.index(extreme(true_volumes))} ({extreme(true_volumes):.2f} ml)")
    # The table's truth columns are the phantom's.
    check(abs(float(row["reference_ef_percent"]) - 100 * truth["ejection_fraction"]) < 0.01,
          f"{study}: reference_ef_percent {row['reference_ef_percent']}")
    check(abs(float(row["max_volume_error_percent"]) - 100 * worst) < 0.01,
          f"{study}: max_volume_error_percent {row['max_volume_error_percent']}, measured {100 * worst:.2f}")
    return worst


def check_failed_study(row, words):
    study = row["study"]
    check(row["status"] == "failed", f"{study}: status {row['status']!r}, expected failed")
    check(words in row["error"], f"{study}: error {row['error']!r} does not say {words!r}")
    check(row["edv_ml"] == "" and row["ef_percent"] == "", f"{study}: a failed study with volumes")


def check_summary(workdir, rows):
    """cohort-summary.json against the table's rows: its counts, its EF distribution and its agreement."""
    with open(os.path.join(workdir, "cohort-summary.json")) as f:
        summary = json.load(f)
    status = {}
    for r in rows:
        status[r["status"]] = status.get(r["status"], 0) + 1
    check(summary["status"] == status, f"cohort-summary.json status {summary['status']}, the table's {status}")
    ok = [r for r in rows if r["status"] == "ok"]
    efs = [float(r["ef_percent"]) for r in ok]
    check(summary["ef_percent_ok"]["n"] == len(efs), "cohort-summary.json: EF count")
    check(abs(summary["ef_percent_ok"]["mean"] - sum(efs) / len(efs)) < 0.01, "cohort-summary.json: EF mean")
    differences = [float(r["ef_percent"]) - float(r["reference_ef_percent"]) for r in ok]
    agreement = summary["agreement_ok"]
    check(agreement["n"] == len(differences), "cohort-summary.json: agreement count")
    check(abs(agreement["mean_difference_points"] - sum(differences) / len(differences)) < 0.02,
          f"cohort-summary.json: mean EF difference {agreement['mean_difference_points']}")
    for r in rows:
        if r["status"] == "failed":
            check(summary["failed"].get(r["study"]) == r["error"], f"cohort-summary.json: {r['study']}'s error")
    return summary


def mtimes(workdir, studies):
    return {s: os.stat(os.path.join(workdir, "studies", s, "study.json")).st_mtime_ns for s in studies}


def report(ok, name, started, notes):
    elapsed = time.monotonic() - started
    for n in notes:
        print(n)
    print(f"{name}: {'passed' if ok else 'FAILED'} in {elapsed:.0f} s")
    sys.stdout.flush()
