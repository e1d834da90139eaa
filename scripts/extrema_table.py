"""Prints the extrema JSON documents of several cases side by side (cdprbound extrema --json or
certify --json; for certify, also whether every extremum is proven and the widest enclosure)."""
import json
import sys

docs = [json.load(open(path)) for path in sys.argv[1:]]
coordinates = list(docs[0]["extrema"])
width = 16
header = f"{'':<12}" + "".join(f"{d['case']:>{width + 2}}" for d in docs) + "   vertex (S1..Sn)"
print("Extremal positioning errors [m, rad] over the uncertainty box, backend "
      + docs[0]["backend"])
print(header)
for k in coordinates:
    for sense in ("min", "max"):
        values = "".join(f"{d['extrema'][k][sense]['value']:>+{width + 2}.6g}" for d in docs)
        vertices = {tuple(d["extrema"][k][sense].get("vertex", ())) for d in docs}
        vertex = ", ".join("(" + ", ".join(f"{s:+d}" for s in v) + ")" for v in sorted(vertices))
        print(f"{sense + ' d' + k:<12}{values}   {vertex}")
print("time: " + ", ".join(f"{d['case']} {1e3 * d['time_s']:.2f} ms" for d in docs))
if all("lower" in e for d in docs for c in d["extrema"].values() for e in c.values()):
    extrema = [(d, e) for d in docs for c in d["extrema"].values() for e in c.values()]
    proven = sum(1 for _, e in extrema if e["certified"])
    widest = max((e["upper"] - e["lower"]) / d["alpha"] for d, e in extrema if e["certified"])
    print(f"certified: {proven} of {len(extrema)} extrema; every enclosure [lower, upper] at most "
          f"{widest:.2g} alpha wide (alpha: " + ", ".join(f"{d['alpha']:g}" for d in docs) + ")")
