#!/usr/bin/python3
"""The cohort workflow run locally (snakemake --cores 2) on two phantoms and one broken input.

  1. The first run: cohort.csv has every study, the broken one failed with the program's message, the phantoms'
     volumes within the program's phantom accuracy; cohort-summary.json agrees with the table.
  2. Run again: nothing to do, no record touched.
  3. One study's folder deleted, then the run stopped (Ctrl-C) while that study is being reconstructed: no
     record, nothing of it that looks complete.
  4. Run again: only that study (and the cohort's table) run, the other's record is untouched.

usage: test_cohort_local.py --program build/bin/dynamic-surface --phantom-program build/bin/dynamic-surface-phantom
"""
import argparse
import glob
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_test_support as t  # noqa: E402


def interrupted_run(workdir, cohort, config, study, log_path):
    """Starts the workflow, waits until the program is tracking `study`, and stops it as Ctrl-C does (SIGINT to
    the foreground process group). Returns Snakemake's exit status."""
    program_log = os.path.join(workdir, "logs", "studies", f"{study}.log")
    if os.path.exists(program_log):
        os.remove(program_log)  # the earlier run's, which says "tracking" too
    with open(log_path, "w") as log:
        p = t.snakemake(workdir, cohort, ["--cores", "2"], config, log=log, start_new_session=True)
        deadline = time.monotonic() + 300
        tracking = False
        while not tracking and time.monotonic() < deadline and p.poll() is None:
            try:
                with open(program_log) as f:
                    tracking = "tracking" in f.read()
            except OSError:
                pass
            time.sleep(0.2)
        t.check(tracking and p.poll() is None, f"the run ended before {study} was being tracked (log: {log_path})")
        os.killpg(p.pid, signal.SIGINT)
        try:
            return p.wait(timeout=120)
        except subprocess.TimeoutExpired:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait()
            raise t.Failure("Snakemake did not stop within 120 s of SIGINT")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--program", required=True)
    parser.add_argument("--phantom-program", required=True)
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder")
    a = parser.parse_args()
    started = time.monotonic()
    notes = []
    if t.SNAKEMAKE is None:
        print("error: snakemake is not installed (Debian's snakemake; scripts/ensure-packages.sh installs it)")
        return 1
    scratch = tempfile.mkdtemp(prefix="cohort-local-")
    ok = False
    try:
        workdir = os.path.join(scratch, "run")
        cohort = os.path.join(scratch, "cohort.csv")
        t.write_broken(os.path.join(scratch, "broken.mha"))
        # p1: no box (the program finds the ventricle), threshold auto; p2: another noise seed and level, 24 frames
        # instead of 25 (a study mixed up with the other would not match its truth), the box and threshold given, as
        # a user who drew them would.
        t.write_cohort(cohort, [
            {"study": "p1", "phantom": t.PHANTOM + " --frames 25 --seed 11"},
            {"study": "p2", "phantom": t.PHANTOM + " --frames 24 --seed 12 --noise 12", "bbox": "-33 -33 -48 33 33 48",
             "threshold": "60"},
            {"study": "broken", "input": "broken.mha"},
        ])
        config = [f"program={os.path.abspath(a.program)}", f"phantom_program={os.path.abspath(a.phantom_program)}",
                  "threads=1", "mem_mb=1000", "runtime=10"]

        # 1. The first run: every study, two at a time on two cores.
        code, output, seconds = t.run(workdir, cohort, ["--cores", "2"], config, label="first")
        t.check(code == 0, f"first run: Snakemake exit status {code}:\n{output[-3000:]}")
        jobs = t.job_counts(output)
        t.check(jobs.get("study") == 3 and jobs.get("phantom") == 2 and jobs.get("cohort") == 1,
                f"first run: jobs {jobs}")
        rows = t.read_cohort(workdir)
        t.check([r["study"] for r in rows] == ["p1", "p2", "broken"], f"cohort.csv studies {[r['study'] for r in rows]}")
        by = {r["study"]: r for r in rows}
        for s in ("p1", "p2"):
            worst = t.check_phantom_study(workdir, by[s])
            notes.append(f"  {s}: EF {by[s]['ef_percent']}% (truth {by[s]['reference_ef_percent']}%), worst frame "
                         f"{100 * worst:.1f}% from the truth's volume, {by[s]['run_time_s']} s")
        t.check_failed_study(by["broken"], "cut short")
        notes.append(f"  broken: failed: {by['broken']['error']}")
        t.check_summary(workdir, rows)
        notes.append(f"first run: {seconds:.0f} s")

        # 2. Again: nothing to do.
        before = t.mtimes(workdir, ["p1", "p2", "broken"])
        code, output, seconds = t.run(workdir, cohort, ["--cores", "2"], config, label="again")
        t.check(code == 0 and "Nothing to be done" in output and not t.job_counts(output),
                f"second run did work (exit {code}):\n{output[-2000:]}")
        t.check(t.mtimes(workdir, ["p1", "p2", "broken"]) == before, "second run touched a record")
        notes.append(f"second run: nothing to do, {seconds:.1f} s")

        # 3. p2's folder deleted, and the run that remakes it stopped half-way.
        shutil.rmtree(os.path.join(workdir, "studies", "p2"))
        code = interrupted_run(workdir, cohort, config, "p2", os.path.join(scratch, "snakemake-interrupted.log"))
        t.check(code != 0, "the interrupted run said it succeeded")
        folder = os.path.join(workdir, "studies", "p2")
        left = os.listdir(folder) if os.path.isdir(folder) else []
        t.check(not left, f"the interrupted study left {left} in its folder")
        partial = glob.glob(os.path.join(workdir, "studies", ".p2*"))
        t.check(not partial, f"the interrupted study left {partial}")
        with open(os.path.join(workdir, "logs", "studies", "p2.log")) as f:
            said = f.read()
        t.check("writing" not in said, "the interrupted study was not stopped before the program wrote its folder")
        notes.append("interrupted run (SIGINT while tracking): no record, nothing left of the stopped study")

        # 4. Again: only p2 runs.
        code, output, seconds = t.run(workdir, cohort, ["--cores", "2"], config, label="after-delete")
        t.check(code == 0, f"run after the deletion: exit status {code}:\n{output[-3000:]}")
        jobs = t.job_counts(output)
        t.check(jobs == {"study": 1, "cohort": 1, "all": 1}, f"run after the deletion: jobs {jobs}")
        t.check("wildcards: study=p2" in output and "wildcards: study=p1" not in output,
                "run after the deletion ran another study than p2")
        after = t.mtimes(workdir, ["p1", "p2", "broken"])
        t.check(after["p1"] == before["p1"] and after["broken"] == before["broken"] and after["p2"] != before["p2"],
                "run after the deletion: the records touched are not p2's alone")
        rows = t.read_cohort(workdir)
        t.check_phantom_study(workdir, {r["study"]: r for r in rows}["p2"])
        notes.append(f"run after the deletion: only p2 and the cohort's table, {seconds:.0f} s")
        ok = True
    except t.Failure as e:
        print(f"FAILED: {e}")
    finally:
        t.report(ok, "cohort workflow, local", started, notes)
        if a.keep or not ok:
            print(f"scratch folder kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
