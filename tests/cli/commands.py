"""The commands on the example cases, checked against model.md and against each other."""
import json
import math
import os

from common import DATA, check, finish, run

case = lambda name: os.path.join(DATA, "cases", name + ".json")
close = lambda a, b, rel: abs(a - b) <= rel * abs(b)

code, out, _ = run("backends")
lines = out.splitlines()
names = [l.split()[0] for l in lines]  # a line a backend, its name first
check(code == 0 and names[:2] == ["vertex", "certified"] and
      {"ipopt", "nlopt-slsqp", "nlopt-lbfgs", "nlopt-mma", "nlopt-cobyla", "nlopt-direct", "ceres"} <= set(names),
      f"backends lists vertex, certified and the optimisers: {out!r}")
check(all("[" in l and "]" in l for l in lines) and "[certified, derivatives]" in lines[1]
      and "global" in lines[names.index("nlopt-direct")]
      and "not in this build" not in out,
      f"backends says what each one is, its capabilities, and that this build has it: {out!r}")
code, out, _ = run("backends", "--names")
check(code == 0 and out.split("\n")[:-1] == names, f"backends --names: one name a line: {out!r}")

code, out, _ = run("ik", "--case", case("paper-nitrile-1kg"), "--json")
ik = json.loads(out)
check(code == 0, "ik exits 0")
check(close(ik["L0"][0], 1.393880437, 1e-8) and close(ik["L0"][2], 1.152156067, 1e-8), "ik L0 as model.md")
check(close(ik["forces"][0][0], 11.11711595, 1e-8) and ik["forces"][0][1] == -20.0 or close(ik["forces"][0][1], -20, 1e-12),
      "ik forces of cable 1")
check(set(ik) >= {"pose", "L0", "forces", "tension_A", "tension_B", "residual"}, "ik JSON keys")
check(ik["pose"] == {"x": 0.0, "z": -0.2, "theta": 0.0}, "ik pose")
check(all(math.isclose(b, math.hypot(*f)) for b, f in zip(ik["tension_B"], ik["forces"])), "tension_B = |F|")

code, out, _ = run("dk", "--case", case("paper-nitrile-1kg"), "--json")
dk = json.loads(out)
check(code == 0 and all(abs(dk["pose"][k] - ik["pose"][k]) < 1e-12 for k in ik["pose"]), "dk at nominal returns the IK pose")

code, out, _ = run("extrema", "--case", case("paper-nitrile-1kg"), "--json")
ex = json.loads(out)
check(code == 0 and ex["status"] == "ok" and ex["backend"] == "vertex", "extrema status ok")
table = {"x": (-0.0303122, 0.0303122), "z": (-0.0284936, 0.0181821), "theta": (-0.0710396, 0.0710396)}
for k, (lo, hi) in table.items():
    check(close(ex["extrema"][k]["min"]["value"], lo, 1e-5) and close(ex["extrema"][k]["max"]["value"], hi, 1e-5),
          f"extrema {k} as model.md")
check(ex["extrema"]["x"]["max"]["vertex"] == [-1, 1, 1, -1], "vertex of max dx")
check(ex["extrema"]["x"]["max"]["params"] == {"E": [4e6, 5e6, 5e6, 4e6]}, "params of max dx")
check(ex["nominal"]["L0"] == ik["L0"], "extrema nominal equals ik")

# dk --at at the vertex of max dx gives the same error as the enumeration.
code, out, _ = run("dk", "--case", case("paper-nitrile-1kg"), "--at", "E=4e6,5e6,5e6,4e6", "--json")
at = json.loads(out)
check(code == 0 and close(at["pose_error"]["x"], ex["extrema"]["x"]["max"]["value"], 1e-9), "dk --at reproduces max dx")
check(at["E"] == [4e6, 5e6, 5e6, 4e6], "dk --at echoes the parameters")
code, out, _ = run("dk", "--case", case("paper-nitrile-1kg"), "--at", "E=4.1e6,4.5e6,4.9e6,5e6", "--at", "L0=1.40,1.39,1.15,1.16", "--json")
both = json.loads(out)
check(code == 0 and both["L0"] == [1.40, 1.39, 1.15, 1.16] and both["residual"] < 1e-12, "dk with E and L0 together")

# cable: cable 1 of the nitrile IK (A1 = (-1, 1), B1 = (-0.25, -0.45)) gives back its forces.
EA = 5e6 * math.pi * 0.006 ** 2 / 4
code, out, _ = run("cable", "--x", "0.75", "--z", "-1.45", "--L0", repr(ik["L0"][0]), "--EA", repr(EA),
                   "--w", repr(0.2219 * 9.81), "--json")
cable = json.loads(out)
check(code == 0 and close(cable["Fx"], ik["forces"][0][0], 1e-9) and close(cable["Fz"], -20.0, 1e-9), "cable recovers cable 1's forces")
check(close(cable["tension_A"], ik["tension_A"][0], 1e-9), "cable tension at A")

# A computation that fails says so: exit 1, JSON with the reason.
code, out, _ = run("cable", "--x", "3", "--z", "0", "--L0", "2", "--EA", "1e3", "--w", "0", "--json")
check(code == 0, "a stretched massless cable is fine")
code, out, _ = run("dk", "--case", case("paper-nitrile-1kg"), "--at", "L0=1.39,1.39,3.0,1.15", "--json")
failed = json.loads(out) if out else {}
check(code in (0, 1) and (code == 0 or failed.get("status") == "failed"), f"dk far away: exit {code}")

# certify: the interval-certified extrema enclose the vertex values, at most alpha wide.
code, out, _ = run("certify", "--case", case("paper-aramid-1kg"), "--quantities", "pose,tensions", "--json")
cert = json.loads(out) if out else {}
check(code == 0 and cert.get("status") == "ok" and cert.get("backend") == "certified", f"certify status ok (exit {code})")
code, out, _ = run("extrema", "--case", case("paper-aramid-1kg"), "--json")
vertex = json.loads(out)
for k in ("x", "z", "theta"):
    for sense in ("min", "max"):
        c, v = cert["extrema"][k][sense], vertex["extrema"][k][sense]
        check(c["certified"] and c["lower"] <= v["value"] <= c["upper"] and c["upper"] - c["lower"] <= cert["alpha"],
              f"certify {sense} d{k} encloses the vertex value within alpha")
        check(c["vertex"] == v["vertex"] and c["params"] == v["params"], f"certify {sense} d{k} at the same vertex")
        check(set(c["stats"]) >= {"boxes", "monotone_fixes", "pruned", "bisections", "depth", "time_s"}, "certify stats")
check(all(f"tension_{end}_{i}" in cert["extrema"] for end in "AB" for i in range(1, 5)), "certify tensions of every cable")
t = cert["extrema"]["tension_B_1"]
check(t["min"]["lower"] <= t["min"]["upper"] < t["max"]["lower"] <= t["max"]["upper"], "tension_B_1: min below max")

# compare: every backend against the certified answer, one result per backend, coordinate, sense.
code, out, _ = run("compare", "--case", case("paper-nitrile-1kg"), "--backends", "vertex,ipopt,ceres", "--json")
cmp = json.loads(out) if out else {}
check(code == 0 and set(cmp) >= {"case", "certified", "results"}, f"compare JSON (exit {code})")
check(len(cmp.get("results", [])) == 3 * 6, "compare: 3 backends x 6 extrema")
for r in cmp.get("results", []):
    check(set(r) >= {"backend", "coordinate", "sense", "value", "params", "status", "gap", "time_s",
                     "iterations", "evaluations", "message"}, "compare result keys")
    check(r["status"] == "global", f"compare {r['backend']} {r['sense']} {r['coordinate']}: {r['status']} {r['message']}")
code, out, _ = run("compare", "--case", case("paper-aramid-1kg"), "--backends", "ipopt,nlopt-lbfgs", "--quantities", "tensions", "--json")
ten = json.loads(out) if out else {}
check(code == 0 and len(ten["results"]) == 2 * 16 and all(r["coordinate"].startswith("tension_") for r in ten["results"]),
      "compare --quantities tensions: 2 backends x 8 tensions x 2 senses")
check(all(r["status"] == "global" for r in ten["results"]),
      "tension extrema found globally: " + ", ".join(f"{r['backend']} {r['sense']} {r['coordinate']} {r['status']}"
                                                     for r in ten["results"] if r["status"] != "global"))
code, out, _ = run("compare", "--case", case("paper-aramid-1kg"), "--backends", "nlopt-mma", "--time-limit", "1e-9", "--json")
tiny = json.loads(out) if out else {}
check(code == 0 and all(r["status"] == "failed" and "time limit" in r["message"] for r in tiny["results"]),
      "a tiny time limit fails every extremum, saying why")
code, out, _ = run("extrema", "--case", case("paper-nitrile-1kg"), "--backend", "nlopt-slsqp", "--start", "random:2", "--json")
ms = json.loads(out) if out else {}
check(code == 0 and ms["status"] == "ok" and close(ms["extrema"]["x"]["max"]["value"], 0.0303122, 1e-5),
      "extrema --backend nlopt-slsqp --start random:2")

# A load on the platform (mass, external wrench) as uncertain parameters: the vertex enumeration
# reports them by kind, dk --at reaches the same point, the certifier proves the extrema (the
# vertex values inside its enclosures), and compare judges the backends against them.
load_case = case("paper-nitrile-load")
code, out, _ = run("extrema", "--case", load_case, "--json")
lx = json.loads(out) if out else {}
zmin = lx["extrema"]["z"]["min"] if code == 0 else {}
check(code == 0 and zmin["params"].get("platform_mass") == [1.1] and len(zmin["params"].get("external_wrench", [])) == 3,
      f"extrema over a load box names its parameters: {zmin.get('params')}")
if zmin:
    w = ",".join(repr(v) for v in zmin["params"]["external_wrench"])
    code, out, _ = run("dk", "--case", load_case, "--at", "platform_mass=1.1", "--at", "external_wrench=" + w, "--json")
    dk = json.loads(out) if out else {}
    check(code == 0 and close(dk["pose_error"]["z"], zmin["value"], 1e-12),
          f"dk --at platform_mass=...,external_wrench=... gives the vertex's z error: {dk.get('pose_error')}")
code, out, _ = run("certify", "--case", load_case, "--json")
lc = json.loads(out) if out else {}
check(code == 0 and all(e[s]["certified"] and e[s]["upper"] - e[s]["lower"] <= 1e-6
                        and e[s]["lower"] <= lx["extrema"][q][s]["value"] <= e[s]["upper"]
                        for q, e in lc["extrema"].items() for s in ("min", "max")),
      "certify proves a load box, each enclosure alpha wide holding the vertex value")
code, out, _ = run("compare", "--case", load_case, "--backends", "vertex", "--json")
lcmp = json.loads(out) if out else {}
check(code == 0 and all(r["status"] == "global" for r in lcmp["results"]),
      "compare over a load box: the vertex enumeration judged global")

# Human-readable output is a table, not JSON.
code, out, _ = run("extrema", "--case", case("paper-aramid-1kg"))
check(code == 0 and "dtheta" in out and "(+1,-1,+1,-1)" in out, "extrema table")

finish()
