"""``python -m heundisk``: the command line."""

from .cli import main

raise SystemExit(main())
