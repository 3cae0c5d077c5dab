"""``python -m crosswind_cli.cli``: the ``cw`` command."""

from .app import main

main()
