"""liggghts-flexnet's Python package: every command of the `flexnet` command line
(flexnet/cli.py maps each sub-command to its module here) and what they share, among them:

  flexnet.paper            the paper's Tables 1-5 and measured values, typed once
  flexnet.decks            a deck's variables as LIGGGHTS sets them, a barrier run's end time
  flexnet.runs             running lmp_auto (the mpirun prefix, -var arguments, logs), a run's
                           restart state and wall time, progress lines
  flexnet.run_description  the run.json a barrier deck writes next to its outputs
  flexnet.dumps            LIGGGHTS's text dumps as DataFrames
  flexnet.stats            means with Student's t intervals (scipy.stats); flexnet.pairing
                           paired against unpaired differences
  flexnet.files            files written whole or not at all
  flexnet.plotting         a headless pyplot, one way to save a figure and to end on bad input
  flexnet.launch           starting a command, one line when a Python lacks what it needs

src_plugin/setup.sh links this folder into the checkout's own environment (.venv/); the
scripts under the old names (postprocess/*.py, the runners in cases/ and calibration/) put
their own checkout's postprocess/ first on the path and run one command each.
"""
