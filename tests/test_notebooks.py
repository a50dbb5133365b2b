"""The notebooks run top to bottom (shrunk by KITCHEN_PLANNER_NOTEBOOK_FAST=1) and are committed clean."""

from __future__ import annotations

from pathlib import Path

import pytest

import nbformat
import nbclient

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
SHARED = Path(__file__).resolve().parents[2] / "shared" / "recipes"


def _execute(name: str, monkeypatch, cwd: Path = NOTEBOOKS):
    monkeypatch.setenv("KITCHEN_PLANNER_NOTEBOOK_FAST", "1")
    notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
    client = nbclient.NotebookClient(notebook, timeout=600, kernel_name="python3",
                                     resources={"metadata": {"path": str(cwd)}})
    client.execute()
    return notebook


def _text(notebook) -> str:
    parts = []
    for cell in notebook.cells:
        for output in cell.get("outputs", []):
            if "text" in output:
                parts.append(output["text"])
            for key in ("text/plain", "text/markdown", "text/html"):
                if key in output.get("data", {}):
                    parts.append(output["data"][key])
    return "\n".join(parts)


@pytest.mark.parametrize("name", ["pancake.ipynb", "evaluation.ipynb"])
def test_notebooks_are_committed_with_outputs_cleared(name):
    notebook = nbformat.read(NOTEBOOKS / name, as_version=4)
    nbformat.validate(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None


def test_pancake_notebook_runs_from_recipe_to_codes(monkeypatch):
    notebook = _execute("pancake.ipynb", monkeypatch)
    text = _text(notebook)
    assert "ホットケーキ" in text
    assert "[add," in text and "[bake," in text  # tasks were printed
    assert "exact match:" in text


def test_evaluation_notebook_reports_or_skips(monkeypatch):
    notebook = _execute("evaluation.ipynb", monkeypatch)
    text = _text(notebook)
    if (SHARED / "gold").is_dir():
        assert "recipe exact match (%)" in text and "fast run: first 3 recipes only" in text
        images = [output for cell in notebook.cells for output in cell.get("outputs", [])
                  if "image/png" in output.get("data", {})]
        assert len(images) == 3
    else:
        assert "is absent: nothing to evaluate" in text


def test_evaluation_notebook_skips_with_a_message_without_the_shared_folder(monkeypatch, tmp_path):
    # run from a copy whose ../shared does not exist
    copy_root = tmp_path / "repo"
    (copy_root / "notebooks").mkdir(parents=True)
    (copy_root / "kitchen_planner").symlink_to(NOTEBOOKS.parent / "kitchen_planner")
    (copy_root / "vocab").symlink_to(NOTEBOOKS.parent / "vocab")
    notebook = _execute("evaluation.ipynb", monkeypatch, cwd=copy_root / "notebooks")
    assert "is absent: nothing to evaluate" in _text(notebook)
