"""``python -m booster_sym`` runs the command line."""

import sys

from booster_sym.cli.app import main

sys.exit(main())
