#!/usr/bin/python3
"""Runs dynamic-surface on one study of a cohort and writes the study's record, OUTDIR/study.json, last.

The record is the rule's output, so Snakemake's own bookkeeping (missing, incomplete, changed) decides what
runs again. It is written only once the program has ended by itself:

  exit 0             status "ok"
  exit 3             status "flagged": the files are written, but the program's own checks flagged them
  exit 2 (or other)  status "failed": the program refused the input; the error is its last line on stderr
  crash (SIGSEGV..)  status "failed", with the signal's name: it would crash again on the same input

A program stopped from outside (SIGTERM, SIGINT, SIGHUP from Snakemake, scancel or a time limit; SIGKILL from
a memory limit) gets no record: the job fails and runs again next time. The program writes OUTDIR all or
nothing, so nothing in OUTDIR looks complete until the record is there.
"""
import argparse
import datetime
import json
import os
import signal
import socket
import subprocess
import sys
import time

STOPPED_FROM_OUTSIDE = {signal.SIGTERM, signal.SIGINT, signal.SIGHUP, signal.SIGKILL, signal.SIGXCPU}


def last_line(path):
    try:
        with open(path, errors="replace") as f:
            lines = [line.strip() for line in f if line.strip()]
    except OSError:
        return ""
    return lines[-1] if lines else ""


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--study", required=True)
    parser.add_argument("--record", required=True, help="OUTDIR/study.json; OUTDIR is the program's output folder")
    parser.add_argument("--log", required=True, help="the program's stdout and stderr")
    parser.add_argument("--threads", type=int, required=True)
    parser.add_argument("program")
    parser.add_argument("input")
    parser.add_argument("arguments", nargs=argparse.REMAINDER, help="the program's further options")
    a = parser.parse_args()

    outdir = os.path.dirname(os.path.abspath(a.record))
    os.makedirs(outdir, exist_ok=True)
    os.makedirs(os.path.dirname(os.path.abspath(a.log)), exist_ok=True)
    # --overwrite: a folder left by an earlier run whose record was removed (a changed row, a lost record) is
    # replaced; the program still refuses a folder that holds any file it did not write.
    command = [a.program, a.input, "-o", outdir, "--overwrite", "--threads", str(a.threads)] + a.arguments
    started = datetime.datetime.now(datetime.timezone.utc)
    t0 = time.monotonic()
    # Pass a stop on to the program, which then removes its unfinished folder, and end without a record.
    stopped, children = [], []

    def forward(signum, _frame):
        stopped.append(signum)
        for c in children:
            try:
                c.send_signal(signum)
            except ProcessLookupError:
                pass

    for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(s, forward)
    with open(a.log, "w") as log:
        log.write("command: " + " ".join(command) + "\n")
        log.flush()
        child = subprocess.Popen(command, stdout=log, stderr=log, stdin=subprocess.DEVNULL)
        children.append(child)
        if stopped:
            child.send_signal(stopped[0])
        while True:
            try:
                _, status, usage = os.wait4(child.pid, 0)
                break
            except InterruptedError:
                continue
        child.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    code = child.returncode
    if stopped or (code < 0 and -code in STOPPED_FROM_OUTSIDE):
        signum = stopped[0] if stopped else -code
        print(f"{a.study}: stopped by {signal.Signals(signum).name}; no record, it runs again next time",
              file=sys.stderr)
        sys.exit(128 + signum)

    record = {
        "study": a.study,
        "exit_code": code,
        "run_time_s": round(wall, 3),
        "cpu_time_s": round(usage.ru_utime + usage.ru_stime, 3),
        "peak_memory_mb": round(usage.ru_maxrss / 1024.0, 1),
        "threads": a.threads,
        "command": command,
        "host": socket.gethostname(),
        "slurm_job_id": os.environ.get("SLURM_JOB_ID", ""),
        "started_utc": started.isoformat(timespec="seconds"),
        "log": os.path.abspath(a.log),
        "error": "",
        "warnings": [],
    }
    summary_file = os.path.join(outdir, "summary.json")
    if code in (0, 3) and os.path.isfile(summary_file):
        record["status"] = "ok" if code == 0 else "flagged"
        with open(summary_file) as f:
            record["warnings"] = json.load(f).get("warnings", [])
    else:
        record["status"] = "failed"
        message = last_line(a.log)
        prefix = os.path.basename(a.program) + ": "
        message = message[len(prefix):] if message.startswith(prefix) else message
        if code < 0:
            message = f"crashed ({signal.Signals(-code).name}): {message}"
        elif code in (0, 3):
            message = f"exit status {code} but no summary.json in {outdir}"
        elif code != 2:
            message = f"exit status {code}: {message}"
        record["error"] = message
    tmp = os.path.join(outdir, ".study.json.tmp")
    with open(tmp, "w") as f:
        json.dump(record, f, indent=1)
        f.write("\n")
    os.replace(tmp, a.record)
    print(f"{a.study}: {record['status']} in {wall:.1f} s" + (f": {record['error']}" if record["error"] else ""),
          file=sys.stderr)


if __name__ == "__main__":
    main()
