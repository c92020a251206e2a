"""postprocess/flexnet/run_description.py: the run.json a barrier deck writes (read from a folder, a
file in it or the file itself), fields derived from it, and the rule for a script's options:
the command line wins, else the run's value, else an error naming the option."""
import argparse
import json

import pytest

from flexnet import run_description as rd


RUN = {"dt_s": 2e-5, "x_net_m": 6.5, "gap_m": 0.05, "net_h_m": 1.45}


def parser_with(*options):
    parser = argparse.ArgumentParser()
    for option in options:
        parser.add_argument(option, type=float)
    return parser


def test_found_from_folder_file_or_itself(tmp_path):
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **RUN}))
    (tmp_path / "grains.final.dump").write_text("")
    for path in (tmp_path, tmp_path / "grains.final.dump", tmp_path / "run.json"):
        assert rd.load(path)["dt_s"] == 2e-5
    empty = tmp_path / "empty"
    empty.mkdir()
    assert rd.find(empty / "x.dump") is None
    with pytest.raises(FileNotFoundError):
        rd.load(empty)


def test_derived_net_edges():
    assert rd.value(RUN, "net_bottom_m") == 0.05
    assert rd.value(RUN, "net_top_m") == pytest.approx(1.5)
    with pytest.raises(KeyError):
        rd.value(RUN, "no_such_field")


def test_command_line_wins_then_the_run(tmp_path):
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **RUN}))
    parser = parser_with("--dt", "--x-net")
    args = parser.parse_args(["--x-net", "2.5"])
    rd.fill_from_run(args, parser, [("dt", "dt_s"), ("x_net", "x_net_m")], tmp_path)
    assert args.dt == 2e-5 and args.x_net == 2.5


def test_missing_everywhere_names_the_option(tmp_path, capsys):
    parser = parser_with("--dt")
    with pytest.raises(SystemExit):
        rd.fill_from_run(parser.parse_args([]), parser, [("dt", "dt_s")], tmp_path)
    assert "--dt is needed: no run.json next to" in capsys.readouterr().err
    (tmp_path / "run.json").write_text('{"format": "liggghts-flexnet run description 1"}')
    with pytest.raises(SystemExit):
        rd.fill_from_run(parser.parse_args([]), parser, [("dt", "dt_s")], tmp_path)
    assert "--dt is needed: run.json has no dt_s" in capsys.readouterr().err
