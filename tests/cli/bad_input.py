"""Every kind of bad input is refused with exit status 2, one line on stderr naming the file
(or option) and the field, and nothing on stdout."""
import copy
import os

from common import DATA, check, finish, load, run, temporary_directory, write_case

nitrile = load("cases/paper-nitrile-1kg.json")
robot = load("robots/planar4.json")


def variant(change):
    case = copy.deepcopy(nitrile)
    change(case)
    return case


def without(key):
    return variant(lambda c: c.pop(key))


def expect_refused(what, args, *fragments):
    code, out, err = run(*args)
    lines = err.strip().splitlines()
    ok = code == 2 and out == "" and len(lines) == 1 and all(f in err for f in fragments)
    check(ok, f"{what}: exit {code}, stderr {err.strip()!r}")


with temporary_directory() as tmp:
    cases = {
        "missing field": (without("pose"), ['"pose"', "missing"]),
        "wrong type": (variant(lambda c: c.update(platform_mass="heavy")),
                       ['"platform_mass"', "expected a number"]),
        "unknown key": (variant(lambda c: c.update(colour="red")), ['"colour"', "unknown key"]),
        "negative length": (variant(lambda c: (c.pop("ik_closure"), c.update(L0=[1.4, -1.4, 1.15, 1.15]))),
                            ['"L0[1]"', "positive"]),
        "negative diameter": (variant(lambda c: c["cables"].update(diameter=-0.006)),
                              ['"cables.diameter"', "positive"]),
        "inverted range": (variant(lambda c: c.update(uncertainty={"E": {"relative": [0.0, -0.2]}})),
                           ['"uncertainty.E.relative"', "inverted"]),
        "closure count": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "Fz": -20}, {"cable": 2, "Fz": -20}])),
                          ['"ik_closure"', "needs 1 entries, found 2"]),
        "closure cable out of range": (variant(lambda c: c.update(ik_closure=[{"cable": 5, "Fz": -20}])),
                                       ['"ik_closure[0].cable"', "between 1 and 4"]),
        "unknown closure quantity": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "Fy": -20}])),
                                     ['"ik_closure[0].Fy"', "unknown closure quantity"]),
        "per-cable list of wrong length": (variant(lambda c: c["cables"].update(E=[5e6, 5e6])),
                                           ['"cables.E"', "expected 4 entries"]),
        "unknown pose coordinate": (variant(lambda c: c["pose"].update(y=0.0)),
                                    ['"pose.y"', "unknown pose coordinate"]),
        "L0 bound not positive": (variant(lambda c: c.update(uncertainty={"L0": {"plus_minus": 2.0}})),
                                  ['"uncertainty.L0"', "not positive"]),
        "a wrench range per component": (variant(lambda c: c.update(uncertainty={"external_wrench": {"range": [[-1, 1], [-1, 1]]}})),
                                         ['"uncertainty.external_wrench.range"', "expected 3 entries"]),
        "a negative mass": (variant(lambda c: c.update(uncertainty={"platform_mass": {"range": [-0.5, 1.0]}})),
                            ['"uncertainty.platform_mass.range"', "mass bounds must not be negative"]),
        "a mass relative below -1": (variant(lambda c: c.update(uncertainty={"platform_mass": {"relative": [-1.5, 0.0]}})),
                                     ['"uncertainty.platform_mass.relative"', "-1 or above"]),
        "a negative tension limit": (variant(lambda c: c["cables"].update(tension_limits=[-1, 100])),
                                     ['"cables.tension_limits"', "must not be negative"]),
        "inverted tension limits": (variant(lambda c: c["cables"].update(tension_limits=[100, 1])),
                                    ['"cables.tension_limits"', "inverted"]),
        "tension limits per cable, too few": (variant(lambda c: c["cables"].update(tension_limits=[[0, 1], [0, 1]])),
                                              ['"cables.tension_limits"', "expected 4 entries"]),
        "a region of another kind": (variant(lambda c: c.update(region={"E": {"relative": [-0.2, 0.0]}})),
                                     ['"region.E"', "unknown key"]),
        "a region list of wrong length": (variant(lambda c: c.update(region={"L0": [{"plus_minus": 0.01}]})),
                                          ['"region.L0"', "expected 4 entries"]),
        "a region length not positive": (variant(lambda c: c.update(region={"L0": {"offset": [-2.0, 0.0]}})),
                                         ['"region.L0"', "not positive"]),
        "an inverted region": (variant(lambda c: c.update(region={"L0": {"offset": [0.1, 0.0]}})),
                               ['"region.L0.offset"', "inverted"]),
        "an inverted closure range": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "Fz": [-14.0, -20.0]}])),
                                      ['"ik_closure[0].Fz"', "inverted"]),
        "a tension range not positive": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "tension_B": [-1.0, 20.0]}])),
                                         ['"ik_closure[0].tension_B"', "lower bound must be positive"]),
        "a closure range the family does not span": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "Fz": [-20.0, -2.0]}])),
                                                     ['"ik_closure[0].Fz"', "the IK family does not span the range"]),
        "a closure range with a region": (variant(lambda c: c.update(ik_closure=[{"cable": 1, "Fz": [-20.0, -19.0]}],
                                                                     region={"L0": {"plus_minus": 0.01}})),
                                          ['"region"', "give one"]),
        "an inverted wrench range": (variant(lambda c: c.update(uncertainty={"external_wrench": {"range": [[1, -1], [0, 0], [0, 0]]}})),
                                     ['"uncertainty.external_wrench.range[0]"', "inverted"]),
    }
    for name, (case, fragments) in cases.items():
        path = write_case(tmp, name.replace(" ", "-"), case)
        for command in ("ik", "extrema"):
            expect_refused(f"{command}, {name}", [command, "--case", path],
                           os.path.basename(path), *fragments)

    # --at for a load: the mass not negative, one wrench value per component.
    nominal = os.path.join(DATA, "cases", "paper-nitrile-1kg.json")
    expect_refused("dk --at a negative mass", ["dk", "--case", nominal, "--at", "platform_mass=-1"],
                   "--at", "platform_mass", "not a non-negative number")
    expect_refused("dk --at two closure values for one entry", ["dk", "--case", nominal, "--at", "ik_closure=-18,-17"],
                   "--at", "ik_closure", "needs 1 value (one per closure entry), found 2")
    expect_refused("dk --at a wrench of 2 components", ["dk", "--case", nominal, "--at", "external_wrench=1,2"],
                   "--at", "external_wrench", "needs 3 values (one per wrench component), found 2")

    # NaN is not JSON: the parser refuses it, naming the file and where.
    nan_path = os.path.join(tmp, "nan.json")
    with open(nan_path, "w") as f:
        f.write(open(write_case(tmp, "nan-source", nitrile)).read().replace('"alpha": 1e-05', '"alpha": NaN'))
    expect_refused("NaN", ["ik", "--case", nan_path], "nan.json", "invalid JSON")

    # Errors in the robot file name the robot file.
    bad_robot = copy.deepcopy(robot)
    bad_robot["cables"]["linear_density"] = -1
    path = write_case(tmp, "bad-robot", nitrile, robot=bad_robot)
    expect_refused("robot: negative density", ["ik", "--case", path], "bad-robot-robot.json",
                   '"cables.linear_density"', "must not be negative")
    bad_robot = copy.deepcopy(robot)
    bad_robot["platform"]["attachments"].pop()
    path = write_case(tmp, "short-robot", nitrile, robot=bad_robot)
    expect_refused("robot: attachment count", ["ik", "--case", path], "short-robot-robot.json",
                   '"platform.attachments"', "expected 4 entries")
    bad_robot = copy.deepcopy(robot)
    bad_robot["kind"] = "flat"
    path = write_case(tmp, "kind-robot", nitrile, robot=bad_robot)
    expect_refused("robot: kind", ["ik", "--case", path], '"kind"', "planar")

    missing = os.path.join(tmp, "does-not-exist.json")
    expect_refused("missing case file", ["ik", "--case", missing], "does-not-exist.json", "cannot open")
    case_path = os.path.join(os.path.dirname(__file__), "..", "..", "data", "cases", "paper-nitrile-1kg.json")
    expect_refused("--at count", ["dk", "--case", case_path, "--at", "E=4e6,5e6"], "--at", "needs 4 values")
    expect_refused("--at value", ["dk", "--case", case_path, "--at", "E=4e6,x,5e6,5e6"], "--at", "not a positive number")
    expect_refused("--at kind", ["dk", "--case", case_path, "--at", "G=1,2,3,4"], "--at", "expected E=")
    expect_refused("unknown backend", ["extrema", "--case", case_path, "--backend", "nope"], "--backend", "nope")
    expect_refused("cable: negative x", ["cable", "--x", "-1", "--z", "0", "--L0", "1", "--EA", "1e3", "--w", "1"], "--x", "positive")
    expect_refused("cable: not a number", ["cable", "--x", "one", "--z", "0", "--L0", "1", "--EA", "1e3", "--w", "1"], "--x")
    expect_refused("unknown option", ["ik", "--case", case_path, "--colour"], "--colour")
    expect_refused("no command", [], "subcommand")

# certify's options.
aramid = os.path.join(DATA, "cases", "paper-aramid-1kg.json")
expect_refused("certify, unknown quantity", ["certify", "--case", aramid, "--quantities", "pose,speed"],
               "--quantities", "speed")
expect_refused("certify, negative alpha", ["certify", "--case", aramid, "--alpha", "-1"], "--alpha", "positive")
expect_refused("certify, zero time limit", ["certify", "--case", aramid, "--time-limit", "0"], "--time-limit")

expect_refused("unknown option", ["extrema", "--case", aramid, "--backend", "nlopt-lbfgs", "--opt", "colour=1"],
               "--opt", "colour")
expect_refused("option of a backend that takes none", ["extrema", "--case", aramid, "--opt", "xtol_rel=1e-8"],
               "--opt", "takes none")
expect_refused("option value", ["extrema", "--case", aramid, "--backend", "nlopt-mma", "--opt", "xtol_rel=small"],
               "--opt", "number")
expect_refused("option choice", ["extrema", "--case", aramid, "--backend", "ipopt", "--opt", "hessian=bogus"],
               "--opt", "one of exact, limited-memory")
expect_refused("start rule", ["compare", "--case", aramid, "--start", "random:0"], "--start", "random:N")
expect_refused("compare, unknown backend", ["compare", "--case", aramid, "--backends", "vertex,nope"],
               "--backend", "nope")

# bench: a suite that cannot be read, or whose inline case is wrong, is refused before anything runs.
with temporary_directory() as tmp:
    bad_suite = os.path.join(tmp, "suite.json")
    with open(bad_suite, "w") as f:
        f.write('{"cases": [{"robot": "nope.json"}]}')
    expect_refused("bench, inline case without its robot", ["bench", "--suite", bad_suite, "--out", tmp],
                   "suite.json", "cases[0].robot", "no robot file")
    with open(bad_suite, "w") as f:
        f.write('{"cases": []}')
    expect_refused("bench, empty suite", ["bench", "--suite", bad_suite, "--out", tmp], '"cases"', "at least 1")
    expect_refused("bench, no suite file", ["bench", "--suite", os.path.join(tmp, "none.json"), "--out", tmp],
                   "none.json", "cannot open")

finish()
