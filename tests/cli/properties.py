"""Properties that hold for any valid case, on seeded random ones (the paper's planar robot at a
random pose, mass, cable stiffness and closure, with E, L0 or both uncertain, and then with the
geometry's kinds: winch and attachment points, the centre of mass, the linear density):
  - every command exits 0 or 1, never 2 (the input is valid) and never by a signal, and a 1 says
    why (one line on stderr, or with --json the document's message; certify: a reason for every
    extremum it could not certify);
  - dk at the nominal parameters returns the case's pose;
  - certified bounds hold every sampled point of the box: at random points and vertices, the pose
    error by dk --at lies within [lower of the min, upper of the max] of every coordinate;
  - a certified enclosure is at most alpha wide and holds the value reported at its best point."""
import json
import os
import random

from common import DATA, check, finish, run, temporary_directory, write_case

CASES = 14
GEOMETRY_CASES = 6
SAMPLES = 6
ROBOT = json.load(open(os.path.join(DATA, "robots", "planar4.json")))
SEED = 20261216
counts = {"runs": 0, "exit 1": 0, "certified extrema": 0, "samples": 0}


def command(*args):
    code, out, err = run(*args)
    counts["runs"] += 1
    counts["exit 1"] += code == 1
    lines = err.strip().splitlines()
    why = lines[0] if len(lines) == 1 else ""
    if code == 1 and not lines and out:  # with --json, the reasons are in the document
        doc = json.loads(out)
        if "extrema" in doc:  # certify: one for every extremum it could not certify
            extrema = doc["extrema"].values()
            reasons = [e[s].get("reason", "") for e in extrema for s in ("min", "max") if not e[s]["certified"]]
            why = reasons[0] if reasons and all(reasons) else ""
        else:
            why = doc.get("message", "")
    check(code == 0 or (code == 1 and why),
          f"{args[0]} {os.path.basename(args[2])} exits {code}" + (f": {why[:100]}" if code else ""))
    return code, out


def random_case(k, rng):
    E = 10 ** rng.uniform(6.3, 7.5)
    uncertainty = {}
    kinds = rng.choice([["E"], ["L0"], ["E", "L0"]]) if k < CASES else rng.choice(
        [["winches"], ["attachments"], ["center_of_mass"], ["linear_density"],
         ["winches", "linear_density"], ["E", "attachments"], ["L0", "center_of_mass"]])
    if "E" in kinds:
        uncertainty["E"] = {"relative": [-rng.uniform(0.02, 0.2), 0.0]}
    if "L0" in kinds:
        uncertainty["L0"] = {"plus_minus": rng.uniform(1e-4, 1e-3)}
    for kind in ("winches", "attachments", "center_of_mass"):
        if kind in kinds:
            uncertainty[kind] = {"plus_minus": rng.uniform(1e-4, 2e-3)}
    if "linear_density" in kinds:
        uncertainty["linear_density"] = {"relative": [-rng.uniform(0, 0.1), rng.uniform(0, 0.1)]}
    return {"name": f"random-{k}", "cables": {"E": E}, "platform_mass": rng.uniform(0.5, 3.0),
            "pose": {"x": rng.uniform(-0.15, 0.15), "z": rng.uniform(-0.3, -0.1),
                     "theta": rng.uniform(-0.05, 0.05)},
            "ik_closure": [{"cable": 1, "Fz": -rng.uniform(12, 30)}],
            "uncertainty": uncertainty, "alpha": 1e-6}


def box_point(case, nominal_L0, corner, rng):
    """A random point of the case's box (a vertex when corner), as dk --at arguments."""
    def pick(lo, hi):
        return rng.choice([lo, hi]) if corner else rng.uniform(lo, hi)
    at = []
    u = case["uncertainty"]
    if "E" in u:
        lo, hi = u["E"]["relative"]
        E = case["cables"]["E"]
        at += ["--at", "E=" + ",".join(repr(pick(E * (1 + lo), E * (1 + hi))) for _ in nominal_L0)]
    if "L0" in u:
        d = u["L0"]["plus_minus"]
        at += ["--at", "L0=" + ",".join(repr(pick(L - d, L + d)) for L in nominal_L0)]
    points = {"winches": ROBOT["winches"], "attachments": ROBOT["platform"]["attachments"],
              "center_of_mass": [ROBOT["platform"]["center_of_mass"]]}
    for kind, nominal in points.items():
        if kind in u:
            d = u[kind]["plus_minus"]
            at += ["--at", kind + "=" + ",".join(repr(pick(v - d, v + d)) for p in nominal for v in p)]
    if "linear_density" in u:
        lo, hi = u["linear_density"]["relative"]
        mu = ROBOT["cables"]["linear_density"]
        at += ["--at", "linear_density=" + ",".join(repr(pick(mu * (1 + lo), mu * (1 + hi)))
                                                    for _ in nominal_L0)]
    return at


with temporary_directory() as tmp:
    for k in range(CASES + GEOMETRY_CASES):
        rng = random.Random(SEED + k)  # each case reproducible alone
        case = random_case(k, rng)
        path = write_case(tmp, case["name"], case)
        print(f"case {json.dumps(case)}")
        code, out = command("ik", "--case", path, "--json")
        if code:
            continue
        nominal_L0 = json.loads(out)["L0"]
        code, out = command("dk", "--case", path, "--json")
        if code == 0:
            pose = json.loads(out)["pose"]
            check(all(abs(pose[c] - case["pose"][c]) < 1e-9 for c in pose),
                  f"{case['name']}: dk at the nominal returns the case's pose")
        # A small cover budget: a case it cannot certify is given up soon (exit 1, with reasons).
        code, out = command("certify", "--case", path, "--cover-boxes", "256", "--json")
        if code not in (0, 1) or not out:
            continue
        extrema = json.loads(out)["extrema"]
        certified = {c: e for c, e in extrema.items() if e["min"]["certified"] and e["max"]["certified"]}
        counts["certified extrema"] += 2 * len(certified)
        for c, e in certified.items():
            for s in ("min", "max"):
                check(e[s]["upper"] - e[s]["lower"] <= case["alpha"] * (1 + 1e-9)
                      and e[s]["lower"] <= e[s]["value"] <= e[s]["upper"],
                      f"{case['name']} {c} {s}: enclosure within alpha, holding its value")
        for n in range(SAMPLES):
            code, out = command("dk", "--case", path, *box_point(case, nominal_L0, n < 2, rng), "--json")
            if code:
                continue
            counts["samples"] += 1
            pose = json.loads(out)["pose"]
            outside = [f"{c}: {pose[c] - case['pose'][c]:.9g} not in [{e['min']['lower']:.9g}, "
                       f"{e['max']['upper']:.9g}]" for c, e in certified.items()
                       if not e["min"]["lower"] - 1e-12 <= pose[c] - case["pose"][c] <= e["max"]["upper"] + 1e-12]
            check(not outside, f"{case['name']} sample {n}: inside the certified bounds {outside}")

print(", ".join(f"{v} {k}" for k, v in counts.items()))
check(counts["certified extrema"] >= 30 and counts["samples"] >= 40,
      "enough of the random cases were certified and sampled to mean something")
finish()
