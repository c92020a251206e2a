#!/usr/bin/env python3
"""A film of a barrier run: the side view (postprocess/side_view.py) of every grains.<step>.dump
of the run (written with -var dump_every N), one frame each in a fixed frame around the whole
channel, the time stamped, encoded by ffmpeg (Debian's ffmpeg) as an H.264 MP4 that browsers and
players open.

  flexnet film cases/demo/output --out cases/demo/output/film.mp4
"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from flexnet import side_view
from flexnet.dumps import last_snapshot, step_files
from flexnet.run_description import load
from flexnet.plotting import command_line, guarded, pyplot

FRAME_PIXELS = (1280, 720)   # even sizes, as H.264's 4:2:0 colours need


def grain_dumps(run):
    """The run's grains.<step>.dump files in step order."""
    return list(step_files(run, r"grains\.(\d+)\.dump").values())


def channel_frame(description, margin=0.1):
    """View limits (x0, x1, y0, y1) around the whole channel, up to the net's top plus 0.3 m."""
    top = description["gap_m"] + description["net_h_m"] + 0.3
    xs = np.array([0.0, description["x_catch_m"], 0.0, description["x_catch_m"]])
    zs = np.array([0.0, 0.0, top, top])
    hx, hz = side_view.to_view(xs, zs, description["slope_deg"])
    return hx.min() - margin, hx.max() + margin, hz.min() - margin, hz.max() + margin


def render_frames(run, folder):
    """One PNG per grains dump into folder (frame_0000.png, ...); returns how many."""
    description = load(run)
    limits = channel_frame(description)
    contact = side_view.first_contact(Path(run) / "timeseries.csv")
    plt = pyplot()
    dumps = grain_dumps(run)
    for k, path in enumerate(dumps):
        step, atoms = last_snapshot(path)
        t = step * description["dt_s"]
        since = "" if contact is None or t < contact else f", {t - contact:.2f} s after first contact"
        fig, ax = plt.subplots(figsize=(FRAME_PIXELS[0] / 100, FRAME_PIXELS[1] / 100), dpi=100)
        side_view.draw(ax, atoms, description, f"{Path(description['input']).parent.name}: t = {t:.2f} s{since}",
                       limits)
        fig.tight_layout()
        fig.savefig(Path(folder) / f"frame_{k:04d}.png", dpi=100)
        plt.close(fig)
    return len(dumps)


def encode(folder, out, fps):
    """The frames of folder as an MP4 (ffmpeg, libx264); raises naming ffmpeg's last words."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise RuntimeError("ffmpeg is not installed: apt-get install ffmpeg (or bash src_plugin/setup.sh --with film)")
    cmd = [ffmpeg, "-y", "-loglevel", "error", "-framerate", str(fps), "-i", str(Path(folder) / "frame_%04d.png"),
           "-vf", f"scale={FRAME_PIXELS[0]}:{FRAME_PIXELS[1]}", "-c:v", "libx264", "-pix_fmt", "yuv420p", str(out)]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"ffmpeg failed: {proc.stderr[-1000:]}")
    return out


def main(argv=None):
    parser = command_line(__doc__)
    parser.add_argument("run", type=Path, help="a barrier run's output folder (run with -var dump_every N)")
    parser.add_argument("--out", type=Path, required=True, help="the MP4 to write")
    parser.add_argument("--fps", type=float, default=10.0, help="frames per second (default 10)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        frames = render_frames(args.run, folder)
        if frames == 0:
            parser.error(f"{args.run}: no grains.<step>.dump: run the deck with -var dump_every N")
        encode(folder, args.out, args.fps)
    print(f"{args.out}: {frames} frames")
    return 0


if __name__ == "__main__":
    sys.exit(guarded(main))
