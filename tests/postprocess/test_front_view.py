"""postprocess/front_view.py on a synthetic run: the grains chosen (within the depth upstream of
the net, nearest drawn last), and a PNG of the expected width in which the net's particles
(dark) are drawn inside the net's frame over the translucent grains; and side_view.py's
--deposit framing around the deposit behind the net."""
import json

import numpy as np
import pandas as pd
import pytest

from flexnet import front_view
from flexnet import side_view

RUN = {"input": "cases/demo/in.barrier", "dt_s": 1e-5, "slope_deg": 35.0, "width_m": 0.5, "x_net_m": 2.5,
       "x_catch_m": 3.5, "gap_m": 0.05, "net_h_m": 0.5, "grain_diameters_m": [0.0368, 0.0446, 0.0561, 0.0716]}


def write_dump(path, rows, header="id type radius x y z"):
    path.write_text("ITEM: TIMESTEP\n250000\nITEM: NUMBER OF ATOMS\n" + f"{len(rows)}\n"
                    "ITEM: BOX BOUNDS mm mm mm\n0 4\n-1 1\n0 2\nITEM: ATOMS " + header + "\n"
                    + "".join(" ".join(str(v) for v in row) + "\n" for row in rows))


def test_grains_in_front_of_the_net_nearest_last():
    atoms = pd.DataFrame({"type": [1, 2, 4, 3, 5], "radius": [0.02] * 5, "x": [2.45, 2.3, 2.49, 1.0, 2.5],
                          "y": [0.0] * 5, "z": [0.1] * 5})
    chosen = front_view.front_grains(atoms, RUN, depth=0.25)
    assert list(chosen["x"]) == [2.49, 2.45, 2.3]       # farthest upstream last: drawn on top


def test_picture_shows_the_net_over_the_grains(tmp_path):
    rng = np.random.default_rng(7)
    grains = [(i, 1 + i % 4, 0.02, 2.4 + 0.09 * rng.random(), -0.2 + 0.4 * rng.random(), 0.03 + 0.3 * rng.random())
              for i in range(1, 60)]
    write_dump(tmp_path / "grains.final.dump", grains)
    net = [(1000 + k, 5, 0.005, 2.5, -0.25 + 0.5 * (k % 20) / 19, 0.05 + 0.5 * (k // 20) / 9) for k in range(200)]
    write_dump(tmp_path / "net.final.dump", net)
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **RUN}))
    out = front_view.render(tmp_path / "grains.final.dump", tmp_path / "front.png")
    image = front_view.pyplot().imread(out)
    assert image.shape[1] == 1700
    rgb = (image[:, :, :3] * 255).round()
    dark = (abs(rgb - [0x22, 0x22, 0x22]) < 4).all(axis=2)
    assert dark.sum() > 2000                        # the net's particles
    for colour in ("#1f77b4", "#d62728"):           # grains seen through (translucent)
        target = np.array([int(colour[k:k + 2], 16) for k in (1, 3, 5)])
        blended = 0.55 * target + 0.45 * 255        # 55 % over the white page
        assert ((abs(rgb - blended) < 6).all(axis=2)).sum() > 100, colour


def test_deposit_frame_is_around_the_deposit_and_the_net():
    atoms = pd.DataFrame({"type": [1, 2, 3, 4], "radius": [0.02] * 4, "x": [1.5, 2.0, 2.45, 3.4],
                          "y": [0.0] * 4, "z": [0.02, 0.1, 0.4, 0.02]})
    x0, x1, y0, y1 = side_view.deposit_frame(atoms, RUN)
    hx, hz = side_view.to_view(np.array([1.5, 2.5, 3.4]), np.array([0.02, 0.55, 0.02]), 35.0)
    assert x0 < hx[0] - 0.02 and x1 > hx[1] and x1 < hx[2]      # the grain far past the net is left out
    assert y1 > hz[1] and y1 - y0 < 2.0
    assert x1 - x0 == pytest.approx(hx[1] - hx[0] + 2 * 0.08 + 0.04, abs=0.05)


def test_film_of_three_snapshots(tmp_path):
    # three grains dumps of a synthetic run: three frames, and an MP4 that ffmpeg wrote
    from flexnet import film
    (tmp_path / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", **RUN}))
    for step in (100000, 150000, 200000):
        grains = [(1, 1, 0.02, 0.5 + step * 1e-5, 0.0, 0.05), (2, 4, 0.035, 0.4 + step * 1e-5, 0.1, 0.05)]
        (tmp_path / f"grains.{step}.dump").write_text(
            f"ITEM: TIMESTEP\n{step}\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS mm mm mm\n0 4\n-1 1\n0 2\n"
            "ITEM: ATOMS id type radius x y z\n" + "".join(" ".join(str(v) for v in g) + "\n" for g in grains))
    assert [p.name for p in film.grain_dumps(tmp_path)] == ["grains.100000.dump", "grains.150000.dump",
                                                           "grains.200000.dump"]
    assert film.main([str(tmp_path), "--out", str(tmp_path / "film.mp4")]) == 0
    data = (tmp_path / "film.mp4").read_bytes()
    assert data[4:8] == b"ftyp" and len(data) > 2000       # an MP4 container with frames in it
