"""The certified error budget of the paper's robot (model.md section 5, nitrile, 1 kg): how far
each source of uncertainty alone can move the platform, as proven by cdprbound, drawn with
matplotlib. A notebook in a plain script:

    PYTHONPATH=build/python python3 docs/error_budget.py [error-budget.svg]
"""
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import cdprbound as cb  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parent.parent
NOMINAL = {
    "robot": str(ROOT / "data" / "robots" / "planar4.json"),
    "cables": {"E": 5e6},
    "platform_mass": 1.0,
    "pose": {"x": 0.0, "z": -0.2, "theta": 0.0},
    "ik_closure": [{"cable": 1, "Fz": -20.0}],
    "alpha": 1e-6,
}

# One source at a time: what a designer weighs against the others.
SOURCES = {
    "E -20 %": {"E": {"relative": [-0.2, 0.0]}},
    "L0 ±1 mm": {"L0": {"plus_minus": 0.001}},
    "winches ±1 mm": {"winches": {"plus_minus": 0.001}},
    "attachments ±1 mm": {"attachments": {"plus_minus": 0.001}},
    "mass ±10 %": {"platform_mass": {"relative": [-0.1, 0.1]}},
    "centre of mass ±2 mm": {"center_of_mass": {"plus_minus": 0.002}},
}

names, worst = [], []
for name, uncertainty in SOURCES.items():
    case = cb.Case.from_dict(dict(NOMINAL, name=name, uncertainty=uncertainty))
    doc = case.certify(alpha=1e-6)
    row = []
    for q in ("x", "z", "theta"):
        lo, hi = doc["extrema"][q]["min"], doc["extrema"][q]["max"]
        # A bound that was not proven is not drawn as one.
        row.append(max(abs(lo["lower"]), abs(hi["upper"]))
                   if lo["certified"] and hi["certified"] else np.nan)
    names.append(name)
    worst.append(row)
    print(f"{name:22s} |dx| {row[0] * 1e3:8.3f} mm  |dz| {row[1] * 1e3:8.3f} mm  "
          f"|dtheta| {row[2] * 1e3:8.3f} mrad")

worst = np.array(worst)
fig, ax = plt.subplots(figsize=(9, 4))
y = np.arange(len(names))
for k, (label, scale) in enumerate((("|dx| [mm]", 1e3), ("|dz| [mm]", 1e3),
                                    ("|dθ| [mrad]", 1e3))):
    ax.barh(y + (k - 1) * 0.27, worst[:, k] * scale, height=0.27, label=label)
ax.set_yticks(y, names)
ax.set_xscale("log")
ax.set_xlabel("certified worst-case error (log scale)")
ax.set_title("Paper robot, nitrile, 1 kg, at (0, -0.2): the error budget, proven")
ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5))
fig.tight_layout()
out = sys.argv[1] if len(sys.argv) > 1 else "error-budget.svg"
fig.savefig(out)
print("wrote", out)
