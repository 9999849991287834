"""smp.tune against `smp tune` on the tiny tune of tests/tune_files/fast_peg_tune.yaml (the start
and two generations of 5, 2 training trials each, 4 held-out trials): the same tune.csv and
best.yaml, the same summary.json but for the wall time, tune.csv's columns returned; a bad tune
file and overrides refused; Ctrl-C writes the checkpoint, raises KeyboardInterrupt, and a resume
ends where the whole run did."""
import csv
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import smp

TUNE = "tests/tune_files/fast_peg_tune.yaml"
COUNTS = ("generation", "index", "trials", "successes", "false_goals", "errors")


@pytest.fixture(scope="module")
def whole(cli, tmp_path_factory):
    """The tune run whole by the CLI and by smp.tune (with a progress callback): their folders,
    smp.tune's result and the progress dicts."""
    base = tmp_path_factory.mktemp("tune")
    cli("tune", TUNE, "-j", 2, "--out", base / "cli", "--no-figures", "--quiet")
    seen = []
    result = smp.tune(TUNE, jobs=2, out=base / "python", figures=False, progress=seen.append)
    return base, result, seen


def test_a_tune_writes_what_the_cli_writes(whole):
    base, result, _ = whole
    for name in ("tune.csv", "best.yaml"):
        assert (base / "python" / name).read_bytes() == (base / "cli" / name).read_bytes(), name
    written = json.loads((base / "cli" / "summary.json").read_text())
    summary = result["summary"]
    assert summary == json.loads((base / "python" / "summary.json").read_text())
    assert summary.pop("wall_time_s") > 0
    written.pop("wall_time_s")
    assert summary == written
    assert summary["evaluations"] == 11 and summary["jobs"] == 2
    assert result["out"] == str(base / "python")
    assert result["feasible"] is True


def test_the_evaluations_are_tune_csvs_columns(whole):
    base, result, _ = whole
    with open(base / "python" / "tune.csv", newline="") as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    columns = result["evaluations"]
    assert list(columns) == header
    assert len(rows) == 11
    for i, name in enumerate(header):
        cells = [r[i] for r in rows]
        column = columns[name]
        if name == "key":
            assert list(column) == cells
        elif name in COUNTS:
            assert column.dtype == np.int64 and list(column) == [int(c) for c in cells], name
        elif name == "feasible":
            assert column.dtype == np.bool_ and list(column) == [c == "1" for c in cells]
        else:
            assert column.dtype == np.float64, name
            assert np.array_equal(column, [float(c) for c in cells]), name
    assert list(columns["generation"]) == [0] + [1] * 5 + [2] * 5


def test_best_held_out_and_progress_are_the_summarys(whole):
    _, result, seen = whole
    summary = result["summary"]
    text = summary["best"]["values"]["approach_speed"]  # "71.23 mm/s"
    number, unit = text.split()
    assert unit == "mm/s"
    assert result["best"] == {"approach_speed": pytest.approx(float(number) * 1e-3, rel=1e-12)}
    held = result["held_out"]
    for key in ("trials", "successes", "false_goals", "median_time_s", "p95_time_s"):
        assert held[key] == summary["held_out"][key], key
    assert held["trials"] == 4 and held["success"] == held["successes"] / 4
    assert [held["wilson_low"], held["wilson_high"]] == summary["held_out"]["wilson_95"]
    assert [p["generation"] for p in seen] == [0, 1, 2]  # the start, then each generation
    assert [p["evaluations"] for p in seen] == [1, 6, 11]
    assert all(p["budget"] == 11 and p["from_resume"] == 0 for p in seen)
    best = summary["best"]["training"]
    assert seen[-1]["best"]["median_time_s"] == best["median_time_s"]
    assert seen[-1]["feasible"] is True


def test_a_bad_tune_file_raises_at_its_key(tmp_path, root):
    here = root / "tests" / "tune_files"
    bad = tmp_path / "bad.yaml"
    bad.write_text((root / TUNE).read_text()
                   .replace("skill: fast_peg.yaml", f"skill: {here / 'fast_peg.yaml'}")
                   .replace("world: fast_peg_world.yaml", f"world: {here / 'fast_peg_world.yaml'}")
                   .replace("  approach_speed:", "  approach_sped:"))
    with pytest.raises(smp.SkillError) as e:
        smp.tune(bad, out=tmp_path / "out")
    assert (e.value.file, e.value.line, e.value.column) == (str(bad), 9, 3)
    assert "did you mean 'approach_speed'?" in e.value.message
    assert not (tmp_path / "out").exists()


def test_overrides_are_refused_with_the_librarys_message(tmp_path):
    out = tmp_path / "out"
    with pytest.raises(ValueError, match=r"training seeds 100\.\.5000 overlap the held-out seeds "
                                         r"5000\.\.5003"):
        smp.tune(TUNE, trials=4901, out=out)
    with pytest.raises(ValueError, match=r"--evaluations 5 is fewer than the start and one "
                                         r"generation of the population's 5 \(at least 6\)"):
        smp.tune(TUNE, evaluations=5, out=out)
    with pytest.raises(ValueError, match="--held-out: 0 is not a whole number from 1 to"):
        smp.tune(TUNE, held_out=0, out=out)
    with pytest.raises(ValueError, match="jobs: 0 is not a whole number from 1 to 1024"):
        smp.tune(TUNE, jobs=0, out=out)
    assert not out.exists()


def test_bad_arguments_are_refused_at_the_call_naming_them(tmp_path):
    # progress=5 was refused only after a generation had run; a float or str trial count and a
    # path with a NUL raised pybind11's "Unable to cast Python instance to C++ type".
    out = tmp_path / "out"
    with pytest.raises(TypeError, match="progress: expected a function called with a dict"):
        smp.tune(TUNE, progress=5, out=out)
    with pytest.raises(TypeError, match="trials: expected a whole number, got float 1.5"):
        smp.tune(TUNE, trials=1.5, out=out)
    with pytest.raises(TypeError, match="evaluations: expected a whole number, got str '7'"):
        smp.tune(TUNE, evaluations="7", out=out)
    with pytest.raises(ValueError, match="out: the path .* has a NUL character"):
        smp.tune(TUNE, out=str(out) + "\0x")
    with pytest.raises(TypeError, match="file: expected a path"):
        smp.tune(7, out=out)
    assert not out.exists()


def test_a_progress_that_raises_stops_the_tune_and_is_raised(tmp_path):
    def stop_after_the_first_generation(p):
        if p["generation"] == 1:
            raise LookupError(f"stop at generation {p['generation']}")

    with pytest.raises(LookupError, match="stop at generation 1"):
        smp.tune(TUNE, jobs=2, out=tmp_path, figures=False,
                 progress=stop_after_the_first_generation)
    checkpoint = json.loads((tmp_path / "checkpoint.json").read_text())
    assert checkpoint["generation"] == 1
    assert not (tmp_path / "best.yaml").exists()


SCRIPT = """
import smp
print("started", flush=True)
try:
    smp.tune({tune!r}, jobs=2, out={out!r}, figures=False)
except KeyboardInterrupt:
    print("interrupted", flush=True)
    raise
print("finished", flush=True)
"""


def test_ctrl_c_writes_the_checkpoint_and_a_resume_ends_as_the_whole_run(whole, tmp_path, root):
    base, _, _ = whole
    out = tmp_path / "stopped"
    p = subprocess.Popen([sys.executable, "-c", SCRIPT.format(tune=TUNE, out=str(out))],
                         cwd=root, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=os.environ.copy())
    assert p.stdout.readline() == "started\n"
    deadline = time.monotonic() + 60
    checkpoint = out / "checkpoint.json"
    while not (checkpoint.exists() and '"generation": 1' in checkpoint.read_text()):
        assert time.monotonic() < deadline and p.poll() is None, "no checkpoint of generation 1"
        time.sleep(0.05)
    p.send_signal(signal.SIGINT)
    stdout, stderr = p.communicate(timeout=60)
    assert stdout == "interrupted\n", stderr
    assert "KeyboardInterrupt" in stderr
    assert not (out / "best.yaml").exists()
    state = json.loads(checkpoint.read_text())
    assert state["resume"] == f"smp tune {TUNE} --resume {out}"
    seen = []
    result = smp.tune(TUNE, jobs=1, resume=out, figures=False, progress=seen.append)
    assert result["out"] == str(out)
    assert seen[-1]["from_resume"] > 0
    for name in ("tune.csv", "best.yaml"):
        assert (out / name).read_bytes() == (base / "cli" / name).read_bytes(), name
