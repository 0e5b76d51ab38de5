"""read_results(): a campaign's results.csv as a typed pandas DataFrame
(columns: docs/campaign.md, "results.csv")."""

import json
import os

_TEXT = ["instance", "family", "fuel_model", "network", "method", "options", "status",
         "reference_kind", "score", "stats", "reason", "format", "teamtask_version"]
_INTEGER = ["agents", "tasks", "max_bundle", "diameter", "moving_tasks"]
_NULLABLE_INTEGER = ["rounds", "messages", "bytes", "cg_rounds", "labels", "repairs"]
_NUMBER = ["objective", "bound", "reference", "gap", "runtime_s", "lp_bound"]


def _format(folder):
    sidecar = os.path.join(folder, "campaign.json")
    if not os.path.exists(sidecar):
        return "teamtask-results/1"
    with open(sidecar, encoding="utf-8") as f:
        return json.load(f).get("format", "teamtask-results/1")


def read_results(folder):
    """The rows of `folder`/results.csv (or of the CSV file given), typed:
    text columns as str (empty when not applicable), agents/tasks/moving_tasks/... as
    int64, counters (rounds, messages, bytes, cg_rounds, labels, repairs) as
    nullable Int64, seed as UInt64, numbers as float64 (NaN when empty),
    verified as bool. Columns this version does not know stay text.
    `df.attrs["format"]` holds the results format (campaign.json)."""
    import pandas as pd

    folder = os.fspath(folder)
    path = folder if os.path.isfile(folder) else os.path.join(folder, "results.csv")
    df = pd.read_csv(path, dtype=str, keep_default_na=False)
    for c in df.columns:
        if c in _INTEGER:
            df[c] = df[c].astype("int64")
        elif c in _NULLABLE_INTEGER:
            df[c] = pd.array([int(v) if v != "" else pd.NA for v in df[c]], dtype="Int64")
        elif c == "seed":
            df[c] = df[c].astype("uint64")
        elif c in _NUMBER:
            df[c] = pd.to_numeric(df[c].mask(df[c] == ""), errors="raise").astype("float64")
        elif c == "verified":
            bad = ~df[c].isin(["yes", "no"])
            if bad.any():
                raise ValueError(f"{path}: verified: expected yes or no, got {df[c][bad].iloc[0]!r}")
            df[c] = df[c] == "yes"
    df.attrs["format"] = _format(os.path.dirname(path) if os.path.isfile(folder) else folder)
    return df
