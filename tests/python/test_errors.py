"""Bad files raise smp.SkillError at their place: every pinned message of the bad-file corpus
(tests/skill_files/bad/, each starting with "# expect: MESSAGE"), as `smp validate` prints it."""
import re

import pytest

import smp

LOCATION = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<column>\d+): error: (?P<message>.*)$")


def bad_files(root):
    return sorted((root / "tests" / "skill_files" / "bad").glob("*.yaml"))


def test_each_bad_skill_file_raises_its_pinned_message_at_its_line_and_column(root, monkeypatch):
    folder = root / "tests" / "skill_files" / "bad"
    monkeypatch.chdir(folder)  # the pins name the file as given: without its folder
    files = bad_files(root)
    assert len(files) >= 40
    located = 0
    for path in files:
        expected = path.read_bytes().split(b"\n")[0].decode().removeprefix("# expect: ")
        with pytest.raises(smp.SkillError) as e:
            smp.load_skill(path.name)
        err = e.value
        assert str(err).splitlines()[0] == expected, path.name
        assert err.diagnostics[0] == expected
        assert err.file == path.name
        m = LOCATION.match(expected)
        if m:  # most are at a line and column; a few are about the whole file
            located += 1
            assert (err.line, err.column) == (int(m["line"]), int(m["column"])), path.name
            assert err.message == m["message"]
        assert isinstance(err, ValueError)
    assert located >= 40


def test_the_text_is_what_smp_validate_prints(root, cli):
    for path in bad_files(root):
        relative = path.relative_to(root)
        with pytest.raises(smp.SkillError) as e:
            smp.load_skill(relative)  # an os.PathLike, relative to the repository
        done = cli("validate", relative, check=False, errors="surrogateescape")
        assert done.returncode == 2, relative
        assert done.stderr == str(e.value) + "\n", relative


def test_a_good_skill_loads_with_its_states(root):
    skill = smp.load_skill(root / "skills" / "dconnector_9pin_fast.yaml")
    assert skill.name
    assert skill.states and skill.instances
    assert skill.control_period == pytest.approx(1e-3)


def test_an_override_out_of_range_is_an_error_at_the_override(root):
    with pytest.raises(smp.SkillError) as e:
        smp.load_skill(root / "skills" / "dconnector_9pin.yaml", overrides={"no_such": 1})
    assert "no_such" in str(e.value)


def test_a_bad_world_file_raises_too(root, tmp_path):
    world = tmp_path / "world.yaml"
    world.write_text((root / "worlds" / "dconnector_9pin.yaml").read_text() + "\nno_such_key: 1\n")
    with pytest.raises(smp.SkillError) as e:
        smp.run(root / "skills" / "dconnector_9pin_fast.yaml", world=world, max_time=0.01)
    assert e.value.file == str(world)
    assert e.value.line == len(world.read_text().splitlines())
    assert "no_such_key" in e.value.message
