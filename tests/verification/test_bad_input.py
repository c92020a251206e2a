"""Bad input for rolling model cdt/own stops with a LIGGGHTS ERROR line that names the problem
(the style or its argument), with exit code 1, never with a crash (signal exit, no ERROR)."""
import pytest

import conftest


def expect_error(tmp_path, variables, fragments, edit=None):
    conftest.expect_error("in.incline", tmp_path, dict(variables, settle=10, nsteps=10), fragments, edit)


def test_missing_rolling_friction_property(tmp_path):
    def drop_property(text):
        return "\n".join(line for line in text.splitlines()
                         if "coefficientRollingFriction" not in line)
    expect_error(tmp_path, {}, ["coefficientRollingFriction", "rolling_model cdt/own"],
                 edit=drop_property)


@pytest.mark.parametrize("roll, fragments", [
    ("cdt/own stopLimt on", ["'stopLimt'"]),
    ("cdt/own stopLimit maybe", ["'stopLimit'", "'maybe'"]),
    ("cdt/ownx", ["Invalid model specified"]),
], ids=["unknown-keyword", "bad-on-off-value", "misspelled-model"])
def test_bad_arguments(tmp_path, roll, fragments):
    expect_error(tmp_path, {"roll": roll}, fragments)


def test_unregistered_combination(tmp_path):
    # hertz + tan_luding + cdt/own is not instantiated (see rolling_model_cdt_own.cpp)
    expect_error(tmp_path, {"tangential": "tan_luding"}, ["Unknown rolling model"])
