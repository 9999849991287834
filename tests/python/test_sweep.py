"""smp.sweep against `smp sweep` for a small sweep: the same results.csv by column and the same
summary.json but for the wall-clock numbers."""
import csv
import json
import math

import numpy as np
import pytest

import smp

SWEEP = "sweeps/dconnector_9pin_fast.yaml"
TRIALS = 4


def test_a_sweep_gives_the_cli_results_and_summary(cli, tmp_path):
    out = tmp_path / "sweep"
    cli("sweep", SWEEP, "--trials", TRIALS, "-j", 2, "--out", out, "--no-figures", "--quiet")
    results, summary = smp.sweep(SWEEP, jobs=2, trials=TRIALS)
    with open(out / "results.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    assert list(results) == header
    assert len(rows) == TRIALS
    for i, name in enumerate(header):
        cells = [r[i] for r in rows]
        column = results[name]
        assert len(column) == TRIALS, name
        if name in ("trial", "seed"):
            assert column.dtype == np.uint64 and list(column) == [int(c) for c in cells]
        elif column.dtype.kind == "U":
            assert list(column) == cells, name
        else:
            expected = np.array([float(c) if c else math.nan for c in cells])
            assert np.array_equal(column, expected, equal_nan=True), name
    assert list(results["trial"]) == list(range(TRIALS))
    written = json.loads((out / "summary.json").read_text())
    for timing in ("wall_time_s", "trials_per_minute"):
        assert summary.pop(timing) > 0
        written.pop(timing)
    assert summary == written
    assert summary["trials"] == TRIALS and summary["jobs"] == 2


def test_a_bad_sweep_file_raises_at_its_place(tmp_path, root):
    bad = tmp_path / "bad.yaml"
    bad.write_text((root / SWEEP).read_text().replace("trials: 1000", "trials: many"))
    try:
        smp.sweep(bad)
    except smp.SkillError as e:
        assert e.file == str(bad)
        assert e.line == next(i + 1 for i, l in enumerate(bad.read_text().splitlines())
                              if l.startswith("trials:"))
        assert e.column > 0
    else:
        raise AssertionError("a sweep file with 'trials: many' ran")


def test_shards_hold_the_whole_sweeps_rows(cli, tmp_path):
    """shard=(K, N) runs the trials i % N == K - 1, each as in the whole sweep, and writes the
    rows `smp sweep --shard K/N` writes."""
    smoke = "tests/sweep_files/smoke.yaml"  # 6 trials of 3 s
    whole, _ = smp.sweep(smoke, jobs=2)
    out = tmp_path / "shard"
    cli("sweep", smoke, "--shard", "2/4", "-j", 2, "--out", out, "--no-figures", "--quiet")
    with open(out / "results.csv", newline="") as f:
        cli_rows = list(csv.reader(f))[1:]
    for k in (1, 2, 3, 4):
        part, summary = smp.sweep(smoke, jobs=2, shard=(k, 4))
        trials = list(range(k - 1, 6, 4))
        assert list(part["trial"]) == trials and summary["trials"] == len(trials)
        for name, column in part.items():
            expected = whole[name][trials]
            if column.dtype.kind == "U":
                assert list(column) == list(expected), name
            else:
                assert np.array_equal(column, expected, equal_nan=True), name
        if k == 2:
            assert [r[0] for r in cli_rows] == [str(t) for t in trials]
            assert [r[-1] for r in cli_rows] == list(part["rerun"])
    for bad in ((0, 4), (5, 4), (7, 7)):
        try:
            smp.sweep(smoke, shard=bad)
        except ValueError as e:
            assert "shard: " in str(e)
        else:
            raise AssertionError(f"shard={bad} ran")


def test_bad_arguments_are_refused_at_the_call_naming_them(root):
    with pytest.raises(ValueError, match="jobs: 100000000000000000000 is not a whole number from "
                                         "1 to 1024"):
        smp.sweep(root / SWEEP, jobs=10**20, trials=1)
    with pytest.raises(TypeError, match=r"shard: expected \(K, N\), two whole numbers \(shard K of "
                                        r"N\), got tuple \(1,\)"):
        smp.sweep(root / SWEEP, shard=(1,), trials=1)
    with pytest.raises(TypeError, match="shard: expected .* got str '1/3'"):
        smp.sweep(root / SWEEP, shard="1/3", trials=1)
    with pytest.raises(TypeError, match="shard's K: expected a whole number, got float 1.0"):
        smp.sweep(root / SWEEP, shard=(1.0, 3), trials=1)
    with pytest.raises(TypeError, match="trials: expected a whole number, got str '4'"):
        smp.sweep(root / SWEEP, trials="4")
