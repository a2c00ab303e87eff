import sys

from overcooked_pz.cli import main

sys.exit(main())
