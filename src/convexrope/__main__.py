"""``python -m convexrope``: the command line."""

from .cli import main

main()
