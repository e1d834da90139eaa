"""The layer check (scripts/check_layers.py): the project passes it, and it does fail a tree
whose folders include one another both ways or upwards."""
import os
import subprocess
import sys
import tempfile

ROOT = sys.argv[1]
SCRIPT = os.path.join(ROOT, "scripts", "check_layers.py")
failures = passes = 0


def check(condition, what):
    global failures, passes
    print(("ok   " if condition else "FAIL ") + what)
    failures += 0 if condition else 1
    passes += 1 if condition else 0


def run(root):
    r = subprocess.run([sys.executable, SCRIPT, root], capture_output=True, text=True)
    return r.returncode, r.stdout


code, out = run(ROOT)
check(code == 0 and "0 problems" in out, f"the project's folders point down only: {out.strip()}")

with tempfile.TemporaryDirectory() as tree:
    def write(path, text):
        os.makedirs(os.path.join(tree, os.path.dirname(path)), exist_ok=True)
        with open(os.path.join(tree, path), "w") as f:
            f.write(text)
    write("model/A.hpp", '#include "certify/B.hpp"\n')
    write("certify/B.hpp", '#include "model/A.hpp"\n')
    write("solvers/C.cpp", '#include "solvers/missing.hpp"\n')
    code, out = run(tree)
    check(code == 1 and "layers point down only" in out, "an upward include is refused")
    check("cycle between folders: certify/ -> model/ -> certify/" in out, "the cycle is named")
    check("no file of the project" in out, "an include of no file is refused")

print(f"{passes} passed, {failures} failed")
sys.exit(1 if failures else 0)
