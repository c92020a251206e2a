"""A barrier run's scene in ParaView: the grains glyphed as spheres of their radius and
coloured by size group, the net's bonds as lines coloured by their normal force, the walls
translucent, all turned from the run's slope coordinates so that gravity points down. Run it
with ParaView's Python (Debian's paraview, python3-paraview) on a run made with
-var vtk_every N; it writes the run's scene/ first (postprocess/scene_vtk.py) unless that is
newer than the run's dumps:

  pvpython postprocess/paraview_scene.py cases/demo/output              # opens a window
  xvfb-run -a pvbatch postprocess/paraview_scene.py cases/demo/output --screenshot scene.png
                                         # headless (Debian's ParaView renders through X)

Either way it saves <run>/scene/scene.pvsm, which the GUI opens with File > Load State
(choose "Search files under specified directory" if the run was moved). --step K shows the
K-th output step (default the last); the time controls step through the others.
"""
import argparse
import json
import os
import math
import sys
from pathlib import Path

from paraview import simple as pv

from flexnet.dumps import step_files
from flexnet.plotting import guarded


def upright(source, slope_deg):
    """The source turned about the channel's cross axis by the slope: x down the slope, z normal
    to the bed become the world's, gravity along -z."""
    turned = pv.Transform(Input=source)
    turned.Transform.Rotate = [0.0, slope_deg, 0.0]
    return turned


def build_scene(run):
    """Sources and displays of the scene in the active view; returns the view and the number of
    output steps."""
    run = Path(run)
    description = json.loads((run / "run.json").read_text())
    slope = float(description["slope_deg"])
    particles = [str(p) for p in step_files(run, r"particles_(\d+)\.vtk").values()]
    nets = [str(p) for p in step_files(run / "scene", r"net_(\d+)\.vtk").values()]
    if not particles or not nets:
        raise SystemExit(f"{run}: no particles_<step>.vtk or scene/net_<step>.vtk: run the deck with -var vtk_every N, "
                         "then postprocess/scene_vtk.py")
    view = pv.GetActiveViewOrCreate("RenderView")
    view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 1

    grains = upright(pv.LegacyVTKReader(registrationName="particles", FileNames=particles), slope)
    spheres = pv.Glyph(registrationName="grains", Input=grains, GlyphType="Sphere")
    spheres.ScaleArray = ["POINTS", "radius"]
    spheres.ScaleFactor = 2.0          # the unit sphere glyph has diameter 1
    spheres.GlyphMode = "All Points"
    shown = pv.Show(spheres, view)
    pv.ColorBy(shown, ("POINTS", "type"))
    shown.SetScalarBarVisibility(view, True)

    net = upright(pv.LegacyVTKReader(registrationName="net", FileNames=nets), slope)
    wires = pv.Show(net, view)
    wires.LineWidth = 3.0
    pv.ColorBy(wires, ("CELLS", "fn_N"))
    wires.SetScalarBarVisibility(view, True)

    walls = upright(pv.LegacyVTKReader(registrationName="walls", FileNames=[str(run / "scene" / "walls.vtk")]), slope)
    glass = pv.Show(walls, view)
    glass.Opacity = 0.25
    glass.DiffuseColor = [0.6, 0.6, 0.65]
    glass.ColorArrayName = ["POINTS", ""]

    # from the side and above, looking at the net (in the turned frame the net stands at about
    # x_net cos(slope), x_net sin(slope) below the tank), from three times the net's size, so that its wires and openings show rather than the whole channel
    c, s = math.cos(math.radians(slope)), math.sin(math.radians(slope))
    focus = [description["x_net_m"] * c, 0.0,
             -description["x_net_m"] * s + 0.5 * float(description.get("net_h_m", 1.0)) * c]
    size = max(float(description.get("width_m", 1.0)), float(description.get("net_h_m", 1.0)))
    direction = [-0.45, -0.80, 0.40]
    norm = math.sqrt(sum(d * d for d in direction))
    view.CameraFocalPoint = focus
    view.CameraPosition = [f + 3.0 * size * d / norm for f, d in zip(focus, direction)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    label = pv.Text(registrationName="title")
    label.Text = run.resolve().name
    caption = pv.Show(label, view)
    caption.WindowLocation = "Upper Left Corner"
    caption.Color = [0.0, 0.0, 0.0]
    caption.FontSize = 14
    return view, len(particles), (shown, wires)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("run", type=Path, help="a barrier run's output folder")
    parser.add_argument("--screenshot", type=Path, help="write the view as this PNG (no window)")
    parser.add_argument("--size", type=int, nargs=2, default=[1600, 900], help="screenshot size (pixels)")
    parser.add_argument("--step", type=int, default=-1, help="output step shown (index; default the last)")
    args = parser.parse_args(argv)
    dumps = list(args.run.glob("net_vtk.*.dump"))
    walls = args.run / "scene" / "walls.vtk"
    if dumps and (not walls.exists() or walls.stat().st_mtime < max(p.stat().st_mtime for p in dumps)):
        from flexnet import scene_vtk
        scene_vtk.write_scene(args.run)
    view, steps, coloured = build_scene(args.run)
    scene = pv.GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    times = list(pv.GetTimeKeeper().TimestepValues) or [0.0]
    scene.AnimationTime = times[args.step if -len(times) <= args.step < len(times) else -1]
    # the two colour bars one above the other at the right edge, their labels on their left
    # and their titles right-aligned above them, so that nothing runs into the other bar or off
    # the picture
    for display, (array, title, place) in zip(coloured, (("type", "size group", [0.92, 0.50]),
                                                          ("fn_N", "bond force (N)", [0.92, 0.05]))):
        display.RescaleTransferFunctionToDataRange(False, True)
        bar = pv.GetScalarBar(pv.GetColorTransferFunction(array), view)
        bar.Title, bar.ComponentTitle = title, ""
        bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
        bar.WindowLocation = "Any Location"
        bar.Position = place
        bar.ScalarBarLength = 0.33
        bar.TextPosition = "Ticks left/bottom, annotations right/top"
        bar.HorizontalTitle = 1
        bar.TitleJustification = "Right"
        bar.AutomaticLabelFormat, bar.LabelFormat, bar.RangeLabelFormat = 0, "%.3g", "%.3g"
        bar.TitleFontSize, bar.LabelFontSize = 14, 12
    pv.SaveState(str(args.run / "scene" / "scene.pvsm"))
    if args.screenshot:
        pv.SaveScreenshot(str(args.screenshot), view, ImageResolution=list(args.size))
        print(f"paraview_scene: {steps} steps, {args.screenshot}", flush=True)
    else:
        pv.Interact(view)
    # Debian's ParaView 5.11 can crash while tearing down its rendering after the work is
    # saved; leave without the teardown
    os._exit(0)


if __name__ == "__main__":
    sys.exit(guarded(main))
