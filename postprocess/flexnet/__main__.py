"""python -m flexnet: the flexnet command."""
import sys

from flexnet.cli import main

sys.exit(main())
