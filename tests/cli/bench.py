"""bench end to end on a small suite: every file written and consistent (row counts, every backend
present, statuses agreeing with the certified bounds), then --resume redoing nothing."""
import csv
import json
import os

from common import DATA, check, finish, run, temporary_directory

BACKENDS = ["vertex", "ipopt", "nlopt-lbfgs", "ceres"]

with temporary_directory() as tmp:
    suite = {"name": "small", "cases": [
        os.path.join(DATA, "cases", "paper-aramid-1kg.json"),
        {"name": "inline-nitrile-L0", "robot": os.path.join(DATA, "robots", "planar4.json"),
         "cables": {"E": 5e6}, "platform_mass": 1.0, "pose": {"x": 0.05, "z": -0.2, "theta": 0.0},
         "ik_closure": [{"cable": 1, "Fz": -20.0}], "uncertainty": {"L0": {"plus_minus": 0.005}},
         "alpha": 1e-6}]}
    suite_file = os.path.join(tmp, "small.json")
    with open(suite_file, "w") as f:
        json.dump(suite, f)
    out = os.path.join(tmp, "out")
    code, stdout, stderr = run("bench", "--suite", suite_file, "--backends", ",".join(BACKENDS), "--out", out)
    check(code == 0, f"bench exits 0: {stderr[-200:]!r}")
    check("2/2" in stderr, "bench prints its progress on stderr")
    for name in ("results.json", "results.csv", "report.md", "profile.svg", "gaps.svg"):
        check(os.path.exists(os.path.join(out, name)), f"bench writes {name}")
    results = json.load(open(os.path.join(out, "results.json")))
    check([c["case"] for c in results["cases"]] == ["paper-aramid-1kg", "inline-nitrile-L0"], "both cases, in order")
    rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
    check(len(rows) == 2 * len(BACKENDS) * 6, f"results.csv: one row a result ({len(rows)})")
    check({r["backend"] for r in rows} == set(BACKENDS), "every backend present")
    for c in results["cases"]:
        alpha = c["alpha"]
        for r in c["results"]:
            ref = c["certified"][r["coordinate"]][r["sense"]]
            check(ref["certified"], f"{c['case']} {r['sense']} {r['coordinate']} certified")
            if r["status"] in ("global", "local"):
                gap = ref["upper"] - r["value"] if r["sense"] == "max" else r["value"] - ref["lower"]
                check(abs(gap - r["gap"]) <= 1e-12 + 1e-9 * abs(gap) and (r["status"] == "global") == (gap <= alpha),
                      f"{c['case']} {r['backend']} {r['sense']} {r['coordinate']}: status {r['status']} agrees with gap {gap}")
    report = open(os.path.join(out, "report.md")).read()
    check(all(f"| {b} |" in report for b in BACKENDS), "report.md has a row per backend")
    check(open(os.path.join(out, "profile.svg")).read().startswith("<svg"), "profile.svg is an SVG")
    # --resume: nothing left to do, the results are kept as they were.
    before = open(os.path.join(out, "results.json")).read()
    code, _, stderr = run("bench", "--suite", suite_file, "--backends", ",".join(BACKENDS), "--out", out, "--resume")
    check(code == 0 and open(os.path.join(out, "results.json")).read() == before, "--resume redoes nothing")
    # A different backend list cannot resume that run.
    code, stdout, stderr = run("bench", "--suite", suite_file, "--backends", "vertex", "--out", out, "--resume")
    check(code == 2 and "cannot resume" in stderr and stdout == "", "resuming with other backends is refused")

    # A case the certificate does not complete (the lower cables up to 50 cm longer hang on their
    # own weight): the report says which extrema, and why.
    sagging = {"name": "sagging", "cases": [
        {"name": "inline-nitrile-sagging", "robot": os.path.join(DATA, "robots", "planar4.json"),
         "cables": {"E": 5e6}, "platform_mass": 1.0, "pose": {"x": 0.0, "z": -0.2, "theta": 0.0},
         "ik_closure": [{"cable": 1, "Fz": -20.0}],
         "uncertainty": {"L0": [None, None, {"offset": [0.0, 0.5]}, {"offset": [0.0, 0.5]}]},
         "alpha": 1e-6}]}
    with open(suite_file, "w") as f:
        json.dump(sagging, f)
    out = os.path.join(tmp, "sagging")
    code, _, stderr = run("bench", "--suite", suite_file, "--backends", "vertex", "--out", out)
    report = open(os.path.join(out, "report.md")).read()
    lines = [l for l in report.splitlines() if l.startswith("- inline-nitrile-sagging: ")]
    check(code == 0 and "## Not certified, and why" in report and len(lines) == 1
          and "6 of 6 extrema not certified: no proof of the branch" in lines[0] and " sags " in lines[0],
          f"report.md gives the reason of an uncertified case: {lines[:1]!r}")

finish()
