"""Problem.load / from_dict / to_dict / save and generate(): the project's own
JSON reader and writer, the CLI's messages."""

import json

import pytest

import teamtask
from conftest import cli_error


def test_generate_is_the_cli_instance(cli, tmp_path):
    out = tmp_path / "cli.json"
    assert cli("generate", "--family", "clustered", "--agents", 4, "--tasks", 11, "--seed", 9,
               "--network", "ring", "--max-bundle", 3, "--out", out).returncode == 0
    p = teamtask.generate(family="clustered", agents=4, tasks=11, seed=9, network="ring", max_bundle=3)
    assert p.to_json() == out.read_text()
    assert (p.name, p.num_agents, p.num_tasks, p.max_bundle) == ("clustered-a4-t11-s9", 4, 11, 3)


def test_load_to_dict_from_dict_round_trip(cli, tmp_path):
    file = tmp_path / "inst.json"
    cli("generate", "--family", "heterogeneous", "--agents", 3, "--tasks", 8, "--score", "mixed", "--out", file)
    p = teamtask.Problem.load(file)
    assert p.origin == str(file)
    assert p.to_json() == file.read_text()  # the writer's fixed key order, every double bit for bit
    d = p.to_dict()
    assert d["format"] == "teamtask-instance/1"
    q = teamtask.Problem.from_dict(d)
    assert q.to_json() == p.to_json()
    assert q.to_dict() == d
    saved = tmp_path / "saved.json"
    q.save(saved)
    assert saved.read_text() == file.read_text()


def test_extension_keys_survive_the_round_trip():
    d = teamtask.generate(agents=2, tasks=3).to_dict()
    d["x-note"] = {"by": "pytest", "n": [1, 2]}
    assert teamtask.Problem.from_dict(d).to_dict()["x-note"] == {"by": "pytest", "n": [1, 2]}


def bad_instance(tmp_path):
    d = teamtask.generate(agents=2, tasks=3).to_dict()
    d["tasks"][2]["end"] = "late"
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(d, indent=2))
    return d, file


def test_bad_file_message_is_the_cli_message(cli, tmp_path):
    d, file = bad_instance(tmp_path)
    expected = cli_error(cli("solve", file, "--method", "sga"))
    assert "bad.json" in expected and "tasks[2].end" in expected
    with pytest.raises(teamtask.InputError) as caught:
        teamtask.Problem.load(file)
    assert str(caught.value) == expected
    # from_dict reads with the same reader: only the origin differs.
    with pytest.raises(teamtask.InputError) as caught:
        teamtask.Problem.from_dict(d, origin=str(file))
    assert str(caught.value) == expected
    assert isinstance(caught.value, ValueError) and isinstance(caught.value, teamtask.Error)


def test_missing_file_and_syntax_errors(cli, tmp_path):
    missing = tmp_path / "none.json"
    with pytest.raises(teamtask.InputError) as caught:
        teamtask.Problem.load(missing)
    assert str(caught.value) == cli_error(cli("solve", missing, "--method", "sga"))
    broken = tmp_path / "broken.json"
    broken.write_text('{"format": "teamtask-instance/1",')
    with pytest.raises(teamtask.InputError) as caught:
        teamtask.Problem.load(broken)
    assert str(caught.value) == cli_error(cli("solve", broken, "--method", "sga"))
    with pytest.raises(teamtask.InputError, match="<dict>"):
        teamtask.Problem.from_dict({"format": "teamtask-instance/1", "name": float("nan")})


def test_generate_moving_is_the_cli_instance(cli, tmp_path):
    file = tmp_path / "m.json"
    assert cli("generate", "--agents", 3, "--tasks", 8, "--moving", 0.5, "--target-speed", "1:4",
               "--out", file).returncode == 0
    p = teamtask.generate(agents=3, tasks=8, moving=0.5, target_speed="1:4")
    assert p.to_json() == file.read_text()
    assert sum(1 for t in p.to_dict()["tasks"] if "vx" in t) == 4


def test_generate_errors_are_the_cli_messages(cli, tmp_path):
    cases = [
        ({"family": "nope"}, ["--family", "nope"]),
        ({"network": "mesh"}, ["--network", "mesh"]),
        ({"score": "cubic"}, ["--score", "cubic"]),
        ({"fuel_model": "diesel"}, ["--fuel-model", "diesel"]),
        ({"moving": 1.5}, ["--moving", "1.5"]),
        ({"moving": 0.5, "target_speed": "9:2"}, ["--moving", "0.5", "--target-speed", "9:2"]),
        ({"moving": 0.5, "distance_round": "floor"}, ["--moving", "0.5", "--distance-round", "floor"]),
    ]
    for kwargs, flags in cases:
        expected = cli_error(cli("generate", "--agents", 2, "--tasks", 3, *flags, "--out", tmp_path / "x.json"))
        with pytest.raises(teamtask.InputError) as caught:
            teamtask.generate(agents=2, tasks=3, **kwargs)
        assert str(caught.value) == expected
    with pytest.raises(teamtask.InputError, match="unknown parameter 'colour'"):
        teamtask.generate(colour="red")
