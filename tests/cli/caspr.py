"""cdprbound import-caspr end to end: CoGiRo written in CASPR's format gives the geometry of
data/robots/cogiro8.json (and the same inverse kinematics); a PLANAR_XZ model gives the planar
robot of model.md section 5; malformed XML, several links, a joint that is not free, a cable
with a third attachment and missing cable data are refused with one line naming the file and
the element, and nothing is written."""
import json
import os

from common import DATA, check, finish, load, run, temporary_directory

COGIRO = os.path.join(DATA, "caspr", "CoGiRo")
BODIES = os.path.join(COGIRO, "CoGiRo_bodies.xml")
CABLES = os.path.join(COGIRO, "CoGiRo_cables.xml")
CABLE_DATA = ["--diameter", "0.004", "--linear-density", "0.0095", "--E", "6e10"]


def imported(bodies, cables, *extra):
    return run("import-caspr", "--bodies", bodies, "--cables", cables, *CABLE_DATA, *extra)


def refused(what, code, err, *words):
    lines = err.strip().splitlines()
    check(code == 2 and len(lines) == 1 and all(w in lines[0] for w in words),
          f"{what}: exit 2, one line naming {', '.join(words)} ({err.strip()[:160]})")


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def planar_models(directory, links=1, joint="PLANAR_XZ", third=False):
    """model.md section 5's robot in CASPR's format (y = 0 everywhere)."""
    robot = load("robots/planar4.json")
    link = """  <link_rigid num="{n}" name="square">
    <joint type="{joint}"/>
    <physical><mass>1.0</mass><com_location>0 0 0</com_location></physical>
    <parent><num>{p}</num><location>0 0 0</location></parent>
  </link_rigid>
"""
    bodies = "<links>\n" + "".join(link.format(n=k + 1, p=k, joint=joint)
                                   for k in range(links)) + "</links>\n"
    cables = '<cables default_cable_set="four">\n <cable_set id="four">\n'
    for i, (a, b) in enumerate(zip(robot["winches"], robot["platform"]["attachments"])):
        extra = "<attachment><link>1</link><location>0 0 0</location></attachment>" \
            if third and i == 2 else ""
        cables += f"""  <cable_ideal name="c{i + 1}" attachment_reference="com">
   <attachments>
    <attachment><link>0</link><location>{a[0]} 0 {a[1]}</location></attachment>
    <attachment><link>1</link><location>{b[0]} 0 {b[1]}</location></attachment>{extra}
   </attachments>
  </cable_ideal>
"""
    cables += " </cable_set>\n</cables>\n"
    return (write(directory, "square_bodies.xml", bodies),
            write(directory, "square_cables.xml", cables))


def main():
    reference = load("robots/cogiro8.json")
    code, out, err = imported(BODIES, CABLES)
    check(code == 0, f"CoGiRo imports ({err.strip()[:160]})")
    robot = json.loads(out)
    check(robot["kind"] == "spatial" and robot["name"] == "CoGiRo", "spatial, named after the link")
    for key in ("winches",):
        check(robot[key] == reference[key], "the winches are cogiro8.json's")
    for key in ("attachments", "center_of_mass", "mass"):
        check(robot["platform"][key] == reference["platform"][key],
              f"platform.{key} is cogiro8.json's")
    check(robot["cables"] == reference["cables"],
          f"cable data from the flags and tension limits [100, 5000] ({robot['cables']})")

    with temporary_directory() as d:
        # The imported robot answers as cogiro8.json does: the same inverse kinematics.
        target = os.path.join(d, "CoGiRo.json")
        code, out, err = imported(BODIES, CABLES, "--out", target)
        check(code == 0 and os.path.exists(target), "--out writes the robot file")
        case = load("cases/cogiro8-dyneema-E.json")
        for name, robot_file in (("imported", target),
                                 ("original", os.path.abspath(os.path.join(DATA, "robots", "cogiro8.json")))):
            case["robot"] = robot_file
            write(d, name + ".json", json.dumps(case))
        code_a, ik_a, _ = run("ik", "--case", os.path.join(d, "imported.json"), "--json")
        code_b, ik_b, _ = run("ik", "--case", os.path.join(d, "original.json"), "--json")
        a, b = json.loads(ik_a), json.loads(ik_b)
        check(code_a == 0 and code_b == 0 and a["L0"] == b["L0"] and a["forces"] == b["forces"],
              "ik on the imported robot equals ik on cogiro8.json")

        # A planar model in the x-z plane, attachments given from the centre of mass.
        bodies, cables = planar_models(d)
        code, out, err = imported(bodies, cables)
        planar = json.loads(out) if code == 0 else {}
        square = load("robots/planar4.json")
        check(code == 0 and planar["kind"] == "planar" and planar["winches"] == square["winches"]
              and planar["platform"]["attachments"] == square["platform"]["attachments"],
              f"PLANAR_XZ gives the planar robot of model.md section 5 ({err.strip()[:120]})")
        check("tension_limits" not in planar.get("cables", {}),
              "no tension limits when CASPR gives none")

        # Refusals: one line, exit 2, the file and the element named; --out not written.
        blocked = os.path.join(d, "never.json")
        bad = write(d, "bad_bodies.xml", "<links><link_rigid num='1'>")
        code, out, err = imported(bad, cables, "--out", blocked)
        refused("malformed XML", code, err, "bad_bodies.xml", "XML")
        bodies2, cables2 = planar_models(os.path.join(d), links=2)
        code, out, err = imported(bodies2, cables2, "--out", blocked)
        refused("two links", code, err, "square_bodies.xml", "2 links")
        bodies_r, _ = planar_models(d, joint="R_Y")
        code, out, err = imported(bodies_r, cables, "--out", blocked)
        refused("a revolute joint", code, err, "square_bodies.xml", "joint", "R_Y")
        bodies, cables3 = planar_models(d, third=True)
        code, out, err = imported(bodies, cables3, "--out", blocked)
        refused("a cable with three attachments", code, err, "square_cables.xml",
                "cable_ideal[3]", "two attachments")
        code, out, err = imported(BODIES, CABLES, "--cable-set", "other", "--out", blocked)
        refused("an unknown cable set", code, err, "CoGiRo_cables.xml", "other", "original")
        code, out, err = run("import-caspr", "--bodies", BODIES, "--cables", CABLES,
                             "--diameter", "0.004", "--linear-density", "0.0095", "--E", "1",
                             "--out", blocked)
        refused("a Young modulus out of range", code, err, "--E")
        code, out, err = run("import-caspr", "--bodies", BODIES, "--cables", CABLES,
                             "--out", blocked)
        refused("cable data missing", code, err, "--diameter")
        check(not os.path.exists(blocked), "nothing written by a refused import")
    finish()


main()
