"""run_campaign() and read_results(): the CLI's campaign, typed columns."""

import json

import pandas as pd
import pytest

import teamtask

CONFIG = {
    "format": "teamtask-campaign/1",
    "name": "pytest",
    "instances": [{"family": "uniform", "agents": [3], "tasks": [8], "seeds": [1, 2]}],
    "methods": [{"method": "sga"}, {"method": "cbba"}, {"method": "exact", "options": {"time-limit": 20}}],
}


def strip_runtime(text):
    lines = text.splitlines()
    column = lines[0].split(",").index("runtime_s")
    return [",".join(c for k, c in enumerate(line.split(",")) if k != column) for line in lines]


def test_campaign_equals_the_cli_campaign_and_reads_typed(cli, tmp_path):
    config_file = tmp_path / "c.json"
    config_file.write_text(json.dumps(CONFIG))
    assert cli("campaign", config_file, "--out", tmp_path / "cli", "--quiet").returncode == 0
    result = teamtask.run_campaign(CONFIG, tmp_path / "py", jobs=2)
    assert result["ok"] and result["failed"] == 0 and result["findings"] == []
    from_file = teamtask.run_campaign(str(config_file), tmp_path / "py-file")
    assert from_file["ok"]
    cli_csv = (tmp_path / "cli" / "results.csv").read_text()
    assert strip_runtime((tmp_path / "py" / "results.csv").read_text()) == strip_runtime(cli_csv)
    assert strip_runtime((tmp_path / "py-file" / "results.csv").read_text()) == strip_runtime(cli_csv)

    df = teamtask.read_results(tmp_path / "py")
    assert len(df) == 6
    assert df.attrs["format"] == json.loads((tmp_path / "py" / "campaign.json").read_text())["format"]
    expected = {"instance": object, "method": object, "status": object, "options": object,
                "agents": "int64", "tasks": "int64", "max_bundle": "int64", "seed": "uint64",
                "objective": "float64", "bound": "float64", "gap": "float64", "runtime_s": "float64",
                "rounds": "Int64", "messages": "Int64", "labels": "Int64", "verified": bool,
                "moving_tasks": "int64"}
    for column, dtype in expected.items():
        assert df[column].dtype == dtype, (column, df[column].dtype)
    assert df.verified.all()
    assert df[df.method == "exact"].rounds.isna().all()          # not applicable: <NA>
    assert df[df.method == "cbba"].rounds.notna().all()
    assert (df[df.method == "exact"].status == "optimal").all()
    assert df.gap.min() >= -1e-6
    assert df.options.eq("").any()                                # empty text stays ""
    # The same rows as pandas reads the file untyped.
    raw = pd.read_csv(tmp_path / "py" / "results.csv")
    assert list(raw.columns) == list(df.columns)
    assert (raw.objective == df.objective).all()


def test_bad_campaign_is_the_cli_message(cli, tmp_path):
    bad = dict(CONFIG, methods=[{"method": "sga", "options": {"colour": "red"}}])
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(bad))
    done = cli("campaign", file, "--out", tmp_path / "cli")
    assert done.returncode == 2
    with pytest.raises(teamtask.InputError) as caught:
        teamtask.run_campaign(str(file), tmp_path / "py")
    assert done.stderr.strip() == "teamtask: error: " + str(caught.value)
    with pytest.raises(teamtask.InputError):
        teamtask.run_campaign("no-such-preset-or-file", tmp_path / "py")


def test_read_results_rejects_a_bad_verified_column(tmp_path):
    (tmp_path / "results.csv").write_text("instance,verified\na,maybe\n")
    with pytest.raises(ValueError, match="verified"):
        teamtask.read_results(tmp_path)
