"""Shared helpers of the command-line tests: run cdprbound, write variant case files, count."""
import json
import os
import subprocess
import sys
import tempfile

BINARY = os.environ["CDPRBOUND"]
DATA = sys.argv[1]
_results = {"passed": 0, "failed": 0}


def run(*args):
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    _results["passed" if condition else "failed"] += 1


def load(relative):
    with open(os.path.join(DATA, relative)) as f:
        return json.load(f)


def write_case(directory, name, case, robot=None):
    """Writes a case (and optionally its own robot) into directory; returns the case path."""
    if robot is not None:
        with open(os.path.join(directory, name + "-robot.json"), "w") as f:
            json.dump(robot, f)
        case = dict(case, robot=name + "-robot.json")
    else:
        case = dict(case, robot=os.path.join(DATA, "robots", "planar4.json"))
    path = os.path.join(directory, name + ".json")
    with open(path, "w") as f:
        json.dump(case, f)
    return path


def temporary_directory():
    return tempfile.TemporaryDirectory(prefix="cdprbound-test-")


def finish():
    print(f"{_results['passed']} passed, {_results['failed']} failed")
    sys.exit(1 if _results["failed"] else 0)
