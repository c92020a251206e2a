"""postprocess/force_chains.py on a synthetic contact dump with known arches: a chain of
grains resting on two net particles 0.10 m apart (an arch across a 75 mm mesh's 65 mm clear
opening), a chain resting on two net particles only 0.03 m apart (no arch), two grains each
pressing on the net alone, and weak contacts that set the mean; a deposit whose strong network
reaches across an opening only by a detour far from it (an arch for the cluster measure, not a
local one); plus the band selection, the net IDs from a log line and the command line."""
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from flexnet import force_chains as fc

ROOT = Path(__file__).resolve().parents[2]

X_NET = 6.5
NET = (1000, 1099)


def contact(a, pa, b, pb, f):
    return (*pa, *pb, a, b, 0, -f, 0.0, 0.0)


def synthetic_dump(path, step=400000):
    rows = []
    # arch: net 1000 (y 0) - grains 1..4 - net 1001 (y 0.10), all strong (10 N)
    chain = [(X_NET - 0.03, 0.02 * i + 0.02, 0.10) for i in range(4)]
    rows.append(contact(1000, (X_NET, 0.0, 0.10), 1, chain[0], 10.0))
    for i in range(3):
        rows.append(contact(i + 1, chain[i], i + 2, chain[i + 1], 10.0))
    rows.append(contact(4, chain[3], 1001, (X_NET, 0.10, 0.10), 10.0))
    # short bridge: net 1002 (y 0.30) - grains 5, 6 - net 1003 (y 0.33): 0.03 m < 0.065 m
    rows.append(contact(1002, (X_NET, 0.30, 0.20), 5, (X_NET - 0.03, 0.31, 0.20), 10.0))
    rows.append(contact(5, (X_NET - 0.03, 0.31, 0.20), 6, (X_NET - 0.03, 0.32, 0.20), 10.0))
    rows.append(contact(6, (X_NET - 0.03, 0.32, 0.20), 1003, (X_NET, 0.33, 0.20), 10.0))
    # two grains pressing alone, 10 N each
    rows.append(contact(7, (X_NET - 0.03, 0.5, 0.3), 1004, (X_NET, 0.5, 0.3), 10.0))
    rows.append(contact(1005, (X_NET, 0.6, 0.3), 8, (X_NET - 0.03, 0.6, 0.3), 10.0))
    # weak contacts (0.1 N) among other grains in the band, and strong ones far upstream
    for i in range(40):
        rows.append(contact(100 + i, (X_NET - 0.1, 0.01 * i, 0.05), 200 + i, (X_NET - 0.1, 0.01 * i + 0.005, 0.06), 0.1))
    rows.append(contact(300, (X_NET - 1.0, 0.0, 0.1), 301, (X_NET - 1.0, 0.05, 0.1), 500.0))
    lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ENTRIES", str(len(rows)),
             "ITEM: BOX BOUNDS ff ff mm", "0 8", "-1 1", "0 1",
             "ITEM: ENTRIES " + " ".join(f"c_contacts[{i}]" for i in range(1, 13))]
    lines += [" ".join(str(v) for v in row) for row in rows]
    path.write_text("\n".join(lines) + "\n")
    return path


def test_reading_and_band(tmp_path):
    frame = fc.read_contacts(synthetic_dump(tmp_path / "contacts.400000.local"))
    assert frame.attrs["step"] == 400000 and len(frame) == 51
    assert frame["f"].max() == pytest.approx(500.0) and frame["id2"].dtype.kind == "i"
    band = fc.near_net(frame, X_NET, 0.15)
    assert len(band) == 50 and 300 not in set(band["id1"])


def test_arches(tmp_path):
    band = fc.near_net(fc.read_contacts(synthetic_dump(tmp_path / "c.local")), X_NET, 0.15)
    measures, found = fc.arches(band, NET, mesh=0.075)
    assert measures["n_arches"] == 1 and found == [[1, 2, 3, 4]]
    # strong grain-net force: arch 20 N, short bridge 20 N, lone grains 20 N
    assert measures["arching_share"] == pytest.approx(20.0 / 60.0)
    assert measures["largest_span_m"] == pytest.approx(0.10)
    assert 0.1 < measures["strong_threshold_N"] < 10.0
    # with a 30 mm mesh (20 mm clear) the short bridge spans an opening too
    assert fc.arches(band, NET, mesh=0.03)[0]["n_arches"] == 2
    # a 150 mm mesh's 140 mm opening is wider than the arch
    assert fc.arches(band, NET, mesh=0.15)[0]["n_arches"] == 0


def test_local_arches(tmp_path):
    band = fc.near_net(fc.read_contacts(synthetic_dump(tmp_path / "c.local")), X_NET, 0.15)
    measures, found = fc.local_arches(band, NET, mesh=0.075)
    # the arch's ends are 0.10 m apart: between the 65 mm clear opening and the 116 mm diagonal
    # plus a wire; the short bridge (0.03 m) is too short, the two lone grains (0.10 m apart)
    # are not joined
    assert measures["n_local_arches"] == 1
    assert found[0] == pytest.approx((0.05, 0.10, 0.10))
    assert measures["local_arch_share"] == pytest.approx(20.0 / 60.0)
    # a 150 mm opening (140 mm clear) is wider than the arch
    assert fc.local_arches(band, NET, mesh=0.15)[0]["n_local_arches"] == 0


def test_a_detour_is_no_local_arch():
    # grains 1 and 2 press on net particles 0.10 m apart; their strong link runs through
    # grains 3-5, 0.3-0.4 m above the opening: one cluster spanning it, no arch in front of it
    rows = [contact(1000, (X_NET, 0.0, 0.5), 1, (X_NET - 0.03, 0.01, 0.5), 10.0),
            contact(2, (X_NET - 0.03, 0.09, 0.5), 1001, (X_NET, 0.10, 0.5), 10.0)]
    path = [(1, (X_NET - 0.03, 0.01, 0.5)), (3, (X_NET - 0.05, 0.0, 0.8)),
            (4, (X_NET - 0.05, 0.05, 0.9)), (5, (X_NET - 0.05, 0.10, 0.8)),
            (2, (X_NET - 0.03, 0.09, 0.5))]
    for (a, pa), (b, pb) in zip(path, path[1:]):
        rows.append(contact(a, pa, b, pb, 10.0))
    rows += [contact(100 + i, (X_NET - 0.1, 0.01 * i, 0.05), 200 + i,
                    (X_NET - 0.1, 0.01 * i + 0.005, 0.06), 0.1) for i in range(20)]
    frame = pd.DataFrame(rows, columns=fc.COLUMNS)
    frame["f"] = np.sqrt(frame["fx"] ** 2 + frame["fy"] ** 2 + frame["fz"] ** 2)
    assert fc.arches(frame, NET, mesh=0.075)[0]["n_arches"] == 1
    assert fc.local_arches(frame, NET, mesh=0.075)[0]["n_local_arches"] == 0
    # one large grain pressing on both sides of the opening plugs it: a local arch of one grain
    plug = [contact(1002, (X_NET, 0.5, 0.5), 9, (X_NET - 0.04, 0.54, 0.5), 10.0),
            contact(9, (X_NET - 0.04, 0.54, 0.5), 1003, (X_NET, 0.58, 0.5), 10.0)]
    frame = pd.concat([frame, pd.DataFrame(plug, columns=fc.COLUMNS).assign(f=10.0)],
                      ignore_index=True)
    measures, found = fc.local_arches(frame, NET, mesh=0.075)
    assert measures["n_local_arches"] == 1 and found[0] == pytest.approx((0.54, 0.5, 0.08))


def test_net_ids_from_log(tmp_path):
    log = tmp_path / "log.liggghts"
    log.write_text("fix wirenet: created 546 particles (39 knots, 26 anchored in group "
                   "mesh_anchored), 567 wire segments between neighbours, atom IDs 42-587\n")
    assert fc.net_ids_from_log(log) == (42, 587)
    (tmp_path / "other").write_text("nothing")
    with pytest.raises(ValueError, match="wirenet"):
        fc.net_ids_from_log(tmp_path / "other")


def test_command_line(tmp_path):
    dump = synthetic_dump(tmp_path / "contacts.400000.local")
    # the time step comes from the run's run.json next to the dumps
    (tmp_path / "run.json").write_text('{"format": "liggghts-flexnet run description 1", "dt_s": 2e-5, "x_net_m": 6.5, "mesh_m": 0.075}')
    out = tmp_path / "plots"
    proc = subprocess.run([sys.executable, str(ROOT / "postprocess/force_chains.py"), str(dump),
                           "--x-net", str(X_NET), "--mesh", "0.075", "--net-ids", "1000", "1099",
                           "--out", str(out)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    assert (out / "force_chains.400000.png").stat().st_size > 10000
    table = pd.read_csv(out / "force_chains.csv")
    assert table.loc[0, "n_arches"] == 1 and table.loc[0, "n_local_arches"] == 1
    assert table.loc[0, "time_s"] == pytest.approx(400000 * 2e-5)


def test_front_view_draws_the_net_under_the_chains(tmp_path):
    # with the net's dump of the same step next to the contacts, its particles are drawn (grey)
    dump = synthetic_dump(tmp_path / "contacts.400000.local")
    net = [(1000 + k, 6.5, -0.25 + 0.5 * (k % 20) / 19, 0.05 + 0.4 * (k // 20) / 4) for k in range(100)]
    (tmp_path / "net_vtk.400000.dump").write_text(
        "ITEM: TIMESTEP\n400000\nITEM: NUMBER OF ATOMS\n100\nITEM: BOX BOUNDS ff ff ff\n0 8\n-1 1\n0 1\n"
        "ITEM: ATOMS id x y z\n" + "".join(f"{i} {x} {y} {z}\n" for i, x, y, z in net))
    assert len(fc.net_at(tmp_path, 400000)) == 100 and fc.net_at(tmp_path / "nowhere", 400000) is None
    band = fc.near_net(fc.read_contacts(dump), X_NET, 0.15)
    fc.plot_front_view(band, 1.0, tmp_path / "with_net.png", net=fc.net_at(tmp_path, 400000))
    rgb = (fc.pyplot().imread(tmp_path / "with_net.png")[:, :, :3] * 255).round()
    assert ((abs(rgb - [0x9a, 0x9a, 0x9a]) < 4).all(axis=2)).sum() > 200


def test_one_colour_scale_for_every_picture_and_across_runs(tmp_path, monkeypatch):
    # the pictures of one call share the largest force of all its dumps; --force-max sets the
    # scale instead, so that the calls of several runs draw on one
    a = synthetic_dump(tmp_path / "contacts.400000.local")
    b = synthetic_dump(tmp_path / "contacts.412500.local")
    b.write_text(a.read_text().replace("ITEM: TIMESTEP\n400000", "ITEM: TIMESTEP\n412500"))
    drawn = []
    monkeypatch.setattr(fc, "plot_front_view", lambda *args, **kw: drawn.append(args[6]))
    common = [str(a), str(b), "--x-net", str(X_NET), "--mesh", "0.075", "--net-ids", "1000", "1099", "--dt", "2e-5"]
    assert fc.main(common + ["--out", str(tmp_path / "own")]) == 0
    largest = float(fc.near_net(fc.read_contacts(a), X_NET, 0.15)["f"].max())
    assert drawn == [largest, largest]
    drawn.clear()
    assert fc.main(common + ["--out", str(tmp_path / "fixed"), "--force-max", "5000"]) == 0
    assert drawn == [5000.0, 5000.0]
