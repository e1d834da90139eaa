"""bench stopped from outside: killed (SIGKILL) or interrupted (SIGINT) while a case runs, its files
are valid and hold the finished cases only; resumed, it writes the same files as a run that was
never stopped. What differs between any two runs is masked: every time (the `time_s` fields, the
CSV's time column, the report's time cells); profile.svg, a picture of the times, is not compared."""
import csv
import io
import json
import os
import re
import signal
import subprocess
import time

from common import BINARY, DATA, check, finish, run, temporary_directory

BACKENDS = "vertex,ipopt,nlopt-lbfgs"
CASES = ["paper-nitrile-1kg", "paper-nylon-1kg", "paper-aramid-1kg", "paper-nitrile-L0-0.01-1kg"]
COMPARED = ("results.json", "results.csv", "report.md", "gaps.svg")
TIME = re.compile(r"\b\d+(\.\d+)? ?(s|ms|us|µs)\b")


def without_times(name, text):
    if name == "results.json":
        def strip(x):
            if isinstance(x, dict):
                return {k: strip(v) for k, v in x.items() if k != "time_s"}
            if isinstance(x, list):
                return [strip(v) for v in x]
            return x
        return json.dumps(strip(json.loads(text)), indent=1)
    if name == "results.csv":
        rows = list(csv.reader(io.StringIO(text)))
        column = rows[0].index("time_s")
        return [r[:column] + r[column + 1:] for r in rows]
    if name == "report.md":
        return TIME.sub("<time>", text)
    return text


def files(out):
    return {n: without_times(n, open(os.path.join(out, n)).read()) for n in COMPARED}


def cases_in(out):
    try:
        return len(json.load(open(os.path.join(out, "results.json")))["cases"])
    except (OSError, ValueError):
        return 0


def stopped_run(suite, out, sig):
    """Starts bench, sends sig once the first case is written; returns (returncode, stderr)."""
    p = subprocess.Popen([BINARY, "bench", "--suite", suite, "--backends", BACKENDS, "--out", out],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while cases_in(out) < 1 and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.005)
    p.send_signal(sig)
    sent = time.monotonic()
    _, err = p.communicate(timeout=120)
    return p.returncode, err, time.monotonic() - sent


with temporary_directory() as tmp:
    suite = os.path.join(tmp, "suite.json")
    with open(suite, "w") as f:
        json.dump({"name": "stops", "cases": [os.path.join(DATA, "cases", c + ".json") for c in CASES]}, f)
    whole = os.path.join(tmp, "whole")
    code, _, err = run("bench", "--suite", suite, "--backends", BACKENDS, "--out", whole)
    check(code == 0 and cases_in(whole) == len(CASES), f"the uninterrupted run: {err[-160:]!r}")
    reference = files(whole)

    for sig, name in ((signal.SIGKILL, "SIGKILL"), (signal.SIGINT, "SIGINT")):
        out = os.path.join(tmp, name)
        code, err, seconds = stopped_run(suite, out, sig)
        written = cases_in(out)
        check(code == -sig and 1 <= written < len(CASES),
              f"{name} during a case ends bench by that signal with {written} of {len(CASES)} "
              f"cases written (status {code})")
        if sig == signal.SIGINT:
            check("interrupted: " in err and "--resume" in err and seconds < 30,
                  f"SIGINT stops bench within {seconds:.2f} s and says how to go on: {err[-120:]!r}")
            left = [n for n in os.listdir(out) if n.endswith(".tmp")]
            check(not left, f"SIGINT leaves no temporary file: {left}")
        code, _, err = run("bench", "--suite", suite, "--backends", BACKENDS, "--out", out, "--resume")
        resumed = files(out)
        for n in COMPARED:
            check(code == 0 and resumed[n] == reference[n],
                  f"after {name} and --resume, {n} is the uninterrupted run's (times aside)")

finish()
