"""``python3 -m kitchen_planner.cli``: the same command line as ``kitchen-planner``."""

from kitchen_planner.cli import main

main()
