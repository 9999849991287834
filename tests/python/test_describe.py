"""smp.describe and smp.primitives against `smp describe`."""
import pytest

import smp


def test_every_primitive_is_described_as_the_cli_prints_it(cli):
    types = smp.primitives()
    assert len(types) >= 15 and "guarded_move" in types and "correlation" in types
    for t in types:
        assert smp.describe(t)["text"] == cli("describe", t).stdout, t


def test_the_dict_holds_each_parameter_of_the_text():
    d = smp.describe("guarded_move")
    assert d["type"] == "guarded_move"
    assert d["class"] in d["text"].splitlines()[0]
    assert d["parameters"], "guarded_move has parameters"
    lines = d["text"].splitlines()
    for name, p in d["parameters"].items():
        # Each parameter's line of the text holds its type, its valid range and its default.
        line = next(l for l in lines if l.split()[:1] == [name])
        assert p["type"] in line and p["valid"] in line and p["default"] in line, name
        assert isinstance(p["required"], bool)
    for event in d["events"]:
        assert event in lines[-1] or event in d["text"]


def test_an_unknown_type_says_what_is_close(cli):
    with pytest.raises(ValueError) as e:
        smp.describe("guarded_mov")
    assert "unknown primitive type 'guarded_mov'" in str(e.value)
    assert "guarded_move" in str(e.value)
    done = cli("describe", "guarded_mov", check=False)
    assert done.returncode == 2
    assert done.stderr == f"smp describe: error: {e.value}\n"
