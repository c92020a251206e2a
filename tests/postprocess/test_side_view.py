"""postprocess/side_view.py on a synthetic run: slope coordinates turned to the true vertical,
the view framed on the grains and the net, and a PNG in which the grains' colours and the
net's grey are drawn."""
import json
from pathlib import Path

import pytest

from flexnet import side_view

ROOT = Path(__file__).resolve().parents[2]

RUN = {"input": "cases/demo/in.barrier", "dt_s": 1e-5, "slope_deg": 35.0, "x_net_m": 2.5,
       "x_catch_m": 3.5, "gap_m": 0.05, "net_h_m": 0.5,
       "grain_diameters_m": [0.0368, 0.0446, 0.0561, 0.0716]}


def test_slope_to_view():
    # a point down the bed sinks by sin(35 deg); one normal to the bed leans downhill
    hx, hz = side_view.to_view(1.0, 0.0, 35.0)
    assert (hx, hz) == pytest.approx((0.819152, -0.573576), abs=1e-6)
    hx, hz = side_view.to_view(0.0, 1.0, 35.0)
    assert (hx, hz) == pytest.approx((0.573576, 0.819152), abs=1e-6)


def test_picture(tmp_path):
    dump = tmp_path / "grains.final.dump"
    rows = [(1, 1, 0.02, 2.3, 0.0, 0.03), (2, 4, 0.035, 2.4, 0.1, 0.04), (3, 2, 0.022, 1.9, 0.0, 0.03)]
    dump.write_text("ITEM: TIMESTEP\n470000\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS mm mm mm\n"
                    "0 4\n-1 1\n0 2\nITEM: ATOMS id type radius x y z\n"
                    + "".join(f"{i} {t} {r} {x} {y} {z}\n" for i, t, r, x, y, z in rows))
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **RUN}))
    out = tmp_path / "side.png"
    assert side_view.main([str(dump), "--out", str(out)]) == 0
    image = side_view.pyplot().imread(out)
    height, width = image.shape[:2]
    assert width == 2000 and 700 <= height <= 2000
    rgb = (image[:, :, :3] * 255).round()
    for colour in ("#1f77b4", "#d62728", "#444444"):   # group 1, group 4, the net
        target = [int(colour[k:k + 2], 16) for k in (1, 3, 5)]
        assert ((abs(rgb - target) < 3).all(axis=2)).sum() > 50, colour
