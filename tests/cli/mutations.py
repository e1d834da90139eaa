"""The hostile probe, kept: every field of a case file and of its robot file (and every field of
the uncertainty of a case holding every kind in every form, of a case's region of nominal states
and of an IK family's closure range) replaced in turn by hostile values (negative, zero, tiny,
huge, of the wrong type, missing), each run through
`extrema --json` (which builds the problem, solves the inverse kinematics and enumerates the
vertices). Whatever the input:
  - the exit status is 0, 1 or 2, never a signal, and the run ends within its stated limits;
  - exit 2 prints one line on stderr naming the file, and nothing on stdout;
  - exit 0 or 1 prints one JSON document whose numbers are all finite (a failed value is a
    status, never NaN or inf).
Prints the counts of each outcome."""
import copy
import json
import math
import os
import subprocess

from common import BINARY, DATA, check, finish, load, temporary_directory

HOSTILE = [-1.0, 0.0, 1e-300, 1e308, -1e308, 1e400, "text", None, [], {}, True, [1.0, "x"]]
counts = {"runs": 0, "exit 0": 0, "exit 1": 0, "exit 2": 0, "other": 0}
problems = []


def leaves(node, path=()):
    """Every value of a JSON document with its path, containers included (they can be replaced
    or removed whole)."""
    if path:
        yield path
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, path + (i,))


def replaced(doc, path, value, remove=False):
    doc = copy.deepcopy(doc)
    node = doc
    for key in path[:-1]:
        node = node[key]
    if remove:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return doc


def finite(node):
    if isinstance(node, float):
        return math.isfinite(node)
    if isinstance(node, dict):
        return all(finite(v) for v in node.values())
    if isinstance(node, list):
        return all(finite(v) for v in node)
    return True


def probe(tmp, case, robot, what):
    case_path, robot_path = os.path.join(tmp, "case.json"), os.path.join(tmp, "robot.json")
    with open(robot_path, "w") as f:
        f.write(json.dumps(robot).replace("Infinity", "1e400"))
    with open(case_path, "w") as f:
        f.write(json.dumps(dict(case, robot="robot.json")).replace("Infinity", "1e400"))
    try:
        p = subprocess.run([BINARY, "extrema", "--case", case_path, "--time-limit", "5", "--json"],
                           capture_output=True, text=True, timeout=60)
    except subprocess.TimeoutExpired:
        problems.append(f"{what}: still running after 60 s")
        counts["other"] += 1
        return
    counts["runs"] += 1
    code, out, err = p.returncode, p.stdout, p.stderr
    if code == 2:
        counts["exit 2"] += 1
        lines = err.strip().splitlines()
        if len(lines) != 1 or out or not ("case.json" in lines[0] or "robot.json" in lines[0]):
            problems.append(f"{what}: exit 2 without one line naming the file: {err.strip()[:160]!r}")
    elif code in (0, 1):
        counts[f"exit {code}"] += 1
        try:
            doc = json.loads(out)
        except ValueError:
            problems.append(f"{what}: exit {code} without a JSON document: {out[:120]!r}")
            return
        if not finite(doc) or "NaN" in out or "Infinity" in out:
            problems.append(f"{what}: a number that is not finite in the output")
    else:
        counts["other"] += 1
        problems.append(f"{what}: exit status {code}: {err.strip()[-160:]!r}")


with temporary_directory() as tmp:
    case = load("cases/paper-nitrile-1kg.json")
    robot = load("robots/planar4.json")
    # Every kind of uncertainty in every form: the geometry case's box, field by field.
    geometry = load("cases/paper-nitrile-geometry.json")
    # A region of nominal states over an uncertainty box, field by field of the region.
    region = load("cases/paper-nitrile-region-L0.json")
    # An IK family: a closure range, field by field of the closure.
    family = load("cases/paper-nitrile-ik-family.json")
    for name, doc in (("case", case), ("robot", robot), ("geometry case", geometry),
                      ("region case", region), ("family case", family)):
        for path in list(leaves(doc)):
            if path == ("robot",) or (doc is geometry and path[0] != "uncertainty") or (
                    doc is region and path[0] != "region") or (
                    doc is family and path[0] != "ik_closure"):
                continue
            where = name + "." + ".".join(map(str, path))
            variants = [(v, False) for v in HOSTILE] + [(None, True)]
            for value, remove in variants:
                mutated = replaced(doc, path, value, remove)
                what = f"{where} {'removed' if remove else '= ' + json.dumps(value)}"
                if name != "robot":
                    probe(tmp, mutated, robot, what)
                else:
                    probe(tmp, case, mutated, what)

print(", ".join(f"{v} {k}" for k, v in counts.items()))
for p in problems:
    print("  " + p)
check(not problems and counts["other"] == 0,
      f"{counts['runs']} mutated files: exit 0, 1 or 2 as promised ({len(problems)} problems)")
check(counts["exit 2"] > counts["runs"] // 2, "most mutations are refused as bad input")
finish()
