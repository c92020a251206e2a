"""postprocess/scene_vtk.py and postprocess/paraview_scene.py on a tiny hand-made run: four
net particles joined by three bonds, one of which breaks between the two output steps, and
three grains. VTK's own reader (ParaView's Python modules) must find in the net files the
particles as points, every bond the net started with as a line, and the bonds' fields (the
broken one intact 0 with zero force); in the walls file the six walls with their part numbers;
ParaView must open the scene headless (through Xvfb), save its state and a picture of the size
asked for. Not compared: the picture's content, which the headless pictures' own test checks."""
import json
import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from flexnet import scene_vtk

ROOT = Path(__file__).resolve().parents[2]
NET = {0: [(1, 2.5, -0.1, 0.1), (2, 2.5, 0.0, 0.1), (3, 2.5, 0.1, 0.1), (4, 2.5, 0.0, 0.2)],
       100: [(1, 2.51, -0.1, 0.1), (2, 2.52, 0.0, 0.1), (3, 2.51, 0.1, 0.1), (4, 2.52, 0.0, 0.2)]}
BONDS = {0: [(1, 2, 0.1, 5.0), (2, 3, 0.1, 6.0), (2, 4, 0.1, 7.0)],
         100: [(1, 2, 0.101, 50.0), (2, 4, 0.102, 70.0)]}        # 2-3 broke


def write_run(folder):
    folder.mkdir()
    (folder / "run.json").write_text(json.dumps({"format": "liggghts-flexnet run description 1", "slope_deg": 35.0, "width_m": 0.5, "x_tank_m": 0.5,
                                                 "x_net_m": 2.5, "x_catch_m": 3.5, "net_h_m": 0.5,
                                                 "gap_m": 0.05}))
    for step, atoms in NET.items():
        lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ATOMS", str(len(atoms)),
                 "ITEM: BOX BOUNDS ff ff ff", "0 4", "-1 1", "0 1", "ITEM: ATOMS id x y z"]
        lines += [" ".join(str(v) for v in atom) for atom in atoms]
        (folder / f"net_vtk.{step}.dump").write_text("\n".join(lines) + "\n")
    for step, bonds in BONDS.items():
        lines = ["ITEM: TIMESTEP", str(step), "ITEM: NUMBER OF ENTRIES", str(len(bonds)),
                 "ITEM: BOX BOUNDS ff ff ff", "0 4", "-1 1", "0 1",
                 "ITEM: ENTRIES " + " ".join(f"f_wires[{k}]" for k in range(1, 11))]
        for lo, hi, length, fn in bonds:
            lines.append(f"{lo} {hi} {length} {fn} 1.0 0.0 0.0 {fn * 1e4} {fn * 5e3} {length - 0.1}")
        (folder / f"bonds.{step}.local").write_text("\n".join(lines) + "\n")
    for step in NET:
        grains = [(1.0, 0.0, 0.03, 0.02, 1), (1.5, 0.1, 0.04, 0.03, 2), (2.0, -0.1, 0.05, 0.04, 4)]
        text = ["# vtk DataFile Version 3.0", "grains", "ASCII", "DATASET POLYDATA", "POINTS 3 float"]
        text += [f"{x} {y} {z}" for x, y, z, _, _ in grains]
        text += ["VERTICES 3 6", "1 0", "1 1", "1 2", "POINT_DATA 3", "SCALARS radius float 1",
                 "LOOKUP_TABLE default"] + [str(r) for *_, r, _ in grains]
        text += ["SCALARS type int 1", "LOOKUP_TABLE default"] + [str(t) for *_, t in grains]
        (folder / f"particles_{step}.vtk").write_text("\n".join(text) + "\n")


def read_poly(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(str(path))
    reader.ReadAllScalarsOn()
    reader.Update()
    data = reader.GetOutput()
    cells = data.GetCellData()
    fields = {cells.GetArrayName(k): vtk_to_numpy(cells.GetArray(k)) for k in range(cells.GetNumberOfArrays())}
    return data, fields


def test_net_and_walls_files_open_in_vtk(tmp_path):
    write_run(tmp_path / "run")
    written = scene_vtk.write_scene(tmp_path / "run")
    assert [p.name for p in written["net"]] == ["net_0.vtk", "net_100.vtk"]
    first, fields0 = read_poly(written["net"][0])
    assert (first.GetNumberOfPoints(), first.GetNumberOfLines()) == (4, 3)
    assert list(fields0["intact"]) == [1, 1, 1] and list(fields0["fn_N"]) == [5.0, 6.0, 7.0]
    later, fields = read_poly(written["net"][1])
    assert (later.GetNumberOfPoints(), later.GetNumberOfLines()) == (4, 3)   # the broken bond stays, marked
    assert list(fields["intact"]) == [1, 0, 1] and list(fields["fn_N"]) == [50.0, 0.0, 70.0]
    assert set(fields) == {"intact", "fn_N", "sigma_Pa", "tau_Pa", "stretch_m"}
    walls, parts = read_poly(written["walls"])
    assert (walls.GetNumberOfPoints(), walls.GetNumberOfPolys()) == (24, 6)
    assert sorted(parts["part"]) == [0, 1, 1, 2, 3, 4]


def start_xvfb(number):
    """A private X server on display :number (Debian's ParaView renders through X)."""
    server = subprocess.Popen(["Xvfb", f":{number}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp", "-ac"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    for _ in range(100):        # up to 10 s for its socket
        if Path(f"/tmp/.X11-unix/X{number}").exists():
            break
        time.sleep(0.1)
    time.sleep(0.5)
    return server


def test_paraview_opens_the_scene_headless(tmp_path):
    write_run(tmp_path / "run")       # the script writes the scene itself: one command
    if shutil.which("Xvfb") is None or shutil.which("pvbatch") is None:
        pytest.fail("pvbatch and Xvfb are needed: apt-get install paraview xvfb (or bash src_plugin/setup.sh --with view)")
    cmd = ["pvbatch", str(ROOT / "postprocess/paraview_scene.py"), str(tmp_path / "run"),
           "--screenshot", str(tmp_path / "scene.png"), "--size", "400", "300"]
    # Debian's ParaView 5.11 under Xvfb now and then fails to open the display at its first
    # render ("bad X server connection"), more often on a busy machine; that, and only that,
    # is tried again, each time on a fresh X server
    for attempt in range(8):
        server = start_xvfb(400 + (os.getpid() + 37 * attempt) % 500)
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=300,
                                  env=dict(os.environ, DISPLAY=f":{400 + (os.getpid() + 37 * attempt) % 500}"))
        finally:
            server.kill()
            server.wait()
        if proc.returncode == 0 or "bad X server connection" not in proc.stdout + proc.stderr:
            break
    output = proc.stdout + proc.stderr
    assert proc.returncode == 0, f"after {attempt + 1} attempts: " + output[:1500] + "\n...\n" + output[-1500:]
    assert (tmp_path / "run/scene/scene.pvsm").stat().st_size > 10000
    png = (tmp_path / "scene.png").read_bytes()
    width, height = int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")
    assert (width, height) == (400, 300)
    assert "2 steps" in proc.stdout, proc.stdout
