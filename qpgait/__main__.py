"""``python -m qpgait``: the ``qpgait`` command."""

import sys

from qpgait.cli import main

sys.exit(main())
