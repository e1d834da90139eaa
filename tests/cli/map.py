"""cdprbound map end to end (interfaces.md): at grid poses its certified enclosures are those of
`certify` at the same poses; one process, two shards merged, two MPI ranks, and a run interrupted
(SIGINT) then resumed give the same files but for the times; a pose the IK does not reach is a failed row with
its reason, the others go on; bad --grid, --shard and --merge are refused with one line."""
import csv
import io
import json
import os
import re
import signal
import subprocess
import time

from common import BINARY, DATA, check, finish, run, temporary_directory, write_case

GRID = "x=0:0.1:3,z=-0.3:-0.1:2"
FILES = ("map.csv", "map.json", "map.svg", "report.md")


def without_times(name, text):
    if name == "map.json":
        doc = json.loads(text)
        for row in doc["rows"]:
            row.pop("time_s")
        return json.dumps(doc, indent=1)
    if name == "map.csv":
        rows = list(csv.reader(io.StringIO(text)))
        column = rows[0].index("time_s")
        return [r[:column] + r[column + 1:] for r in rows]
    if name == "report.md":
        return re.sub(r"Compute time [0-9.e+-]+ s", "Compute time <time> s", text)
    return text


def files(out):
    return {n: without_times(n, open(os.path.join(out, n)).read()) for n in FILES}


def rows_in(out):
    try:
        return sum(1 for _ in open(os.path.join(out, "rows.jsonl"))) - 1
    except OSError:
        return 0


case = os.path.join(DATA, "cases", "paper-nitrile-1kg.json")
nominal = json.load(open(case))
with temporary_directory() as tmp:
    whole = os.path.join(tmp, "whole")
    code, out, err = run("map", "--case", case, "--grid", GRID, "--out", whole)
    check(code == 0 and "6 poses: 6 certified" in out, f"a 3 x 2 map certified: {out.strip()}")
    rows = json.load(open(os.path.join(whole, "map.json")))["rows"]
    header = next(csv.reader(open(os.path.join(whole, "map.csv"))))
    check(header[:5] == ["x", "z", "theta", "status", "reason"] and header[-1] == "time_s"
          and "theta_max_upper" in header, "map.csv: the pose, status, reason, Q_S columns, time")

    # The map's enclosures are certify's at the same poses (the IK continued, not cold-started,
    # may differ in the last bits of the nominal: the bounds agree far inside alpha).
    for row in (rows[0], rows[4]):
        at = dict(nominal, pose={"x": row["x"], "z": row["z"], "theta": row["theta"]})
        path = write_case(tmp, "at", at)
        code, out, _ = run("certify", "--case", path, "--json")
        extrema = json.loads(out)["extrema"]
        close = all(abs(row[f"{q}_{s}_{b}"] - extrema[q][s][b]) <= 1e-12
                    for q in ("x", "z", "theta") for s in ("min", "max") for b in ("lower", "upper"))
        check(code == 0 and close, f"the map at x = {row['x']}, z = {row['z']} is certify's there")

    # Tension limits (a case's override of the robot's): each row's verdict is the worst of
    # certify's at that pose, and its margin is recomputed from the row's own bounds.
    limited = dict(nominal, cables=dict(nominal["cables"], tension_limits=[12, 25]))
    limited_path = write_case(tmp, "limited", limited)
    limits_out = os.path.join(tmp, "limits")
    code, out, err = run("map", "--case", limited_path, "--grid", "x=0:0.1:2,z=-0.2:-0.2:1",
                         "--quantities", "pose,tensions", "--out", limits_out)
    limit_rows = json.load(open(os.path.join(limits_out, "map.json")))["rows"]
    order = ["kept", "maybe", "unknown", "broken"]
    for row in limit_rows:
        at = dict(limited, pose={"x": row["x"], "z": row["z"], "theta": row["theta"]})
        code, out, _ = run("certify", "--case", write_case(tmp, "at", at), "--quantities",
                           "tensions", "--json")
        verdicts = [e["limit_broken"] for q in json.loads(out)["extrema"].values()
                    for e in q.values()]
        margin = min(min(row[f"tension_{e}_{i}_min_lower"] - 12,
                         25 - row[f"tension_{e}_{i}_max_upper"]) for e in "AB" for i in range(1, 5))
        check(row["tension_limits"] == max(verdicts, key=order.index)
              and abs(row["tension_limit_margin"] - margin) <= 1e-12,
              f"tension limits at x = {row['x']}: {row['tension_limits']}, margin "
              f"{row['tension_limit_margin']:.4g} N, as certify says there")
    check([r["tension_limits"] for r in limit_rows] == ["broken", "broken"]
          and "margin to the tension limits" in open(os.path.join(limits_out, "map.svg")).read(),
          "cable 1's 25.6 N at the winch passes 25 N: broken, drawn in the margin panel")

    # Two shards, merged: the same files.
    shards = [os.path.join(tmp, f"share{i}") for i in range(2)]
    for i, d in enumerate(shards):
        code, _, err = run("map", "--case", case, "--grid", GRID, "--shard", f"{i}/2", "--out", d)
        check(code == 0 and rows_in(d) == 3, f"shard {i}/2 does its 3 poses")
    merged = os.path.join(tmp, "merged")
    code, out, err = run("map", "--merge", *shards, "--out", merged)
    check(code == 0 and files(merged) == files(whole),
          f"two shards merged give the one-process files: {out.strip()} {err.strip()}")

    # Two MPI ranks (OpenMPI, as root on 2 cores): the same files. A build without MPI (the
    # sanitized one) refuses the job instead, with its one line.
    ranks = os.path.join(tmp, "ranks")
    try:
        p = subprocess.run(["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", "2", BINARY,
                            "map", "--case", case, "--grid", GRID, "--out", ranks],
                           capture_output=True, text=True, timeout=300)
        if os.environ.get("CDPR_MPI") == "1":
            check(p.returncode == 0 and "2 ranks" in p.stdout and files(ranks) == files(whole),
                  f"two MPI ranks give the one-process files: {p.stdout.strip()} "
                  f"{p.stderr.strip()[-200:]}")
        else:
            check(p.returncode != 0 and "this build has no MPI" in p.stderr,
                  "a build without MPI refuses a job of two ranks")
    except FileNotFoundError:
        check(False, "mpirun is missing (scripts/install-deps.sh installs openmpi-bin)")

    # Interrupted by SIGINT once a pose is written, then resumed: the same files.
    stopped = os.path.join(tmp, "stopped")
    p = subprocess.Popen([BINARY, "map", "--case", case, "--grid", GRID, "--out", stopped],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while rows_in(stopped) < 1 and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    p.send_signal(signal.SIGINT)
    _, err = p.communicate(timeout=120)
    kept = rows_in(stopped)
    check(p.returncode == -signal.SIGINT and 1 <= kept <= 6,
          f"SIGINT ends the map by the signal, {kept} poses kept ({err.strip()[-80:]!r})")
    # A line half-written by a killed run is dropped on resume.
    with open(os.path.join(stopped, "rows.jsonl"), "a") as f:
        f.write('{"index": 5, "pose": [0.1, -0')
    code, out, err = run("map", "--case", case, "--grid", GRID, "--out", stopped, "--resume")
    check(code == 0 and files(stopped) == files(whole), f"resumed, the same files: {out.strip()}")

    # A pose the IK does not reach is a failed row with its reason; the others are done.
    far = os.path.join(tmp, "far")
    code, out, _ = run("map", "--case", case, "--grid", "x=0:3:2", "--out", far)
    rows = json.load(open(os.path.join(far, "map.json")))["rows"]
    check(code == 0 and rows[0]["status"] == "certified" and rows[1]["status"] == "failed"
          and rows[1]["reason"].startswith("inverse kinematics:") and rows[1]["x_min"] is None,
          f"x = 3 fails with its reason, x = 0 is certified: {rows[1]['reason']!r}")
    svg = open(os.path.join(far, "map.svg")).read()
    check("url(#uncertified)" not in svg and "#3a3a3a" in svg, "the failed pose is drawn dark")

    # Bad input: one line, exit 2.
    for what, args, fragment in (
            ("an unknown coordinate", ["--grid", "y=0:1:2"], 'field "y"'),
            ("a grid without N", ["--grid", "x=0:1"], "expected LO:HI:N"),
            ("an inverted axis", ["--grid", "x=1:0:3"], "inverted"),
            ("a shard out of range", ["--grid", GRID, "--shard", "2/2"], "0 <= I < N"),
            ("a pose-only backend asked tensions", ["--grid", GRID, "--backend", "vertex",
                                                    "--quantities", "tensions"], "pose errors only")):
        code, out, err = run("map", "--case", case, "--out", os.path.join(tmp, "bad"), *args)
        check(code == 2 and out == "" and err.count("\n") == 1 and fragment in err,
              f"map refuses {what}: {err.strip()!r}")
    other = os.path.join(tmp, "other")
    run("map", "--case", case, "--grid", "x=0:0.1:2", "--out", other, "--backend", "vertex")
    code, _, err = run("map", "--merge", shards[0], other, "--out", os.path.join(tmp, "mixed"))
    check(code == 2 and "a share of another map" in err, f"merge refuses shares of two maps: {err.strip()!r}")
finish()
