"""Reading a folder of fixture pages against its expected.json (tests/test_reader13.py, tests/test_reader14.py).

expected.json holds, for each page, what it should read as (name, ingredients as [name, amount, groups], steps,
and where given sections and description) or, for a page to refuse, its error code, a phrase of the message and
where given the line.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from kitchen_planner.analysis.reader import read_recipe
from kitchen_planner.errors import RecipeError

COMPARED = ("name", "ingredients", "steps", "sections", "description")


def expectations(pages: Path) -> dict:
    return json.loads((pages / "expected.json").read_text(encoding="utf-8"))


def reading(recipe) -> dict:
    """What a recipe read as, in expected.json's terms."""
    return {"name": recipe.name,
            "ingredients": [[i.name, i.quantity.text if i.quantity else None, list(i.groups)]
                            for i in recipe.ingredients],
            "steps": [s.text for s in recipe.steps],
            "sections": [s.section for s in recipe.steps],
            "description": recipe.description}


def verdict(pages: Path, expected: dict, name: str) -> tuple[str, str]:
    """(read | refused | misread, what differs) of page NAME of PAGES against its entry of EXPECTED; a refusal is
    as expected when its code, message phrase, file name and (where expected gives one) line are."""
    wanted = expected[name]
    try:
        recipe = read_recipe(pages / name)
    except RecipeError as error:
        refused_so = ("error" in wanted and error.code == wanted["error"] and wanted["says"] in str(error)
                      and str(pages / name) in str(error) and error.line == wanted.get("line", error.line))
        return ("read", "") if refused_so else ("refused", f"{error} (line {error.line})")
    if "error" in wanted:
        return "misread", f"read, but should be refused with {wanted['error']}"
    found = reading(recipe)
    differs = [key for key in COMPARED if key in wanted and found[key] != wanted[key]]
    return ("misread", "; ".join(f"{k}: {found[k]!r}" for k in differs)) if differs else ("read", "")


def print_counts(pages: Path, expected: dict) -> None:
    """Each page's verdict, then how many are read, refused and misread."""
    counts: dict[str, int] = {}
    for page in sorted(expected):
        result, detail = verdict(pages, expected, page)
        counts[result] = counts.get(result, 0) + 1
        print(f"{result:8} {page}  {detail[:300]}")
    print(" ".join(f"{k} {v}" for k, v in sorted(counts.items())), f"of {len(expected)}")
    sys.exit(0)


def fixture_page_tests(pages: Path):
    """The two tests of a fixture folder, to bind at a test module's top level: each page reads as its
    expected.json entry says, and every page has an entry."""
    expected = expectations(pages)

    @pytest.mark.parametrize("name", sorted(expected))
    def test_fixture_page_reads_as_expected(name):
        result, detail = verdict(pages, expected, name)
        assert result == "read", detail

    def test_every_fixture_page_has_an_expectation():
        assert {p.name for p in pages.iterdir() if p.name not in ("README.md", "expected.json")} == set(expected)

    return test_fixture_page_reads_as_expected, test_every_fixture_page_has_an_expectation
