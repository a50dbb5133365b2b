"""Shared test fixtures: the repository root, the optional ../shared development set, a CLI invoker, the default
kitchen with a verifier at the 10 mm target."""

from __future__ import annotations

import sys
import traceback
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

SHARED = ROOT.parent / "shared"
SHARED_RECIPES = SHARED / "recipes"


@pytest.fixture
def shared_recipes() -> Path:
    """../shared/recipes, or skip: a user's clone does not have it."""
    if not (SHARED_RECIPES / "gold").is_dir():
        pytest.skip("../shared/recipes (the development set) is not beside this checkout")
    return SHARED_RECIPES


@pytest.fixture
def invoke():
    """Run the CLI in-process: invoke(args, exit_code=0) -> result; prints output when the code differs."""
    from click.testing import CliRunner

    from kitchen_planner.cli import main

    def run(args, exit_code=0, **kwargs):
        result = CliRunner().invoke(main, [str(a) for a in args], catch_exceptions=True, **kwargs)
        if result.exit_code != exit_code:
            detail = "".join(traceback.format_exception(*result.exc_info)) if result.exc_info else ""
            pytest.fail(f"exit code {result.exit_code}, expected {exit_code}\nstdout:\n{result.stdout}\n"
                        f"stderr:\n{result.stderr}\n{detail}")
        return result

    return run


@pytest.fixture(scope="module")
def kitchen():
    """(layout, verifier, scene) of the bundled default layout, the verifier checking at the kitchen's 10 mm target
    (the default margin); built once per test module."""
    from kitchen_planner.planning.clearance import KITCHEN_MARGIN_TARGET_M
    from kitchen_planner.planning.layout import load_layout
    from kitchen_planner.planning.scene import build_scene
    from kitchen_planner.verification import Verifier, VerifierSettings

    layout = load_layout(None)
    return layout, Verifier(layout, VerifierSettings(margin_m=KITCHEN_MARGIN_TARGET_M)), build_scene(layout)
