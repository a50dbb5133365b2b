"""Motion planning with Drake (the paper's Fig. 1, lower half).

Drake is imported only inside this subpackage, and only by the modules that need it:
``layout`` (reading kitchen layouts) is Drake-free; ``scene`` (plant, collision checker, named
frames) and ``viewer`` (Meshcat animation) import pydrake.  Import the modules directly, e.g.
``from kitchen_planner.planning.scene import build_scene``; this package imports nothing.
"""
