"""Writes the benchmark suites of data/suites/: paper.json (every case of the paper's
example), workspace.json (poses spread over the planar robot's workspace, seeded, with E and L0
uncertainties of several sizes, some near slack) and spatial.json (the 8-cable robot at several
poses), sources.json (each uncertainty source beyond E and L0 alone and combined, planar and
spatial), regions.json (regions of nominal states: an L0 box of nominal lengths, with an
uncertainty box on top) and interior.json (cases whose worst error lies off the vertices, with
their case files). Run from the repository root: python3 scripts/make_suites.py"""
import json
import random

MATERIALS = {"nitrile": 5e6, "nylon": 5e9, "aramid": 1e11}


def planar(name, material, mass, uncertainty, alpha, pose=(0.0, -0.2, 0.0), description="",
           region=None, fz=None):
    """fz: cable 1's Fz, a value or a range (an IK family); -20 N per kg by default."""
    x, z, theta = pose
    case = {"name": name, "description": description, "robot": "../robots/planar4.json",
            "cables": {"E": MATERIALS[material]}, "platform_mass": mass,
            "pose": {"x": x, "z": z, "theta": theta},
            "ik_closure": [{"cable": 1, "Fz": -20.0 * mass if fz is None else fz}],
            "uncertainty": uncertainty}
    if region:
        case["region"] = region
    case["alpha"] = alpha
    return case


E20 = {"E": {"relative": [-0.2, 0.0]}}
paper = {
    "name": "paper",
    "description": "Every case of the example of model.md section 5.",
    "cases": [
        "../cases/paper-nitrile-1kg.json",
        "../cases/paper-nylon-1kg.json",
        "../cases/paper-aramid-1kg.json",
        planar("paper-nylon-100kg", "nylon", 100.0, E20, 1e-8, description="nylon, 100 kg, E in [0.8 E, E]"),
        planar("paper-aramid-100kg", "aramid", 100.0, E20, 1e-9, description="aramid, 100 kg, E in [0.8 E, E]"),
        "../cases/paper-nitrile-L0-0.01-1kg.json",
        "../cases/paper-nitrile-L0-0.02-1kg.json",
        "../cases/paper-aramid-L0-0.01-100kg.json",
        "../cases/paper-aramid-L0-0.02-100kg.json",
    ],
}

rng = random.Random(2026)
workspace = {"name": "workspace",
             "description": "56 seeded poses over the planar robot's workspace; E and L0 "
                            "uncertainties of several sizes; the last poses near the edges, where "
                            "the lower cables come close to slack.",
             "cases": []}
for k in range(56):
    edge = k >= 48
    x = rng.uniform(-0.55, 0.55) if edge else rng.uniform(-0.4, 0.4)
    z = rng.uniform(0.1, 0.35) if edge else rng.uniform(-0.5, 0.2)
    theta = rng.uniform(-0.1, 0.1)
    material = ["nitrile", "nylon", "aramid"][k % 3]
    if k % 2 == 0:
        size = [0.05, 0.1, 0.2][(k // 2) % 3]
        uncertainty = {"E": {"relative": [-size, 0.0]}}
        alpha = {"nitrile": 1e-5, "nylon": 1e-9, "aramid": 1e-10}[material]
    else:
        d = {"nitrile": [0.002, 0.005, 0.01], "nylon": [1e-5, 1e-4, 1e-3],
             "aramid": [1e-6, 1e-5, 1e-4]}[material][(k // 2) % 3]
        uncertainty = {"L0": {"plus_minus": d}}
        alpha = 1e-6 if material == "nitrile" else 1e-9
    workspace["cases"].append(planar(f"ws{k + 1:02d}-{material}", material, 1.0, uncertainty, alpha,
                                     (round(x, 4), round(z, 4), round(theta, 4))))

spatial = {"name": "spatial",
           "description": "The 8-cable robot (cogiro8.json) at several poses, E of every cable "
                          "in [0.95 E, E] (8 parameters).",
           "cases": []}
for k, pose in enumerate([(0, 0, 2, 0, 0, 0), (0.8, -0.5, 2.4, 0.03, -0.02, 0.05),
                          (-1.5, 1, 1.5, -0.04, 0.05, -0.1), (1.2, 1.2, 2.0, 0, 0, 0.1)]):
    x, y, z, roll, pitch, yaw = pose
    spatial["cases"].append({
        "name": f"cogiro-{k + 1}", "robot": "../robots/cogiro8.json",
        "pose": {"x": x, "y": y, "z": z, "roll": roll, "pitch": pitch, "yaw": yaw},
        "ik_closure": [{"cable": 1, "tension_B": 400.0}, {"cable": 2, "tension_B": 400.0}],
        "uncertainty": {"E": {"relative": [-0.05, 0.0]}}, "alpha": 1e-9})

# Sources of uncertainty beyond E and L0, alone and with them, at realistic sizes: the platform's
# mass within +-10 %, an external wrench at G (a push of up to 0.5 N or 5 % of the planar
# platform's weight, 20 N on the spatial one), winch and attachment points surveyed to +-1 mm
# (+-0.1 mm on the stiff cables, where +-1 mm is not certified yet), the centre of mass within
# +-2 mm, the cables' linear density within +-5 %.
MASS10 = {"platform_mass": {"relative": [-0.1, 0.1]}}
PUSH = {"external_wrench": {"range": [[-0.5, 0.5], [-0.5, 0.5], [-0.05, 0.05]]}}
WINCHES1 = {"winches": {"plus_minus": 0.001}}
ATTACHMENTS1 = {"attachments": {"plus_minus": 0.001}}
COM2 = {"center_of_mass": {"plus_minus": 0.002}}
MU5 = {"linear_density": {"relative": [-0.05, 0.05]}}
sources = {"name": "sources",
           "description": "Each uncertainty source beyond E and L0 (the platform's mass and "
                          "centre of mass, an external wrench, the winch and attachment points, "
                          "the cables' linear density) alone, together, and with E or L0; planar "
                          "and spatial.",
           "cases": [
               planar("src-nitrile-mass", "nitrile", 1.0, MASS10, 1e-6, description="mass +-10 %"),
               planar("src-nitrile-wrench", "nitrile", 1.0, PUSH, 1e-6,
                      description="external wrench: +-0.5 N each way, +-0.05 N m"),
               planar("src-nitrile-mass-wrench", "nitrile", 1.0, {**MASS10, **PUSH}, 1e-6,
                      description="mass +-10 % and the external wrench"),
               planar("src-nitrile-E-mass", "nitrile", 1.0, {**E20, **MASS10}, 1e-5,
                      description="E in [0.8 E, E] and mass +-10 %"),
               planar("src-nitrile-L0-mass", "nitrile", 1.0, {"L0": {"plus_minus": 0.001}, **MASS10},
                      1e-6, description="L0 +-1 mm and mass +-10 %"),
               planar("src-nitrile-mass-offcentre", "nitrile", 1.0, MASS10, 1e-6, (0.2, -0.1, 0.05),
                      description="mass +-10 %, off the centre"),
               planar("src-aramid-100kg-mass", "aramid", 100.0, MASS10, 1e-9,
                      description="aramid, 100 kg, mass +-10 %"),
               planar("src-nitrile-winches", "nitrile", 1.0, WINCHES1, 1e-6,
                      description="winch points +-1 mm"),
               planar("src-nitrile-attachments", "nitrile", 1.0, ATTACHMENTS1, 1e-6,
                      description="attachment points +-1 mm"),
               planar("src-nitrile-com", "nitrile", 1.0, COM2, 1e-6,
                      description="centre of mass +-2 mm"),
               planar("src-nitrile-mu", "nitrile", 1.0, MU5, 1e-6,
                      description="linear density +-5 %"),
               planar("src-nitrile-winches-attachments", "nitrile", 1.0,
                      {**WINCHES1, **ATTACHMENTS1}, 1e-6,
                      description="winch and attachment points +-1 mm (16 parameters)"),
               planar("src-nitrile-winches-L0", "nitrile", 1.0,
                      {**WINCHES1, "L0": {"plus_minus": 0.001}}, 1e-6,
                      description="winch points and L0 +-1 mm (a survey and the encoders)"),
               planar("src-nitrile-mu-mass-com", "nitrile", 1.0, {**MU5, **MASS10, **COM2}, 1e-6,
                      description="linear density +-5 %, mass +-10 %, centre of mass +-2 mm"),
               planar("src-nitrile-attachments-offcentre", "nitrile", 1.0, ATTACHMENTS1, 1e-6,
                      (0.2, -0.1, 0.05), description="attachment points +-1 mm, off the centre"),
               planar("src-aramid-100kg-winches", "aramid", 100.0,
                      {"winches": {"plus_minus": 0.0001}}, 1e-9,
                      description="aramid, 100 kg, winch points +-0.1 mm"),
               planar("src-aramid-100kg-mu", "aramid", 100.0, MU5, 1e-9,
                      description="aramid, 100 kg, linear density +-5 %"),
           ]}
for name, uncertainty in (("mass", MASS10),
                          ("wrench", {"external_wrench": {"range": [[-20, 20]] * 3 + [[-2, 2]] * 3}}),
                          ("E-mass", {"E": {"relative": [-0.05, 0.0]}, **MASS10}),
                          ("winches", {"winches": {"plus_minus": 0.0001}}),
                          ("two-winches", {"winches": [{"plus_minus": 0.001}] * 2 + [None] * 6}),
                          ("two-attachments",
                           {"attachments": [{"plus_minus": 0.001}] * 2 + [None] * 6}),
                          ("com", COM2),
                          ("mu", MU5)):
    sources["cases"].append({
        "name": f"src-cogiro-{name}", "robot": "../robots/cogiro8.json",
        "pose": {"x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0, "yaw": 0},
        "ik_closure": [{"cable": 1, "tension_B": 400.0}, {"cable": 2, "tension_B": 400.0}],
        "uncertainty": uncertainty, "alpha": 1e-9})

# Regions of nominal states (the paper's section VI): every rest-length vector of the region's L0
# box is a nominal state, and the error is measured from the branch there at the nominal values
# of the uncertain parameters. The paper's section VII box (10 cm longer) and its shorter twin,
# a centimetre, the encoders on top, off the centre, the mass, stiff cables, the spatial robot.
def cogiro(name, uncertainty, region, description, tension=400.0):
    """tension: cable 1's tension at B, a value or a range (an IK family)."""
    case = {"name": name, "description": description, "robot": "../robots/cogiro8.json",
            "pose": {"x": 0, "y": 0, "z": 2, "roll": 0, "pitch": 0, "yaw": 0},
            "ik_closure": [{"cable": 1, "tension_B": tension}, {"cable": 2, "tension_B": 400.0}],
            "uncertainty": uncertainty}
    if region:
        case["region"] = region
    case["alpha"] = 1e-9
    return case


regions = {"name": "regions",
           "description": "Regions of nominal states: an L0 box of nominal lengths, or the IK "
                          "family of a closure range (the paper's section VI), with E, L0, the "
                          "mass or the winch points uncertain on top; planar and spatial.",
           "cases": [
               "../cases/paper-nitrile-region-1cm.json",
               "../cases/paper-nitrile-region-L0.json",
               "../cases/paper-nitrile-section7.json",
               "../cases/paper-nitrile-section7-shorter.json",
               planar("reg-nitrile-E-offcentre", "nitrile", 1.0, E20, 1e-5, (0.2, -0.1, 0.05),
                      "rest lengths +-5 mm as nominal states, E in [0.8 E, E], off the centre",
                      {"L0": {"plus_minus": 0.005}}),
               planar("reg-nitrile-mass-E", "nitrile", 1.0, {**E20, **MASS10}, 1e-5,
                      description="rest lengths up to 1 cm shorter as nominal states, E in "
                                  "[0.8 E, E], mass +-10 %",
                      region={"L0": {"offset": [-0.01, 0.0]}}),
               planar("reg-nitrile-winches", "nitrile", 1.0, WINCHES1, 1e-6,
                      description="rest lengths +-1 mm as nominal states, winch points +-1 mm",
                      region={"L0": {"plus_minus": 0.001}}),
               planar("reg-nylon-E", "nylon", 1.0, E20, 1e-8,
                      description="nylon, rest lengths +-0.01 mm as nominal states, E in "
                                  "[0.8 E, E]", region={"L0": {"plus_minus": 0.00001}}),
               planar("reg-aramid-100kg-E", "aramid", 100.0, E20, 1e-9,
                      description="aramid, 100 kg, rest lengths +-0.01 mm as nominal states, E in "
                                  "[0.8 E, E]", region={"L0": {"plus_minus": 0.00001}}),
               cogiro("reg-cogiro-E", {"E": {"relative": [-0.05, 0.0]}},
                      {"L0": {"plus_minus": 0.00005}},
                      "CoGiRo, rest lengths +-0.05 mm as nominal states, E in [0.95 E, E]"),
               cogiro("reg-cogiro-mass", MASS10, {"L0": [{"plus_minus": 0.0005}] * 2 + [None] * 6},
                      "CoGiRo, the rest lengths of cables 1 and 2 +-0.5 mm as nominal states, "
                      "mass +-10 %"),
               "../cases/paper-nitrile-ik-family.json",
               "../cases/paper-nitrile-ik-family-1N.json",
               planar("fam-nitrile-E-offcentre", "nitrile", 1.0, E20, 1e-5, (0.2, -0.1, 0.05),
                      "the IK family with Fz_1 in [-20, -19.5] N, E in [0.8 E, E], off the centre",
                      fz=[-20.0, -19.5]),
               planar("fam-nitrile-L0", "nitrile", 1.0, {**E20, "L0": {"plus_minus": 0.001}},
                      1e-5, description="the IK family with Fz_1 in [-20, -19.5] N, E in "
                                        "[0.8 E, E], the encoders +-1 mm on top",
                      fz=[-20.0, -19.5]),
               planar("fam-nitrile-mass-E", "nitrile", 1.0, {**E20, **MASS10}, 1e-5,
                      description="the IK family with Fz_1 in [-20, -19] N, E in [0.8 E, E], "
                                  "mass +-10 %", fz=[-20.0, -19.0]),
               cogiro("fam-cogiro-E", {"E": {"relative": [-0.05, 0.05]}}, None,
                      "CoGiRo, the IK family with cable 1's tension at B in [390, 400] N, E "
                      "+-5 %", tension=[390.0, 400.0]),
           ]}

# Cases whose worst pose error lies off the vertices of the box, where the vertex enumeration is
# a local answer only (found by comparing it with the certified extrema over poses, masses and E
# ranges of the planar robot; tests/cli/interior.py checks them with dk alone). Written as case
# files too, so that each can be certified on its own.
WORN = {"E": {"relative": [-0.7, 0.0]}}
interior_cases = [
    planar("interior-aramid-5kg-wide-E", "aramid", 5.0, WORN, 1e-10, (-0.3, -0.2, 0.0),
           "Aramid cables (E = 1e11 Pa), 5 kg, off the centre at x = -0.3 m, E of every cable in "
           "[0.3 E, E] (worn or unknown cables). The highest dtheta lies on a face of the box, not "
           "at a vertex: 1.824e-5 rad at E_1 = 0.444 E, E_3 = 0.3 E (the best vertex 1.695e-5 "
           "rad, 7.1 % less)."),
    planar("interior-aramid-5kg-wide-E-higher", "aramid", 5.0, WORN, 1e-10, (-0.3, -0.15, 0.0),
           "As interior-aramid-5kg-wide-E, 5 cm higher (z = -0.15 m). The highest dz lies on a "
           "face of the box: 5.393e-6 m at E_4 = 0.558 E, E_3 = 0.3 E (the best vertex 5.252e-6 "
           "m, 2.6 % less)."),
    planar("interior-aramid-3kg-wide-E", "aramid", 3.0, WORN, 1e-10, (-0.3, -0.25, 0.0),
           "As interior-aramid-5kg-wide-E with 3 kg, 5 cm lower (z = -0.25 m). The highest dz "
           "lies on a face of the box: 2.833e-6 m at E_4 = 0.462 E, E_3 = 0.3 E (the best vertex "
           "2.792e-6 m, 1.4 % less); 19 tubes prove the branch."),
]
for case in interior_cases:
    with open(f"data/cases/{case['name']}.json", "w") as f:
        json.dump(case, f, indent=1)
        f.write("\n")
interior = {"name": "interior",
            "description": "Cases whose worst pose error lies off the vertices of the box: the "
                           "vertex enumeration is judged local there.",
            "cases": [f"../cases/{case['name']}.json" for case in interior_cases]}

for suite in (paper, workspace, spatial, sources, regions, interior):
    with open(f"data/suites/{suite['name']}.json", "w") as f:
        json.dump(suite, f, indent=1)
        f.write("\n")
