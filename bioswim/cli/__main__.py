"""`python -m bioswim.cli ...`: the `bioswim` command."""

import sys

from bioswim.cli import main

sys.exit(main())
