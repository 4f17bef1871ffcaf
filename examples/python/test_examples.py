"""The examples of this folder, and the Python module's promises, under pytest.

ctest runs this file with PYTHONPATH=<build>/python and ASCAT_BINARY set to
the ascat binary of the same build (docs/python.md).
"""

import json
import os
import shutil
import signal
import subprocess
import textwrap
import threading

import pytest

import ascat
import nearest_line
import periodic_rule
import sweep

HERE = os.path.dirname(os.path.abspath(__file__))
BINARY = os.environ.get("ASCAT_BINARY", "ascat")
U = "1,0;-1/2,1;-1/2,-1"
SAME = ("verdict", "states", "transitions", "complete", "expanded", "actions", "end_components")


def same_game(a, b):
    return {k: a[k] for k in SAME} == {k: b[k] for k in SAME}


def test_a_blind_python_rule_searches_the_game_of_its_built_in_twin():
    options = dict(robots=3, max_states=3000, symmetry="none", quiet=True)
    python = ascat.search(algorithm=periodic_rule.PeriodicU, param={"u": U}, **options)
    built_in = ascat.search(algorithm="alg1", u="periodic:" + U, **options)
    assert same_game(python, built_in), (python, built_in)
    assert python["states"] == 3000


def test_a_vision_rule_on_the_line_searches_the_game_of_its_built_in_twin():
    options = dict(dimension=1, robots=3, max_states=4000, quiet=True)
    for f in ["1/3", "1/2"]:
        python = ascat.search(algorithm=nearest_line.NearestLine, param={"fraction": f}, **options)
        built_in = ascat.search(algorithm="nearest", fraction=f, **options)
        assert same_game(python, built_in), (f, python, built_in)


def test_the_sweep_prints_one_row_per_fraction():
    rows = sweep.sweep(max_states=500, fractions=["1/4", "1/2"])
    assert [r[0] for r in rows] == ["1/4", "1/2"]
    text = sweep.table(rows)
    assert text.count("\n") == 3 and "| 1/4 |" in text
    for _, verdict, states, _ in rows:
        assert verdict in ("counterexample", "none-complete", "none-incomplete") and 0 < states <= 500


def test_the_command_line_runs_the_same_file(tmp_path):
    rule = "python:%s:NearestLine" % os.path.join(HERE, "nearest_line.py")
    args = [BINARY, "search", "--algorithm", rule, "--param", "fraction=1/2", "--dimension", "1",
            "--robots", "3", "--max-states", "2000", "--quiet", "--json"]
    cli = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    module = ascat.search(algorithm=rule, param={"fraction": "1/2"}, dimension=1, robots=3,
                          max_states=2000, quiet=True)
    assert same_game(cli, module)


STAY = '''
from fractions import Fraction
class Stay:
    """never moves"""
    dimension = 2
    vision = False
    multiplicity = True
    def distribution(self, view):
        return [(Fraction(1), (0, 0))]
'''


def write(folder, name, text):
    path = os.path.join(str(folder), name)
    with open(path, "w") as f:
        f.write(textwrap.dedent(text))
    return path


def test_a_certificate_of_a_python_rule_verifies_and_names_its_file(tmp_path):
    rule = write(tmp_path, "stay.py", STAY)
    witness = str(tmp_path / "w.json")
    r = ascat.search(algorithm="python:%s:Stay" % rule, robots=2, witness=witness, quiet=True)
    assert r["verdict"] == "counterexample"
    doc = json.load(open(witness))
    assert doc["algorithm"]["name"] == "python:%s:Stay" % rule
    assert len(doc["algorithm"]["params"]["file-sha256"]) == 64
    assert ascat.verify(witness)["valid"] is True
    cli = subprocess.run([BINARY, "verify", witness], capture_output=True, text=True)
    assert cli.returncode == 0 and cli.stdout.startswith("VALID"), cli
    # A changed file is reported, not accepted.
    with open(rule, "a") as f:
        f.write("# changed\n")
    with pytest.raises(ascat.InputError, match="has changed"):
        ascat.verify(witness)
    cli = subprocess.run([BINARY, "verify", witness], capture_output=True, text=True)
    assert cli.returncode == 2 and "has changed" in cli.stderr and cli.stderr.count("\n") == 1, cli


BAD = {
    "raises": ("raise ValueError('no answer for this view')", "ValueError: no answer for this view"),
    "float": ("return [(0.5, (0, 0)), (0.5, (1, 0))]", "is a float"),
    "negative": ("return [(Fraction(3, 2), (0, 0)), (Fraction(-1, 2), (1, 0))]", "is not positive"),
    "sum": ("return [(Fraction(1, 2), (0, 0)), (Fraction(1, 3), (1, 0))]", "sum to 5/6, not 1"),
    "dimension": ("return [(Fraction(1), (0, 0, 0))]", "has 3 coordinates, not 2"),
    "timeout": ("while True: pass", "took more than 0.2 s"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_a_bad_rule_stops_the_search_with_the_view_and_the_cause(tmp_path, case):
    body, message = BAD[case]
    rule = write(tmp_path, "bad.py", '''
        from fractions import Fraction
        class Bad:
            dimension = 2
            vision = False
            multiplicity = True
            def distribution(self, view):
                if not view.others_here:
                    return [(Fraction(1), (0, 0))]
                %s
        ''' % body)
    name = "python:%s:Bad" % rule
    witness = tmp_path / "w.json"
    with pytest.raises(ascat.RuleError, match="on view") as e:
        ascat.search(algorithm=name, robots=2, rule_timeout="0.2", witness=str(witness), quiet=True)
    assert message in str(e.value)
    assert e.value.result["stop"] == "algorithm-failed" and e.value.result["states"] >= 1
    cli = subprocess.run([BINARY, "search", "--algorithm", name, "--robots", "2", "--rule-timeout", "0.2",
                          "--witness", str(witness), "--quiet"], capture_output=True, text=True)
    assert cli.returncode == 2, cli
    assert cli.stderr.count("\n") == 1 and message in cli.stderr and "others here: yes" in cli.stderr, cli
    assert "stopped: algorithm-failed" in cli.stdout, cli.stdout
    assert not witness.exists()


def test_ctrl_c_stops_a_search_cleanly_with_its_partial_report():
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(ascat.Interrupted) as e:
            ascat.search(algorithm="alg1", u="circle", robots=4, max_states=10 ** 8, quiet=True)
    finally:
        timer.cancel()
    assert e.value.result["stop"] == "interrupted"
    assert e.value.result["states"] > 0


def test_the_options_are_those_of_the_command_line():
    with pytest.raises(ascat.InputError, match="frobnicate"):
        ascat.search(frobnicate=1)
    with pytest.raises(ascat.InputError, match="float"):
        ascat.search(min_move=0.5)
    names = [a["name"] for a in ascat.algorithms()["algorithms"]]
    assert names[:2] == ["alg1", "alg2"]
    assert {"python", "plugin"} <= {s["prefix"] for s in ascat.algorithms()["sources"]}
    r = ascat.simulate(algorithm=periodic_rule.PeriodicU, param={"u": U}, robots=3, seed=7, quiet=True)
    assert isinstance(r, dict) and r


def test_a_rule_class_must_live_in_a_file():
    class Inline:
        dimension = 2

    with pytest.raises(ascat.InputError, match="nested|not defined in a file"):
        ascat.search(algorithm=Inline)
