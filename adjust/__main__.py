"""``python -m adjust``: the ``adjust`` command (:func:`adjust.cli.main`)."""

import sys

from adjust.cli import main

sys.exit(main())
