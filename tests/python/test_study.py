"""Batches from Python: run, then read back (as tovsim collect) as columns and as a DataFrame."""
import csv
import json

import numpy as np
import pytest

import tovsim
from conftest import cli, scenario


def test_run_is_tovsim_run_and_read_is_collect(tmp):
    out = tmp / "py"
    r = tovsim.run(scenario("exp2_T1.yaml"), out, trials=3, seed=5, threads=2,
                   overrides={"haptic.cue_gains.translation": 0.3}, traces=False)
    assert r["ran"] == 6 and r["resumed"] == 0
    cli("run", scenario("exp2_T1.yaml"), "--trials", "3", "--seed", "5", "--threads", "1", "--no-traces",
        "--set", "haptic.cue_gains.translation=0.3", "--out", str(tmp / "cli"))
    for f in ["trials.csv", "summary.json", "batch.json"]:
        assert (out / f).read_bytes() == (tmp / "cli" / f).read_bytes(), f
    assert tovsim.run(scenario("exp2_T1.yaml"), out, trials=3, seed=5, threads=2,
                      overrides={"haptic.cue_gains.translation": 0.3}, traces=False)["resumed"] == 6

    cli("collect", str(out), "--out", str(tmp / "collected.csv"))
    rows = list(csv.DictReader(open(tmp / "collected.csv")))
    t = tovsim.read(out)
    assert list(t) == list(rows[0])
    assert t["condition"] == [r["condition"] for r in rows]
    assert t["haptic.cue_gains.translation"].tolist() == [0.3] * 6
    for k in ["H", "approach_time_s", "trial"]:
        np.testing.assert_array_equal(t[k], [float(r[k]) if r[k] else np.nan for r in rows])

    frame = tovsim.read_frame(out)
    assert frame.shape == (6, len(rows[0]))
    summary = json.loads((out / "summary.json").read_text())
    ok = frame[frame.admissible.astype(bool) & frame.feasible.astype(bool)]
    for c in ["unguided", "guided"]:
        assert ok[ok.condition == c].H.mean() == pytest.approx(summary["conditions"][c]["H"]["mean"], rel=1e-9)


def test_read_refuses_a_folder_without_batches(tmp):
    with pytest.raises(tovsim.ConfigError):
        tovsim.read(tmp)
    with pytest.raises(ValueError):
        tovsim.run(scenario("exp2_T1.yaml"), tmp / "x", trials=0)
