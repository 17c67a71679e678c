#!/usr/bin/python3
"""How well the cohort workflow fills the machine: a small phantom cohort run locally on 1 and on 2 cores (one
thread per study), its wall time against the sum of its studies' own run times, and the engine's overhead per study.
Prints a Markdown section (scripts/run-benchmarks.sh puts it into docs/BENCHMARKS.md).

  fill     = sum of the studies' run times / (cores x wall time): 1.0 is every core busy with a study all along
  overhead = (cores x wall time - sum of the studies' run times) / studies: core-seconds per study not spent in
             the program (Snakemake's start and DAG, job start-up, the wrapper, the cohort's table, and on 2 cores
             the tail where one core waits for the last study)

The phantoms are made once, before the timed runs; each timed run starts with no study done.
usage: bench_cohort.py --program build/bin/dynamic-surface --phantom-program build/bin/dynamic-surface-phantom
"""
import argparse
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_test_support as t  # noqa: E402

STUDIES = 6
PHANTOM = "--slices 16 --frames 10"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--program", required=True)
    parser.add_argument("--phantom-program", required=True)
    parser.add_argument("--repetitions", type=int, default=1)
    a = parser.parse_args()
    if t.SNAKEMAKE is None:
        print("Snakemake is not installed: no cohort rows.")
        return 0
    scratch = tempfile.mkdtemp(prefix="cohort-bench-")
    try:
        workdir = os.path.join(scratch, "run")
        cohort = os.path.join(scratch, "cohort.csv")
        names = [f"p{i}" for i in range(1, STUDIES + 1)]
        t.write_cohort(cohort, [{"study": n, "phantom": f"{PHANTOM} --seed {40 + i}"} for i, n in enumerate(names)])
        config = [f"program={os.path.abspath(a.program)}", f"phantom_program={os.path.abspath(a.phantom_program)}",
                  "threads=1"]
        # The phantoms first (untimed).
        code, output, _ = t.run(workdir, cohort, [f"phantoms/{n}/phantom.mha" for n in names] + ["--cores", "2"],
                                config, label="phantoms")
        if code != 0:
            print(f"the phantoms were not made:\n{output[-2000:]}")
            return 1
        rows = []
        for cores in (1, 2):
            for repetition in range(a.repetitions):
                shutil.rmtree(os.path.join(workdir, "studies"), ignore_errors=True)
                for f in ("cohort.csv", "cohort-summary.json", "cohort-summary.md"):
                    if os.path.exists(os.path.join(workdir, f)):
                        os.remove(os.path.join(workdir, f))
                code, output, wall = t.run(workdir, cohort, ["--cores", str(cores)], config, label=f"cores{cores}")
                if code != 0:
                    print(f"the run on {cores} cores failed:\n{output[-2000:]}")
                    return 1
                jobs = t.job_counts(output)
                if jobs.get("study") != STUDIES or "phantom" in jobs:
                    print(f"the run on {cores} cores did other work than the {STUDIES} studies: {jobs}")
                    return 1
                times = []
                for n in names:
                    with open(os.path.join(workdir, "studies", n, "study.json")) as f:
                        times.append(json.load(f)["run_time_s"])
                total = sum(times)
                rows.append((cores, wall, total, total / (cores * wall), (cores * wall - total) / STUDIES,
                             min(times), max(times)))
        print(f"A cohort of {STUDIES} phantoms (`dynamic-surface-phantom {PHANTOM} --seed S`, the program's defaults, "
              "no box), `snakemake --cores N` with one thread per study (`--config threads=1`), each run from no "
              "study done (`workflow/tests/bench_cohort.py`). Fill: the studies' summed run time over cores x wall "
              "time; overhead: core-seconds per study not spent in the program.")
        print()
        print("| cores | wall time (s) | sum of the studies' run times (s) | fill | overhead per study (s) | "
              "one study (s), shortest / longest |")
        print("|---|---|---|---|---|---|")
        for cores, wall, total, fill, overhead, shortest, longest in rows:
            print(f"| {cores} | {wall:.1f} | {total:.1f} | {fill:.2f} | {overhead:.2f} | {shortest:.1f} / {longest:.1f} |")
        return 0
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
