"""`python -m scoursph ...`: the command line of scoursph.cli."""
import sys

from .cli import main

sys.exit(main())
