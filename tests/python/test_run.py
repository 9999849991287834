"""smp.run against `smp run` with the same seed: its trace, taken from the recorder in memory,
is the trace.csv the CLI writes, column by column (`t` to the file's 6 decimals, every other
number exactly: the file holds the shortest text that reads back to each double), and its
summary is the CLI's summary.json but for the wall-clock time."""
import csv
import json
import math

import numpy as np
import pytest

import smp

SKILL = "skills/dconnector_9pin_fast.yaml"  # a trial in about 0.3 s
WORLD = "worlds/dconnector_9pin_fast.yaml"  # its world (also its default, worlds/<name>.yaml)


def read_csv(path):
    """trace.csv's rows of the skill as {column: [cell text]} (the comment lines and the
    settling rows skipped)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    phase = rows[0].index("phase")
    rows = [rows[0]] + [r for r in rows[1:] if r[phase] != "settling"]
    return {name: [r[i] for r in rows[1:]] for i, name in enumerate(rows[0])}


def expect_columns_equal(arrays, cells):
    assert list(arrays) == list(cells)
    for name, column in arrays.items():
        text = cells[name]
        assert len(column) == len(text), name
        if column.dtype.kind == "U":
            assert list(column) == text, name
        elif name == "t":
            assert [f"{v:.6f}" for v in column] == text
        else:
            assert column.dtype == np.float64, name
            expected = np.array([float(c) if c else math.nan for c in text])
            assert np.array_equal(column, expected, equal_nan=True), name


@pytest.fixture(scope="module")
def both(root, cli, tmp_path_factory):
    """The same run by the CLI and by smp.run: seed 11, a world field and a skill parameter set."""
    out = tmp_path_factory.mktemp("run")
    overrides = {"start.position_error": [0.0004, -0.0003, 0.0002], "goal_detection": True}
    sets = ["--set", "start.position_error=[0.0004, -0.0003, 0.0002]", "--set", "goal_detection=true"]
    done = cli("run", SKILL, "--world", WORLD, "--seed", 11, "--out", out, "--quiet", "--no-figures", "--max-time", 20,
               *sets)
    summary, trace = smp.run(root / SKILL, world=root / WORLD, seed=11, overrides=overrides,
                             max_time=20)
    return out, done, summary, trace


def test_the_trace_is_the_csv_the_cli_writes(both):
    out, _, _, trace = both
    assert len(trace["t"]) > 500
    expect_columns_equal(trace, read_csv(out / "trace.csv"))


def test_the_summary_is_the_cli_summary_json(both):
    out, done, summary, _ = both
    written = json.loads((out / "summary.json").read_text())
    assert summary.pop("wall_time_s") > 0
    written.pop("wall_time_s")
    assert summary == written
    assert summary["seed"] == 11
    assert done.returncode == (0 if summary["result"] == "success" else 1)


def test_read_trace_gives_the_same_columns(both):
    out, _, _, trace = both
    read = smp.read_trace(out / "trace.csv")
    expect_columns_equal(read, read_csv(out / "trace.csv"))
    assert read.keys() == trace.keys()
    for name in ("x", "fz", "truth.depth", "robot.seq"):
        assert np.array_equal(read[name], trace[name], equal_nan=True)


def test_the_settling_rows_are_kept_when_asked(root, both):
    out, _, _, trace = both
    every = smp.read_trace(out / "trace.csv", settling=True)
    assert len(every["seq"]) > len(trace["seq"])
    assert set(every["phase"][: len(every["seq"]) - len(trace["seq"])]) == {"settling"}
    _, kept = smp.run(root / SKILL, world=root / WORLD, seed=11, max_time=0.5, settling=True)
    assert kept["phase"][0] == "settling" and kept["seq"][0] == 0


def test_a_loaded_skill_runs_with_its_overrides(root):
    skill = smp.load_skill(root / SKILL, overrides={"start.position_error.x": 0.0004})
    assert skill.overrides == ["start.position_error.x=0.0004"]
    summary, trace = smp.run(skill, world=root / WORLD, seed=3, max_time=0.3)
    assert summary["reason"]  # stopped by the time limit or a final state
    assert summary["sim_time_s"] <= 0.3 + 1e-9
    assert trace["t"][-1] <= 0.3


def test_bad_arguments_are_refused(root):
    with pytest.raises(ValueError):
        smp.run(root / SKILL, world=root / WORLD, max_time=0)
    with pytest.raises(ValueError):
        smp.run(root / SKILL, world=root / WORLD, seed=-1)
    with pytest.raises(smp.SkillError):
        smp.run(root / "no_such_skill.yaml")
    # Each checked at the call, with a message that names it (pybind11's cast said only "Unable
    # to cast Python instance to C++ type"; a path with a NUL ran the path cut there).
    with pytest.raises(ValueError, match="seed: 9223372036854775808 is not a whole number from 0 "
                                         "to 9223372036854775807"):
        smp.run(root / SKILL, world=root / WORLD, seed=2**63)
    with pytest.raises(TypeError, match="seed: expected a whole number, got str '7'"):
        smp.run(root / SKILL, world=root / WORLD, seed="7")
    with pytest.raises(TypeError, match="seed: expected a whole number, got float 1.5"):
        smp.run(root / SKILL, world=root / WORLD, seed=1.5)
    with pytest.raises(TypeError, match="seed: expected a whole number, got bool True"):
        smp.run(root / SKILL, world=root / WORLD, seed=True)
    with pytest.raises(ValueError, match="skill: the path .* has a NUL character"):
        smp.run(str(root / SKILL) + "\0.bak", world=root / WORLD)


def test_an_arms_run_has_the_arm_columns_the_cli_records(root, cli, tmp_path):
    # On the PUMA 560 arm, smp.run had no arm.* columns though `smp run` records them.
    world = "worlds/dconnector_9pin_puma560.yaml"
    cli("run", SKILL, "--world", world, "--seed", 3, "--out", tmp_path, "--quiet", "--no-figures",
        "--max-time", 0.5)
    _, trace = smp.run(root / SKILL, world=root / world, seed=3, max_time=0.5)
    arm = ["arm.q1", "arm.q2", "arm.q3", "arm.q4", "arm.q5", "arm.q6", "arm.manipulability",
           "arm.damping"]
    assert all(name in trace for name in arm), list(trace)
    expect_columns_equal(trace, read_csv(tmp_path / "trace.csv"))
