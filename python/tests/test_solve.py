"""solve() / verify() / methods(): the CLI's solutions, the independent
checker, errors, the GIL and Ctrl-C."""

import json
import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import teamtask
from conftest import cli_error


def without_runtimes(d):
    """A solution dict without what depends on the machine (wall-clock seconds)."""
    d = json.loads(json.dumps(d))
    d["stats"] = {k: v for k, v in d["stats"].items() if not k.endswith("_s")}
    return d


@pytest.fixture
def instance(cli, tmp_path):
    file = tmp_path / "inst.json"
    assert cli("generate", "--family", "uniform", "--agents", 4, "--tasks", 12, "--seed", 3,
               "--out", file).returncode == 0
    return file


@pytest.mark.parametrize("method,flags", [
    ("sga", {}),
    ("cbba", {"max_rounds": 500}),
    ("cnp", {"message_loss": 0.1, "seed": 5}),
    ("exact", {"time_limit": 30}),
])
def test_solve_is_the_cli_solution(cli, instance, method, flags):
    args = []
    for k, v in flags.items():
        args += ["--" + k.replace("_", "-"), v]
    done = cli("solve", instance, "--method", method, *args)
    assert done.returncode == 0, done.stderr
    expected = json.loads(done.stdout)
    s = teamtask.solve(teamtask.Problem.load(instance), method=method, **flags)
    assert without_runtimes(s.to_dict()) == without_runtimes(expected)
    assert s.method == method and s.objective == expected["objective"] and s.status == expected["status"]
    assert s.bound == expected["bound"]
    assert s.paths == {a["id"]: a["path"] for a in expected["agents"]}
    assert s.times == {a["id"]: a["times"] for a in expected["agents"]}
    assert s.stats["rounds"] == expected["stats"]["rounds"]
    assert s.to_dict()["x-teamtask-version"] == teamtask.__version__


def test_verify_accepts_a_solution_and_catches_a_tampered_objective(instance, tmp_path):
    p = teamtask.Problem.load(instance)
    s = teamtask.solve(p, method="cbba")
    report = teamtask.verify(p, s)
    assert report.ok and bool(report) and report.violations == []
    assert report.objective == pytest.approx(s.objective, rel=1e-9)
    d = s.to_dict()
    d["objective"] = d["objective"] + 1.0
    tampered = teamtask.Solution.from_dict(d)
    report = teamtask.verify(p, tampered)
    assert not report.ok
    assert report.violations[0]["kind"] == "objective_mismatch"
    assert report.objective == pytest.approx(s.objective, rel=1e-9)
    # A solution file read back is the same solution.
    file = tmp_path / "sol.json"
    s.save(file)
    assert teamtask.Solution.load(file).to_dict() == s.to_dict()


def test_verify_message_is_the_cli_verdict(cli, instance, tmp_path):
    p = teamtask.Problem.load(instance)
    d = teamtask.solve(p, method="sga").to_dict()
    moved = next(a for a in d["agents"] if a["path"])
    moved["times"][0] = -5.0
    file = tmp_path / "bad-sol.json"
    file.write_text(json.dumps(d))
    done = cli("verify", instance, file)
    assert done.returncode == 1
    report = teamtask.verify(p, teamtask.Solution.load(file))
    assert not report.ok
    v = report.violations[0]
    assert done.stdout.strip() == f"FAIL {file}: {v['kind']}: {v['message']}"


def test_bad_options_and_methods_raise_input_error(instance):
    p = teamtask.Problem.load(instance)
    with pytest.raises(teamtask.InputError, match="nope"):
        teamtask.solve(p, method="nope")
    with pytest.raises(teamtask.InputError, match="time-limit"):
        teamtask.solve(p, method="exact", time_limit=-1)
    with pytest.raises(teamtask.InputError, match="colour"):
        teamtask.solve(p, method="sga", colour="red")


def test_refusal_names_the_file(cli, tmp_path):
    file = tmp_path / "line.json"
    cli("generate", "--agents", 4, "--tasks", 6, "--network", "range:1", "--out", file)
    done = cli("solve", file, "--method", "cbba")  # 1 m range: no agent hears another
    with pytest.raises(teamtask.UnsupportedError) as caught:
        teamtask.solve(teamtask.Problem.load(file), method="cbba")
    assert str(caught.value) == cli_error(done)


def test_methods_lists_the_registry():
    names = [m["name"] for m in teamtask.methods()]
    for name in ["sga", "cbba", "cnp", "exact"]:
        assert name in names
    sga = next(m for m in teamtask.methods() if m["name"] == "sga")
    assert sga["summary"] and all({"name", "kind", "default", "help"} <= set(o) for o in sga["options"])


def long_instance():
    # Exact on 20 agents x 200 tasks, L_t = 6 runs to its time limit (status
    # feasible; 8 x 80 is proved in 0.3 s since the relaxation pricing).
    return teamtask.generate(family="uniform", agents=20, tasks=200, seed=2, max_bundle=6)


def test_solve_releases_the_gil():
    p = long_instance()
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start = time.monotonic()
        s = teamtask.solve(p, method="exact", time_limit=1.5)
        end = time.monotonic()
        assert s.status == "feasible"  # ran to the limit
    finally:
        done.set()
        counter.join()
    during = [t for t in ticks if start < t < end]
    # Holding the GIL for 1.5 s would leave the counter no tick in between.
    assert len(during) > 20, (len(during), end - start)


def test_ctrl_c_raises_keyboard_interrupt(tmp_path):
    script = tmp_path / "long_solve.py"
    script.write_text(textwrap.dedent("""
        import sys, time
        import teamtask
        p = teamtask.generate(family="uniform", agents=20, tasks=200, seed=2, max_bundle=6)
        print("solving", flush=True)
        start = time.monotonic()
        try:
            teamtask.solve(p, method="exact", time_limit=4)
        except KeyboardInterrupt:
            print("interrupted after %.1f s" % (time.monotonic() - start), flush=True)
            sys.exit(0)
        print("not interrupted", flush=True)
        sys.exit(1)
    """))
    proc = subprocess.Popen([sys.executable, str(script)], stdout=subprocess.PIPE, text=True,
                            env=dict(os.environ))
    assert proc.stdout.readline().strip() == "solving"
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=60)
    assert proc.returncode == 0, out
    assert out.startswith("interrupted after"), out
