"""The Python module against model.md's verified numbers and against the command line.

Run by ctest (tests/CMakeLists.txt) with PYTHONPATH=build/python and CDPRBOUND (the command line)
and CDPR_DATA (data/) in the environment.
"""
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

import cdprbound as cb

DATA = pathlib.Path(os.environ["CDPR_DATA"]).resolve()
BINARY = os.environ["CDPRBOUND"]
NITRILE = DATA / "cases" / "paper-nitrile-1kg.json"

# model.md section 5: E in [0.8 E, E], nitrile, 1 kg (Table I).
TABLE_I = {
    "x": (-0.0303122, 0.0303122),
    "z": (-0.0284936, 0.0181821),
    "theta": (-0.0710396, 0.0710396),
}


def command_line(*args):
    done = subprocess.run([BINARY, *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


@pytest.fixture(scope="module")
def nitrile():
    return cb.Case.load(NITRILE)


def test_ik_gives_the_verified_lengths_and_forces(nitrile):
    ik = nitrile.ik()
    assert isinstance(ik["L0"], np.ndarray)
    np.testing.assert_allclose(ik["L0"], [1.393880437, 1.393880437, 1.152156067, 1.152156067],
                               atol=1e-9)
    assert ik["forces"].shape == (4, 2)
    np.testing.assert_allclose(ik["forces"][:, 0], [11.11711595, 11.11711595, 9.870404926,
                                                    9.870404926], atol=1e-8)
    np.testing.assert_allclose(ik["forces"][2:, 1], [15.095, 15.095], atol=1e-9)


def test_certify_encloses_table_i(nitrile):
    doc = nitrile.certify(alpha=1e-5, quantities=["pose"])
    for q, (lo, hi) in TABLE_I.items():
        for sense, value in (("min", lo), ("max", hi)):
            e = doc["extrema"][q][sense]
            assert e["certified"], e
            assert e["upper"] - e["lower"] <= 1e-5
            assert e["lower"] - 5e-8 <= value <= e["upper"] + 5e-8


def test_certify_equals_the_command_line(nitrile):
    ours = nitrile.certify(alpha=1e-5)
    theirs = command_line("certify", "--case", str(NITRILE), "--alpha", "1e-5")
    for q in TABLE_I:
        for sense in ("min", "max"):
            for key in ("lower", "upper", "value", "certified"):
                assert ours["extrema"][q][sense][key] == theirs["extrema"][q][sense][key]


def test_dk_equals_the_command_line_and_takes_numpy(nitrile):
    E = np.array([4e6, 5e6, 4.5e6, 5e6])
    ours = nitrile.dk(E=E)
    theirs = command_line("dk", "--case", str(NITRILE), "--at", "E=4e6,5e6,4.5e6,5e6")
    for k in ("x", "z", "theta"):
        assert ours["pose"][k] == theirs["pose"][k]
        assert ours["pose_error"][k] == theirs["pose_error"][k]
    np.testing.assert_array_equal(ours["forces"], np.array(theirs["forces"]))
    # At a vertex of the box, dk is the vertex enumeration's extremum (Table I, min dx).
    vertex = nitrile.dk(E=[5e6, 4e6, 4e6, 5e6])
    assert vertex["pose_error"]["x"] == pytest.approx(-0.0303122, abs=5e-8)


def test_extrema_and_compare(nitrile):
    doc = nitrile.extrema(backend="vertex")
    assert doc["extrema"]["theta"]["max"]["value"] == pytest.approx(0.0710396, abs=5e-8)
    comparison = nitrile.compare(backends=["nlopt-slsqp"], time_limit=10)
    rows = comparison["results"]
    assert {r["backend"] for r in rows} == {"nlopt-slsqp"} and len(rows) == 6
    for r in rows:
        assert r["status"] in ("global", "local", "infeasible", "failed")
        certified = comparison["certified"][r["coordinate"]][r["sense"]]
        if r["status"] == "global":
            assert abs(r["value"] - certified["value"]) <= 1e-5


def test_from_dict_equals_the_file(nitrile):
    with open(NITRILE) as f:
        document = json.load(f)
    case = cb.Case.from_dict(document, directory=NITRILE.parent)
    np.testing.assert_array_equal(case.ik()["L0"], nitrile.ik()["L0"])


def test_bad_input_raises_value_error_with_the_command_line_message(tmp_path):
    broken = tmp_path / "broken.json"
    broken.write_text('{"robot": "nowhere.json", "pose": {"x": 0, "z": 0}}')
    with pytest.raises(ValueError) as raised:
        cb.Case.load(broken)
    done = subprocess.run([BINARY, "ik", "--case", str(broken)], capture_output=True, text=True)
    assert done.returncode == 2
    assert done.stderr.strip() == "cdprbound: error: " + str(raised.value)
    assert "robot" in str(raised.value)


def test_bad_options_raise_value_error(nitrile):
    with pytest.raises(ValueError, match="alpha"):
        nitrile.certify(alpha=-1)
    with pytest.raises(ValueError, match="unknown backend"):
        nitrile.extrema(backend="no-such-backend")
    with pytest.raises(ValueError, match="unknown key"):
        nitrile.certify(alhpa=1e-5)
    with pytest.raises(ValueError, match="E"):
        nitrile.dk(E=[1, 2])
    with pytest.raises(TypeError):
        nitrile.dk(E=object())


def test_a_failed_computation_raises_runtime_error(tmp_path):
    # A pose outside the robot's frame: the inverse kinematics has no solution with Fx > 0.
    with open(NITRILE) as f:
        document = json.load(f)
    document["pose"] = {"x": 5.0, "z": -0.2, "theta": 0.0}
    with pytest.raises(RuntimeError, match="cables only pull") as raised:
        cb.Case.from_dict(document, directory=NITRILE.parent)
    document["robot"] = str(NITRILE.parent / document["robot"])
    outside = tmp_path / "outside.json"
    outside.write_text(json.dumps(document))
    done = subprocess.run([BINARY, "ik", "--case", str(outside)], capture_output=True, text=True)
    assert done.returncode == 1
    assert done.stdout.strip() == "ik failed: " + str(raised.value)


def test_backends_lists_the_registry():
    names = {b["name"]: b for b in cb.backends()}
    assert names["certified"]["certified"] and names["certified"]["available"]
    assert names["vertex"]["available"]


def test_bench_writes_its_files_and_returns_the_results(tmp_path):
    suite = tmp_path / "one.json"
    suite.write_text(json.dumps({"name": "one", "cases": [str(NITRILE)]}))
    results = cb.bench(suite, backends=["nlopt-slsqp"], out=tmp_path / "out")
    assert results["suite"] == "one" and results["backends"] == ["nlopt-slsqp"]
    assert [c["case"] for c in results["cases"]] == ["paper-nitrile-1kg"]
    for name in ("results.json", "results.csv", "report.md", "profile.svg", "gaps.svg"):
        assert (tmp_path / "out" / name).exists()
    with pytest.raises(ValueError, match="backend"):
        cb.bench(suite, backends=["nlopt-slsqp", "nlopt-slsqp"], out=tmp_path / "out2")
