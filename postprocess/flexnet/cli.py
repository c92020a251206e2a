"""The `flexnet` command: one entry to every command of the package, as sub-commands.

  flexnet --help              the sub-commands, each with the first line of its own help
  flexnet NAME --help         a sub-command's options
  flexnet NAME ARGS...        runs it (the old script names, postprocess/<script>.py and the
                              runners in cases/ and calibration/, run the same code)

src_plugin/setup.sh makes it as .venv/bin/flexnet, in the checkout's own environment.
"""
import sys

from flexnet import launch

# sub-command: (the package's module that holds it, what it does)
COMMANDS = {
    "plot": ("barrier_plots", "P(t), deposition height, deflection and the net's loads of barrier runs"),
    "statistics": ("run_statistics", "the numbers of barrier runs, one row per run, with their intervals"),
    "crossings": ("crossings", "where the passing grains passed the net: under, through or over it"),
    "deposit": ("deposit_profile", "the final deposition wedge and where small and large grains sit"),
    "grading": ("grading", "the grading a barrier deck generated, beside Table 3"),
    "side": ("side_view", "a side view of a barrier run from a grains dump"),
    "front": ("front_view", "a front view of the net and the deposit from a grains dump"),
    "film": ("film", "a film of a barrier run from its grains dumps (needs ffmpeg)"),
    "scene": ("scene_vtk", "the scene of a barrier run as VTK files for ParaView"),
    "progress": ("progress", "a progress line for a barrier run in progress"),
    "forces": ("force_chains", "force chains and arches behind the net's openings (Fig. 12)"),
    "wedge": ("wedge_overlay", "the final wedges of several runs side by side (Fig. 10b)"),
    "openings": ("opening_plots", "how the net's openings changed shape at the end of a run"),
    "compare": ("compare_runs", "barrier runs against a reference run of the same case"),
    "settings": ("compare_settings", "two settings of a barrier case side by side, by their seeds"),
    "flexibility": ("flexibility", "runs of one case with different nets, compared seed by seed"),
    "parametric": ("parametric_plots", "the parametric study's plots and tables (Table 5)"),
    "table": ("paper_vs_ours", "the validation table, cases/paper_vs_ours.csv, from committed results"),
    "sweep": ("run_sweep", "runs the parametric study (cases/parametric) or a subset, resumable"),
    "advise": ("mesh_advisor", "the mesh size for a grading of your own"),
    "sensitivity": ("run_sensitivity", "runs the sensitivity study (cases/sensitivity), resumable"),
    "tornado": ("tornado", "a tornado chart of what moves P"),
    "calibrate": ("run_calibration", "runs the calibration suite (calibration/) or a part of it"),
    "repose": ("repose_angle", "the angle of repose of a sand pile from its dump (Section 3.1)"),
    "sliding": ("sliding_angle", "the column sliding test's angle from its record (Section 3.2)"),
    "net-tests": ("net_test_plots", "the wire mesh's tensile and punch tests: numbers and curves"),
    "rolling": ("plot_rolling", "the rolling case's plot against Eq. (3)"),
}


def usage():
    width = max(len(name) for name in COMMANDS)
    lines = ["usage: flexnet COMMAND [ARGS...]   (flexnet COMMAND --help for its options)", "", "commands:"]
    lines += [f"  {name:<{width}}  {what}" for name, (_, what) in COMMANDS.items()]
    return "\n".join(lines)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in COMMANDS:
        print(f"flexnet: no command {name!r} (flexnet --help lists them)", file=sys.stderr)
        return 2
    sys.argv[0] = f"flexnet {name}"   # argparse's prog, for the sub-command's --help and errors
    return launch.run(COMMANDS[name][0], rest, f"flexnet {name}")
