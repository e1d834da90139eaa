"""The installed package: `cmake --install` into a fresh prefix, a small project of its own built
against it with find_package(cdprbound), run on the paper's case; its certified enclosures equal
the command line's, and bad input reaches it as std::invalid_argument with the command line's
message. Arguments: DATA BUILD_DIR CONSUMER_SOURCE (CDPRBOUND and CMAKE in the environment)."""
import json
import os
import subprocess
import sys

from common import BINARY, DATA, check, finish, run, temporary_directory

BUILD, SOURCE = sys.argv[2], sys.argv[3]
CMAKE = os.environ.get("CMAKE", "cmake")


def step(*args):
    p = subprocess.run(list(args), capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout + p.stderr


def main():
    case = os.path.join(DATA, "cases", "paper-nitrile-1kg.json")
    with temporary_directory() as d:
        prefix = os.path.join(d, "prefix")
        code, log = step(CMAKE, "--install", BUILD, "--prefix", prefix)
        check(code == 0, "cmake --install into a fresh prefix" + ("" if code == 0 else log[-400:]))
        installed = os.path.join(prefix, "include", "cdprbound")
        check(sorted(os.listdir(installed)) == ["Case.hpp"],
              f"the public header alone is installed ({os.listdir(installed)})")
        check(os.path.exists(os.path.join(prefix, "lib", "cmake", "cdprbound",
                                          "cdprboundConfigVersion.cmake")),
              "the package's version file")
        consumer = os.path.join(d, "build")
        code, log = step(CMAKE, "-S", SOURCE, "-B", consumer, "-DCMAKE_BUILD_TYPE=Release",
                         "-DCMAKE_PREFIX_PATH=" + prefix,
                         "-DCMAKE_CXX_FLAGS=" + os.environ.get("CONSUMER_CXX_FLAGS", ""),
                         "-DCMAKE_EXE_LINKER_FLAGS=" + os.environ.get("CONSUMER_LINKER_FLAGS", ""))
        check(code == 0, "the consumer configures with find_package(cdprbound)"
              + ("" if code == 0 else log[-600:]))
        code, log = step(CMAKE, "--build", consumer)
        check(code == 0, "the consumer builds" + ("" if code == 0 else log[-600:]))
        program = os.path.join(consumer, "consumer")
        code, out = step(program, case)
        lines = [l.split() for l in out.strip().splitlines()]
        _, cli, _ = run("certify", "--case", case, "--alpha", "1e-5", "--json")
        reference = json.loads(cli)["extrema"]
        same = len(lines) == 6 and all(
            json.loads(lo) == reference[q][s]["lower"] and json.loads(hi) == reference[q][s]["upper"]
            for q, s, lo, hi in lines)
        check(code == 0 and same, "its certified enclosures are the command line's")
        # Table I gives 6 digits: its value lies within 5e-8 of the enclosure.
        check(any(q == "x" and s == "min" and float(lo) - 5e-8 <= -0.0303122 <= float(hi) + 5e-8
                  for q, s, lo, hi in lines), "min dx encloses Table I's -0.0303122")
        code, out = step(program, os.path.join(d, "missing.json"))
        check(code == 2 and "missing.json: cannot open the file" in out,
              f"bad input arrives as std::invalid_argument ({out.strip()[:120]})")
    finish()


main()
