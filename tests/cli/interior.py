"""Cases whose worst pose error lies off the vertices of the box (data/suites/interior.json):
every extremum certified, the vertex enumeration judged `local` where it misses one, and both
sides checked by dk --at alone: the best of the box's vertices falls short of the certified
bound, and the certified point, inside the box, reaches it."""
import itertools
import json
import os

from common import DATA, check, finish, run

suite = json.load(open(os.path.join(DATA, "suites", "interior.json")))
SHORT = 0.01  # the vertices fall short of each such extremum by at least 1 % of it


def pose_error(path, kind, values):
    code, out, err = run("dk", "--case", path, "--at", f"{kind}={','.join(map(repr, values))}",
                         "--json")
    assert code == 0, err
    return json.loads(out)["pose_error"]


for entry in suite["cases"]:
    path = os.path.normpath(os.path.join(DATA, "suites", entry))
    case = json.load(open(path))
    name = case["name"]
    code, out, err = run("compare", "--case", path, "--backends", "vertex", "--json")
    check(code == 0, f"{name}: compare exits 0 {err.strip()[:100]}")
    if code != 0:
        continue
    document = json.loads(out)
    certified = document["certified"]
    alpha = case["alpha"]
    check(all(e["certified"] and e["upper"] - e["lower"] <= alpha
              for q in certified.values() for e in q.values()),
          f"{name}: every extremum certified within alpha")

    (kind, spec), = case["uncertainty"].items()  # one relative range, as every case here has
    nominal = json.loads(run("dk", "--case", path, "--json")[1])[kind]
    low, high = spec["relative"]
    corners = [[v * (1 + (high if s > 0 else low)) for v, s in zip(nominal, signs)]
               for signs in itertools.product((-1, 1), repeat=len(nominal))]
    at_corners = [pose_error(path, kind, c) for c in corners]

    interior = [(c, s) for c, q in certified.items() for s, e in q.items()
                if e.get("vertex") is None]
    check(len(interior) > 0, f"{name}: an extremum off the vertices {interior}")
    for coordinate, sense in interior:
        e = certified[coordinate][sense]
        label = f"{name}: {coordinate} {sense}"
        sign = 1 if sense == "max" else -1
        best_corner = max(sign * p[coordinate] for p in at_corners)
        inside = sign * pose_error(path, kind, e["params"][kind])[coordinate]
        bound = sign * (e["lower"] if sign > 0 else e["upper"])
        check(e["lower"] - 1e-3 * alpha <= sign * inside <= e["upper"] + 1e-3 * alpha,
              f"{label}: dk at the certified point {sign * inside:.10g} within "
              f"[{e['lower']:.10g}, {e['upper']:.10g}]")
        check(best_corner < bound - SHORT * abs(bound),
              f"{label}: the best of {len(corners)} vertices (dk) {sign * best_corner:.6g} short "
              f"of the certified bound {sign * bound:.6g} by more than {SHORT:.0%}")
        row, = [r for r in document["results"]
                if r["coordinate"] == coordinate and r["sense"] == sense]
        same = abs(sign * row["value"] - best_corner) <= 1e-12 * abs(best_corner)
        check(row["status"] == "local" and same,
              f"{label}: compare judges the vertex enumeration's {row['value']:.6g} "
              f"{row['status']}")

finish()
