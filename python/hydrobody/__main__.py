"""``python -m hydrobody`` is the ``hydrobody`` command."""

import sys

from hydrobody.cli import main

sys.exit(main())
