"""``python -m workbench.cli``: the ``design`` command."""
import sys

from workbench.cli.main import main

sys.exit(main())
