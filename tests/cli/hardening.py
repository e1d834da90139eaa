"""Inputs that used to crash or mislead: a box with no uncertain parameter (every backend, the
certifier), names that break CSV, a directory or an overflowing number where a file is read."""
import csv
import json
import os
import re
import time

from common import DATA, check, finish, load, run, temporary_directory, write_case

nitrile = load("cases/paper-nitrile-1kg.json")
BACKENDS = ["vertex", "certified", "ipopt", "nlopt-slsqp", "nlopt-lbfgs", "nlopt-mma",
            "nlopt-cobyla", "nlopt-direct", "ceres"]

with temporary_directory() as tmp:
    # No uncertainty: the nominal point is the whole box; every error is exactly 0.
    still = dict(nitrile, name="no-uncertainty")
    still.pop("uncertainty")
    path = write_case(tmp, "still", still)
    for backend in BACKENDS:
        code, out, err = run("extrema", "--case", path, "--backend", backend, "--json")
        doc = json.loads(out) if out.strip() else {}
        values = [doc["extrema"][k][s]["value"] for k in ("x", "z", "theta") for s in ("min", "max")] \
            if doc.get("status") == "ok" else []
        check(code == 0 and values == [0.0] * 6 and not err,
              f"no uncertainty: {backend} answers 0 for every extremum (exit {code}) {err.strip()[:80]}")
    code, out, _ = run("certify", "--case", path, "--json", "--quantities", "pose,tensions")
    doc = json.loads(out)
    pose = [doc["extrema"][k][s] for k in ("x", "z", "theta") for s in ("min", "max")]
    check(code == 0 and all(e["certified"] and e["value"] == 0.0 and e["lower"] <= 0 <= e["upper"]
                            for e in pose),
          "no uncertainty: certify proves 0, with a value")
    ik = json.loads(run("ik", "--case", path, "--json")[1])
    tension = doc["extrema"]["tension_B_3"]["max"]
    check(tension["certified"] and abs(tension["value"] - ik["tension_B"][2]) <= 1e-9 * ik["tension_B"][2],
          "no uncertainty: the certified tension is the nominal one")
    code, out, err = run("compare", "--case", path, "--json")
    check(code == 0 and all(r["status"] == "global" for r in json.loads(out)["results"]),
          f"no uncertainty: compare judges every backend global {err.strip()[:80]}")

    # Names with a comma, a quote and a line break: results.csv stays one row a result.
    odd = dict(nitrile, name='odd, "quoted"\nname')
    suite = os.path.join(tmp, "suite.json")
    with open(suite, "w") as f:
        json.dump({"name": "a,b", "cases": [dict(odd, robot=os.path.join(DATA, "robots", "planar4.json"))]}, f)
    out_dir = os.path.join(tmp, "bench")
    code, _, _ = run("bench", "--suite", suite, "--out", out_dir, "--backends", "vertex")
    rows = list(csv.DictReader(open(os.path.join(out_dir, "results.csv"), newline="")))
    check(code == 0 and len(rows) == 6 and all(r["case"] == odd["name"] and r["suite"] == "a,b" and
                                                r["backend"] == "vertex" for r in rows),
          f"results.csv quotes names per RFC 4180 ({len(rows)} rows)")

    # A results.json to resume that lost a field: refused naming it, never read past.
    with open(os.path.join(out_dir, "results.json")) as f:
        doc = json.load(f)
    del doc["cases"][0]["results"]
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump(doc, f)
    code, out, err = run("bench", "--suite", suite, "--out", out_dir, "--backends", "vertex", "--resume")
    check(code == 2 and "results.json" in err and 'field "cases[0].results"' in err,
          f"bench --resume of a cut results.json: exit 2 naming the field: {err.strip()[-120:]!r}")

    # A directory, and a number too large for a double, where a case file is read.
    code, out, err = run("ik", "--case", tmp)
    check(code == 2 and not out and "is a directory" in err and err.count("\n") == 1,
          f"a directory as --case: exit 2, one line: {err.strip()}")
    huge = os.path.join(tmp, "huge.json")
    with open(huge, "w") as f:
        f.write(json.dumps(dict(nitrile, robot=os.path.join(DATA, "robots", "planar4.json"))).replace(
            '"alpha": 1e-05', '"alpha": 1e400'))
    code, out, err = run("certify", "--case", huge)
    check(code == 2 and not out and "huge.json" in err and "too large" in err,
          f"a number over 1.8e308: exit 2 naming the file: {err.strip()}")

    # Bad input that used to pass or to say two lines: exit 2, one line naming the option or field.
    case = os.path.join(DATA, "cases", "paper-nitrile-1kg.json")

    def refused(what, args, *fragments):
        code, out, err = run(*args)
        check(code == 2 and not out and err.count("\n") == 1 and all(f in err for f in fragments),
              f"{what}: exit {code}, {err.strip()[:120]!r}")

    refused("--at with a trailing comma", ["dk", "--case", case, "--at", "E=4e6,4e6,4e6,4e6,"],
            "--at", "empty item")
    refused("--at E given twice", ["dk", "--case", case, "--at", "E=4e6,4e6,4e6,4e6",
                                   "--at", "E=5e6,5e6,5e6,5e6"], "--at", "given twice")
    refused("a backend named twice", ["compare", "--case", case, "--backends", "vertex,vertex"],
            "--backends", "named twice")
    refused("--start for a backend that does not start", ["extrema", "--case", case, "--backend",
                                                          "vertex", "--start", "random:3"],
            "--start", "vertex")
    refused("a backend name with a line break", ["extrema", "--case", case, "--backend", "ab\ncd"],
            "--backend", "ab\\ncd")
    refused("--opt tol=-1 for ipopt", ["extrema", "--case", case, "--backend", "ipopt", "--opt",
                                       "tol=-1"], "--opt", "positive")
    refused("a box budget beyond any use", ["certify", "--case", case, "--max-boxes",
                                            "99999999999999999999"], "--max-boxes")
    refused("a box budget beyond any use", ["certify", "--case", case, "--max-boxes",
                                            "9223372036854775807"], "--max-boxes", "1e12")
    refused("more random starts than any run can take", ["extrema", "--case", case, "--backend",
                                                         "ipopt", "--start", "random:1000000"],
            "--start", "10000")
    infinite = write_case(tmp, "infinite", dict(nitrile, uncertainty={"E": {"relative": [-0.2, 1e308]}}))
    refused("a bound that overflows", ["certify", "--case", infinite], "infinite.json",
            "uncertainty.E", "upper bound of E of cable 1 is not a finite number")
    # Moduli no cable has: refused where they are given, not failing later for another reason.
    huge = write_case(tmp, "huge", dict(nitrile, cables={"E": 1e300}))
    refused("a modulus of 1e300 Pa", ["ik", "--case", huge], "huge.json", '"cables.E"',
            "E = 1e+300 Pa is outside the moduli the model accepts (1000 to 1e+13 Pa)")
    wide = write_case(tmp, "wide", dict(nitrile, uncertainty={"E": {"range": [1e-300, 5e6]}}))
    refused("an E box down to 1e-300 Pa", ["extrema", "--case", wide], "wide.json",
            "uncertainty.E", "cable 1: E = 1e-300 Pa is outside the moduli")
    refused("dk at E = 1e-300 Pa", ["dk", "--case", case, "--at", "E=1e-300,5e6,5e6,5e6"],
            "--at", "E = 1e-300 Pa is outside the moduli")
    code, out, _ = run("dk", "--case", case, "--at", "E=1e3,5e6,5e6,1e13")
    check(code in (0, 1) and "vertical" not in out, "dk at the ends of the accepted moduli runs")
    # A file name too long for the file system: refused naming the field, not thrown past main.
    long_name = "x" * 300 + ".json"
    far = os.path.join(tmp, "far.json")
    with open(far, "w") as f:
        json.dump(dict(nitrile, robot=long_name), f)
    refused("a robot file name too long to look at", ["ik", "--case", far], "far.json",
            '"robot"', "no robot file", "too long")
    far_suite = os.path.join(tmp, "far-suite.json")
    with open(far_suite, "w") as f:
        json.dump({"name": "far", "cases": [long_name]}, f)
    refused("a suite's case file name too long to look at",
            ["bench", "--suite", far_suite, "--out", os.path.join(tmp, "far-bench")],
            "far-suite.json", '"cases[0]"', "no case file", "too long")
    unnamed = write_case(tmp, "unnamed", dict(nitrile, name=""))
    refused("an empty case name", ["ik", "--case", unnamed], "unnamed.json", '"name"', "empty")
    absurd = write_case(tmp, "absurd", dict(nitrile, ik_closure=[{"cable": 1, "Fz": -1e300}]))
    refused("a closure no cable can carry", ["ik", "--case", absurd], "absurd.json",
            '"ik_closure"', "beyond the elastic model")
    short = write_case(tmp, "short", dict(nitrile, uncertainty={"L0": {"plus_minus": 5}}))
    code, out, err = run("ik", "--case", short)
    code, out, err = run("extrema", "--case", short)
    check(code == 2 and "is not positive (-" in err and "000000" not in err,
          f"numbers in messages have 6 digits: {err.strip()[:140]!r}")

    # The vertex enumeration keeps the time limit, and says how far it got.
    code, out, err = run("extrema", "--case", os.path.join(DATA, "cases", "cogiro8-dyneema-E.json"),
                         "--time-limit", "0.005")
    first = out.splitlines()[0] if out else ""
    check(code == 1 and "time limit:" in out and "of 256 vertices visited" in out
          and " 0 evaluations" not in first,
          f"vertex enumeration stops at --time-limit: {out.strip()[-90:]!r}")

    # An inverse kinematics that fails names the cable whose horizontal force it drove towards 0:
    # cable 3, whose Fx falls from 2.60 N at Fz_1 = -20 N to 1.23 N at -18 N (ik at those closures).
    slack = write_case(tmp, "slack", dict(nitrile, cables={"E": 2.723e7}, platform_mass=2.4708,
                                          pose={"x": -0.11957, "z": -0.26655, "theta": 0.0053},
                                          ik_closure=[{"cable": 1, "Fz": -16.93}]))
    code, out, err = run("ik", "--case", slack)
    check(code == 1 and "cable 3's horizontal force went down to " in out and out.count("\n") == 1,
          f"a failed inverse kinematics names the cable it found slack: {out.strip()[-120:]!r}")

    # A multistart keeps one time limit per extremum over all its starts, and says how many ran.
    started = time.monotonic()
    # (A limit that one start fits in even in a sanitized build, where a start is ~10x slower.)
    code, out, err = run("extrema", "--case", os.path.join(DATA, "cases", "paper-nitrile-1kg.json"),
                         "--backend", "ipopt", "--start", "random:10000", "--time-limit", "0.5",
                         "--json")
    seconds = time.monotonic() - started
    notes = [e[s].get("note", "") for e in json.loads(out)["extrema"].values() for s in ("min", "max")] \
        if code == 0 else []
    check(code == 0 and seconds < 6 * 0.5 * 3 + 10 and len(notes) == 6
          and all(re.fullmatch(r"\d+ of 10000 starts run: time limit", n) for n in notes),
          f"6 extrema of 10000 starts each end in {seconds:.1f} s, each noting its cut: {notes[:1]} "
          f"(exit {code}: {out[-120:]!r})")

finish()
