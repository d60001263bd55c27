"""``python -m manoa`` runs the ``manoa`` command line."""

import sys

from .cli import main

sys.exit(main())
