#!/usr/bin/python3
"""The cohort's table and summary from its studies' records and the program's outputs.

  cohort.csv            one row per study, in the table's order: status, volumes, EF, frames, run time, error,
                        and, where the study has a reference, the reference's volumes and EF and the agreement
  cohort-summary.json   the EF distribution (studies with status ok), and the agreement with the references
                        (mean EF difference, limits of agreement = mean +- 1.96 SD, per-study Dice)
  cohort-summary.md     the same for a person

Where the numbers come from: EDV, ESV, SV, EF and the frames from each study's summary.json; the agreement
with experts' contours or labels from its "reference" (what the report's table "Against the reference" shows,
unrounded; the program writes it with the report, so a study run with --no-report has none); a phantom's truth
from its phantom.json.
"""
import argparse
import csv
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_table  # noqa: E402

FIELDS = ["study", "status", "edv_ml", "esv_ml", "sv_ml", "ef_percent", "ed_frame", "es_frame", "run_time_s",
          "cpu_time_s", "peak_memory_mb", "threads", "warnings", "error", "reference_kind", "reference_ed_frame",
          "reference_es_frame", "reference_edv_ml", "reference_esv_ml", "reference_ef_percent",
          "ef_difference_points", "dice_ed", "dice_es", "distance_ed_mm", "distance_es_mm",
          "max_volume_error_percent", "host", "slurm_job_id"]

def reference_agreement(summary):
    """Each reference frame's agreement from summary.json's "reference" (written with the report): frame,
    reference ml, mesh ml, slices, Dice, mm."""
    return [{"frame": f["frame"], "reference_ml": f["reference_volume_ml"], "mesh_ml": f["mesh_volume_ml"],
             "slices": f["slices"], "dice": f["mean_slice_dice"], "distance_mm": f["mean_distance_mm"]}
            for f in summary.get("reference", {}).get("frames", [])]


def rounded(x, digits):
    return "" if x is None else round(x, digits)


def study_row(study, record_file):
    with open(record_file) as f:
        record = json.load(f)
    outdir = os.path.dirname(record_file)
    row = {k: "" for k in FIELDS}
    row.update(study=study.id, status=record["status"], run_time_s=record["run_time_s"],
               cpu_time_s=record.get("cpu_time_s", ""), peak_memory_mb=record.get("peak_memory_mb", ""),
               threads=record.get("threads", ""), error=record.get("error", ""),
               warnings=" | ".join(record.get("warnings", [])), host=record.get("host", ""),
               slurm_job_id=record.get("slurm_job_id", ""), reference_kind=study.reference_kind)
    if record["status"] == "failed":
        return row
    with open(os.path.join(outdir, "summary.json")) as f:
        summary = json.load(f)
    ef = summary["ejection_fraction"]
    row.update(edv_ml=round(summary["edv_ml"], 2), esv_ml=round(summary["esv_ml"], 2),
               sv_ml=round(summary["stroke_volume_ml"], 2), ef_percent=round(100.0 * ef, 2),
               ed_frame=summary["end_diastolic_frame"], es_frame=summary["end_systolic_frame"])
    if study.phantom is not None:
        with open(os.path.join("phantoms", study.id, "phantom.json")) as f:
            truth = json.load(f)
        volumes = [fr["volume_ml"] for fr in truth["frames"]]
        mesh = [fr["volume_ml"] for fr in summary["frames"]]
        errors = [abs(m - t) / t for m, t in zip(mesh, volumes)]
        ed = max(range(len(volumes)), key=lambda i: volumes[i])
        es = truth["end_systolic_frame"]
        row.update(reference_ed_frame=ed, reference_es_frame=es, reference_edv_ml=round(truth["edv_ml"], 2),
                   reference_esv_ml=round(truth["esv_ml"], 2),
                   reference_ef_percent=round(100.0 * truth["ejection_fraction"], 2),
                   ef_difference_points=round(100.0 * (ef - truth["ejection_fraction"]), 2),
                   max_volume_error_percent=round(100.0 * max(errors), 2))
    elif study.reference_kind:
        rows = [r for r in reference_agreement(summary) if r["reference_ml"]]
        if rows:
            ed = max(rows, key=lambda r: r["reference_ml"])
            es = min(rows, key=lambda r: r["reference_ml"])
            row.update(reference_ed_frame=ed["frame"], reference_edv_ml=ed["reference_ml"],
                       dice_ed=rounded(ed["dice"], 2), distance_ed_mm=rounded(ed["distance_mm"], 2))
            if es is not ed:
                reference_ef = (ed["reference_ml"] - es["reference_ml"]) / ed["reference_ml"]
                row.update(reference_es_frame=es["frame"], reference_esv_ml=es["reference_ml"],
                           dice_es=rounded(es["dice"], 2), distance_es_mm=rounded(es["distance_mm"], 2),
                           reference_ef_percent=round(100.0 * reference_ef, 2),
                           ef_difference_points=round(100.0 * (ef - reference_ef), 2))
    return row


def distribution(values):
    if not values:
        return {"n": 0}
    d = {"n": len(values), "mean": statistics.fmean(values), "median": statistics.median(values),
         "min": min(values), "max": max(values)}
    if len(values) >= 2:
        d["sd"] = statistics.stdev(values)
        q = statistics.quantiles(values, n=4, method="inclusive")
        d["q1"], d["q3"] = q[0], q[2]
    return {k: round(v, 2) if isinstance(v, float) else v for k, v in d.items()}


def agreement(rows):
    """Bland-Altman over the studies with a result and a reference EF: the program's EF minus the reference's."""
    used = [r for r in rows if r["ef_difference_points"] != ""]
    differences = [float(r["ef_difference_points"]) for r in used]
    a = {"n": len(used)}
    if differences:
        a["mean_difference_points"] = round(statistics.fmean(differences), 2)
    if len(differences) >= 2:
        sd = statistics.stdev(differences)
        a["sd_points"] = round(sd, 2)
        a["limits_of_agreement_points"] = [round(a["mean_difference_points"] - 1.96 * sd, 2),
                                           round(a["mean_difference_points"] + 1.96 * sd, 2)]
    a["studies"] = [{k: r[k] for k in ("study", "status", "reference_kind", "ef_percent", "reference_ef_percent",
                                       "ef_difference_points", "dice_ed", "dice_es", "distance_ed_mm",
                                       "distance_es_mm", "max_volume_error_percent")} for r in used]
    return a


def kind_of(row):
    return "phantom truth" if row["reference_kind"] == "phantom truth" else "experts"


def write_text(path, rows, summary):
    def cell(v):
        return "-" if v == "" else str(v).replace("|", "/")

    lines = ["# Cohort summary", "", f"Table: `{summary['table']}`. Studies: {summary['studies']}; " +
             ", ".join(f"{k} {v}" for k, v in summary["status"].items()) + ".", ""]
    ef = summary["ef_percent_ok"]
    if ef["n"]:
        lines.append(f"EF (%) over the {ef['n']} studies with status ok: mean {ef['mean']}" +
                     (f", SD {ef['sd']}, quartiles {ef['q1']} / {ef['median']} / {ef['q3']}" if "sd" in ef else "") +
                     f", range {ef['min']} to {ef['max']}.")
        lines.append("")
    groups = [("all references", summary["agreement_ok"], summary["agreement_all"])]
    groups += [(kind, a["ok"], a["ok_and_flagged"]) for kind, a in summary["agreement_by_reference"].items()]
    for reference, *both in groups:
        for a, title in zip(both, ("status ok", "ok and flagged")):
            if a["n"]:
                text = (f"Agreement with {reference} ({title}, {a['n']} studies): EF difference (program - "
                        f"reference) mean {a['mean_difference_points']} points")
                if "sd_points" in a:
                    lo, hi = a["limits_of_agreement_points"]
                    text += f", SD {a['sd_points']}, limits of agreement {lo} to {hi} points"
                lines += [text + ".", ""]
    columns = ["study", "status", "edv_ml", "esv_ml", "sv_ml", "ef_percent", "ed_frame", "es_frame",
               "reference_ef_percent", "ef_difference_points", "dice_ed", "dice_es", "distance_ed_mm",
               "distance_es_mm", "max_volume_error_percent", "run_time_s", "error"]
    lines.append("| " + " | ".join(columns) + " |")
    lines.append("|" + "---|" * len(columns))
    for r in rows:
        lines.append("| " + " | ".join(cell(r[c]) for c in columns) + " |")
    lines.append("")
    lines.append(f"Run time: {summary['run_time_s_sum']} s over all studies (the sum of their programs' wall times).")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--table", required=True, help="the cohort table (its order, its references)")
    parser.add_argument("--out", required=True, help="the folder to write cohort.csv and the summary into")
    parser.add_argument("records", nargs="+", help="studies/STUDY/study.json of every study")
    a = parser.parse_args()
    studies = cohort_table.read(a.table)
    by_id = {os.path.basename(os.path.dirname(r)): r for r in a.records}
    missing = [s.id for s in studies if s.id not in by_id]
    if missing:
        sys.exit(f"no record for {missing}")
    rows = [study_row(s, by_id[s.id]) for s in studies]

    tmp = os.path.join(a.out, ".cohort.csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, os.path.join(a.out, "cohort.csv"))

    status = {}
    for r in rows:
        status[r["status"]] = status.get(r["status"], 0) + 1
    ok = [r for r in rows if r["status"] == "ok"]
    summary = {
        "table": os.path.abspath(a.table),
        "studies": len(rows),
        "status": status,
        "failed": {r["study"]: r["error"] for r in rows if r["status"] == "failed"},
        "flagged": {r["study"]: r["warnings"] for r in rows if r["status"] == "flagged"},
        "ef_percent_ok": distribution([float(r["ef_percent"]) for r in ok]),
        "ef_percent_ok_and_flagged": distribution([float(r["ef_percent"]) for r in rows if r["ef_percent"] != ""]),
        "agreement_ok": agreement(ok),
        "agreement_all": agreement(rows),
        # Experts and a phantom's exact truth are different references: each on its own too.
        "agreement_by_reference": {kind: {"ok": agreement([r for r in ok if kind_of(r) == kind]),
                                          "ok_and_flagged": agreement([r for r in rows if kind_of(r) == kind])}
                                   for kind in sorted({kind_of(r) for r in rows if r["reference_kind"]})},
        "run_time_s_sum": round(sum(float(r["run_time_s"]) for r in rows), 1),
    }
    with open(os.path.join(a.out, "cohort-summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
        f.write("\n")
    write_text(os.path.join(a.out, "cohort-summary.md"), rows, summary)
    print(f"cohort: {len(rows)} studies, " + ", ".join(f"{k} {v}" for k, v in status.items()), file=sys.stderr)


if __name__ == "__main__":
    main()
