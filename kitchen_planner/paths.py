"""Where the package's data lives: the motion code database ``vocab/`` and the models ``models/``.

Both sit beside the package in a checkout (install with ``pip install -e .``).
``$KITCHEN_PLANNER_VOCAB`` points the whole toolkit (analysis and planning alike) at another database.
"""

from __future__ import annotations

import os
from pathlib import Path

REPOSITORY_ROOT = Path(__file__).resolve().parents[1]
MODELS_DIR = REPOSITORY_ROOT / "models"
SDF_DIR = MODELS_DIR / "sdf"
CONTROLLER_DIR = MODELS_DIR / "controller"


def default_vocab_dir() -> Path:
    """``$KITCHEN_PLANNER_VOCAB`` or the repository's ``vocab/``."""
    override = os.environ.get("KITCHEN_PLANNER_VOCAB")
    if override:
        return Path(override)
    return REPOSITORY_ROOT / "vocab"
