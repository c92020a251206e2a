"""What the project's drivers and postprocessing scripts share, imported as `flexnet`:

  flexnet.paper            the paper's Tables 1-5 and measured values, typed once
  flexnet.decks            a deck's variables as LIGGGHTS sets them, a barrier run's end time
  flexnet.runs             running lmp_auto (the mpirun prefix, -var arguments, logs), a run's
                           restart state and wall time, progress lines
  flexnet.run_description  the run.json a barrier deck writes next to its outputs
  flexnet.stats            means with Student's t intervals (scipy.stats)

src_plugin/setup.sh makes it importable from anywhere (a .pth file naming postprocess/ in the
Python's site-packages); scripts in postprocess/ find it next to them.
"""
