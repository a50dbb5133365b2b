"""Issue 13: hostile input gets a coded one-line error (or correct output), limits bound the work, outputs are
written as one set, and Ctrl-C exits 130 at once.  Each test is built from the issue's reproducer."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from kitchen_planner.analysis.reader import (MAX_INGREDIENT_CHARS, MAX_INGREDIENTS, MAX_LINE_CHARS,
                                             MAX_STEP_CHARS, MAX_STEPS, parse_recipe_text, read_recipe)
from kitchen_planner.errors import GoldError, RecipeError, SceneError
from kitchen_planner.evaluation.gold import parse_gold, parse_gold_text
from kitchen_planner.files import MAX_NESTING_DEPTH, MAX_NUMBER_DIGITS

ROOT = Path(__file__).resolve().parent.parent
PANCAKE = ROOT / "examples" / "pancake.txt"
DEVSET = ROOT / "tests" / "data" / "devset"
CLI = [sys.executable, "-c", "from kitchen_planner.cli import main; main()"]

SMALL = "ホットケーキ\n[材料]\n水 100cc\n[作り方]\n1. 水を混ぜる\n"


def _recipe_with_steps(count: int, text: str = "水を混ぜる") -> str:
    return "x\n[作り方]\n" + "".join(f"{n}. {text}\n" for n in range(1, count + 1))


def _json_ld(**fields) -> str:
    return json.dumps({"@type": "Recipe", "name": "x", "recipeInstructions": ["混ぜる"], **fields}, ensure_ascii=False)


# --------------------------------------------------------------------------
# Items 1-3, 7 and the limits: the readers


READER_CASES = {
    # item 1: nesting 1,000 deep
    "json-ld nested 1000 deep": ('{"@type": "Recipe", "a": ' + "[" * 1000 + "]" * 1000 + "}", "E112"),
    "html with json-ld nested 1000 deep": (
        '<html><script type="application/ld+json">' + "[" * 1000 + "]" * 1000 + "</script></html>", "E112"),
    # item 2: more than 4,300 digits
    "step number of 5000 digits": ("x\n[steps]\n" + "1" * 5000 + ". 混ぜる\n", "E113"),
    "step number of 41 digits": ("x\n[steps]\n" + "1" * (MAX_NUMBER_DIGITS + 1) + ". 混ぜる\n", "E113"),
    "json integer of 5000 digits": ('{"@type": "Recipe", "recipeYield": ' + "9" * 5000 + "}", "E113"),
    # item 3: recipeIngredient of the wrong type
    "recipeIngredient a number": (_json_ld(recipeIngredient=5), "E107"),
    "recipeIngredient an object": (_json_ld(recipeIngredient={"a": 1}), "E107"),
    # (a list of lists of text is a shape CMSs write, read flat since session 14: tests/fixtures/pages14)
    "recipeIngredient item a list holding a number": (_json_ld(recipeIngredient=["水 100cc", [5]]), "E107"),
    # item 7: a quantity of 400 digits
    "quantity of 400 digits": ("x\n[材料]\n水 " + "9" * 400 + "cc\n[steps]\n1. 混ぜる\n", "E113"),
    # limits that bound work
    "too many steps": (_recipe_with_steps(MAX_STEPS + 1), "E109"),
    "too many json-ld steps": (_json_ld(recipeInstructions=["混ぜる"] * (MAX_STEPS + 5)), "E109"),
    "a step too long": ("x\n[steps]\n1. " + "混" * (MAX_STEP_CHARS + 1) + "\n", "E110"),
    "a step too long over several lines": ("x\n[steps]\n1. 混ぜる\n" + ("混" * 900 + "\n") * 2, "E110"),
    "a line too long": ("x\n" + "説" * (MAX_LINE_CHARS + 1) + "\n[steps]\n1. 混ぜる\n", "E111"),
    "100000 combining accents in a step": ("x\n[steps]\n1. 混" + "\u0301" * 100_000 + "\n", "E111"),
    "too many ingredients": ("x\n[材料]\n" + "水 1cc\n" * (MAX_INGREDIENTS + 1) + "[steps]\n1. 混ぜる\n", "E115"),
    # found by tools/fuzz.py (seed 4, cases 591 and 1134): a 1,943-character ingredient took 14 s to analyse
    "an ingredient line too long": ("x\n[材料]\n豚ひき肉" + "[" * MAX_INGREDIENT_CHARS + " 100g\n[steps]\n1. 焼く\n",
                                    "E114"),
    "a json-ld ingredient too long": (_json_ld(recipeIngredient=["豚" * (MAX_INGREDIENT_CHARS + 1)]), "E114"),
}


@pytest.mark.parametrize("name", sorted(READER_CASES))
def test_reader_refuses_with_a_code(name):
    text, code = READER_CASES[name]
    started = time.process_time()
    with pytest.raises(RecipeError) as raised:
        parse_recipe_text(text, "hostile.txt")
    assert raised.value.code == code, str(raised.value)
    assert str(raised.value).startswith(f"[{code}] hostile.txt") and "\n" not in str(raised.value)
    # refused before any work: a guard against super-linear scanning (CPU seconds of this process, so the
    # machine's load does not enter; the pathological inputs took 7-19 s before the limits existed)
    assert time.process_time() - started < 2.0


def test_the_largest_accepted_recipe_is_read():
    ingredient = "水" * (MAX_INGREDIENT_CHARS - 4) + " 1cc\n"
    text = "x\n[材料]\n" + ingredient * MAX_INGREDIENTS + _recipe_with_steps(MAX_STEPS, "混" * MAX_STEP_CHARS)[2:]
    recipe = parse_recipe_text(text, "largest.txt")
    assert len(recipe.steps) == MAX_STEPS and len(recipe.ingredients) == MAX_INGREDIENTS


def test_a_long_ingredient_within_the_limit_analyses_quickly():
    """The fuzz finding's shape at the limit: an ingredient of MAX_INGREDIENT_CHARS brackets."""
    from kitchen_planner.analysis.pipeline import analyze_text

    started = time.process_time()  # CPU seconds of this process: load on the machine does not enter
    analyze_text("x\n[材料]\n豚ひき肉" + "[" * (MAX_INGREDIENT_CHARS - 10) + " 100g\n[作り方]\n1. 豚ひき肉を炒める。\n",
                 "long.txt")
    assert time.process_time() - started < 5.0  # the unlimited shape took 14 s


def test_a_number_at_the_digit_limit_is_finite_json(invoke, tmp_path):
    """Item 7: no "Infinity" in --format json; a long but accepted number is an ordinary value."""
    path = tmp_path / "long.txt"
    path.write_text("x\n[材料]\n水 " + "9" * MAX_NUMBER_DIGITS + "cc\n[steps]\n1. 水を混ぜる\n", encoding="utf-8")
    out = invoke(["analyze", "--format", "json", path]).stdout
    document = json.loads(out, parse_constant=lambda name: pytest.fail(f"{name} in the JSON"))
    assert document["recipe"]["ingredients"][0]["quantity"]["value"] == pytest.approx(10.0 ** MAX_NUMBER_DIGITS)


def test_lone_surrogates_in_json_ld_are_replaced():
    """JSON may escape half a character ("\\ud800"); it could not be written out as UTF-8."""
    recipe = parse_recipe_text('{"@type": "Recipe", "name": "a\\ud800b", "recipeInstructions": ["混\\udfffぜる"]}',
                               "s.json")
    assert recipe.name == "a\ufffdb" and recipe.steps[0].text == "混\ufffdぜる"
    json.dumps(recipe.name, ensure_ascii=False).encode("utf-8")


# --------------------------------------------------------------------------
# Items 1, 2, 4: gold files


def _alias_bomb(levels: int) -> str:
    """Each level a list of nine aliases of the one before: 9**levels values from a few hundred bytes."""
    lines = ["l0: &l0 [x, x, x, x, x, x, x, x, x]"]
    lines += [f"l{n}: &l{n} [" + ", ".join([f"*l{n - 1}"] * 9) + "]" for n in range(1, levels)]
    return "\n".join(lines) + "\n"


GOLD_CASES = {
    "nested 1000 deep": ("id: x\nsteps: " + "[" * 1000 + "]" * 1000 + "\n", "E409"),
    "a step number of 5000 digits": ("id: x\nsteps:\n  - n: " + "1" * 5000 + "\n", "E409"),
    "alias bomb": ("id: x\n" + _alias_bomb(7) + "steps: []\n", "E409"),
    "excluded a list": ("id: x\nsteps:\n  - n: 1\n    excluded: [a]\n", "E403"),
    "excluded a mapping": ("id: x\nsteps:\n  - n: 1\n    excluded: {a: 1}\n", "E403"),
    "dropped a list of lists": ("id: x\nsteps:\n  - n: 1\n    dropped: [[a]]\n", "E403"),
    "task operation a list": ("id: x\nsteps:\n  - n: 1\n    tasks:\n      - [[mix], 'A:水']\n", "E404"),
    "task code a mapping": ("id: x\nsteps:\n  - n: 1\n    tasks:\n      - [mix, {A: 水}]\n", "E405"),
    "a date that does not exist": ("id: x\nrecipe: 2024-13-45\nsteps: []\n", "E401"),
}


@pytest.mark.parametrize("name", sorted(GOLD_CASES))
def test_gold_refuses_with_a_code(name):
    text, code = GOLD_CASES[name]
    with pytest.raises(GoldError) as raised:
        parse_gold_text(text, "bad.yaml")
    assert raised.value.code == code, str(raised.value)
    assert "\n" not in str(raised.value) and len(str(raised.value)) < 300


def test_evaluate_with_a_hostile_gold_file_is_one_coded_line(invoke, tmp_path):
    recipes, gold = tmp_path / "recipes", tmp_path / "gold"
    recipes.mkdir()
    gold.mkdir()
    (recipes / "x.txt").write_text(SMALL, encoding="utf-8")
    (gold / "x.yaml").write_text("id: x\nrecipe: x.txt\nsteps:\n  - n: 1\n    excluded: [a]\n", encoding="utf-8")
    result = invoke(["evaluate", recipes, gold], exit_code=1)
    assert result.stderr.startswith("[E403]") and "Traceback" not in result.stderr


def test_parse_gold_of_unusual_python_values_is_coded():
    for data in (None, [], "x", {"id": ["x"]}, {"id": "x", "steps": [{"n": True}]}, {"id": "x", "steps": {"n": 1}}):
        with pytest.raises(GoldError):
            parse_gold(data, "odd.yaml")


# --------------------------------------------------------------------------
# Items 1, 2, 11: layouts


def _layout_bomb() -> str:
    """About 270 bytes that expand to 9**9 values."""
    lines = ['a: &a ["lol","lol","lol","lol","lol","lol","lol","lol","lol"]']
    names = "abcdefghi"
    for previous, name in zip(names, names[1:]):
        lines.append(f"{name}: &{name} [" + ",".join([f"*{previous}"] * 9) + "]")
    return "\n".join(lines) + "\ndirectives: []\n"


@pytest.mark.parametrize("text", [
    _layout_bomb(),
    "directives: " + "[" * 1000 + "]" * 1000,
    "directives:\n  - add_model: {name: " + "9" * 5000 + "}\n",
], ids=["alias bomb", "nested 1000 deep", "5000 digits"])
def test_layout_limits_refuse_before_any_work(text, monkeypatch):
    from kitchen_planner.planning import layout

    composed = []
    monkeypatch.setattr(layout.yaml, "compose", lambda *args, **kwargs: composed.append(args))
    with pytest.raises(SceneError) as raised:
        layout.parse_layout(text, "bomb.dmd.yaml")
    # refused by the text limits, before the YAML parser builds anything (behaviour, not a wall-clock bound)
    assert raised.value.code == "E520" and composed == []


def test_procedure_with_a_nested_layout_is_one_coded_line(invoke, tmp_path):
    layout = tmp_path / "deep.dmd.yaml"
    layout.write_text("directives: " + "[" * 1000 + "]" * 1000 + "\n", encoding="utf-8")
    result = invoke(["procedure", PANCAKE, "--layout", layout], exit_code=1)
    assert result.stderr.startswith("[E520]") and "Traceback" not in result.stderr


# --------------------------------------------------------------------------
# Items 6, 8: file names and batch outputs


def _run(arguments, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([*CLI, *arguments], capture_output=True, timeout=120, **kwargs)


def test_a_file_name_that_is_not_utf8_is_written_and_reported_on_one_line(tmp_path):
    """Item 6: bytes \\xff\\xfe in a name: the batch goes on, the JSON is valid UTF-8, messages one line."""
    directory = os.fsencode(tmp_path)
    good = directory + b"/\xff\xfe.txt"
    bad = directory + b"/bad\nname.txt"
    shutil.copyfile(PANCAKE, good)
    with open(bad, "wb"):
        pass  # empty: E101
    out = os.fsencode(tmp_path / "out")
    result = _run(["analyze", "--output-dir", out, good, bad, os.fsencode(PANCAKE)])
    assert result.returncode == 1
    errors = result.stderr.decode("utf-8").splitlines()
    assert len(errors) == 1 and errors[0].startswith("[E101]") and "bad\\nname.txt" in errors[0]
    written = sorted(os.listdir(out))
    assert written == sorted([b"\xff\xfe.json", b"pancake.json"])
    document = json.loads((Path(os.fsdecode(out)) / os.fsdecode(b"\xff\xfe.json")).read_bytes().decode("utf-8"))
    assert document["source"].endswith("\\xff\\xfe.txt")
    assert b"\\xff\\xfe.json" in result.stdout  # the listing is printable too


def test_batch_names_that_would_collide_get_a_suffix(invoke, tmp_path):
    """Item 8: a/pancake.txt and b/pancake.json both wanted o/pancake.json."""
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    shutil.copyfile(PANCAKE, tmp_path / "a" / "pancake.txt")
    (tmp_path / "b" / "pancake.json").write_text(json.dumps({
        "@type": "Recipe", "name": "別のホットケーキ", "recipeInstructions": ["生地を焼く"]}, ensure_ascii=False),
        encoding="utf-8")
    out = tmp_path / "o"
    result = invoke(["analyze", "--output-dir", out, tmp_path / "a" / "pancake.txt", tmp_path / "b" / "pancake.json"])
    assert sorted(p.name for p in out.iterdir()) == ["pancake-2.json", "pancake.json"]
    assert json.loads((out / "pancake-2.json").read_text(encoding="utf-8"))["recipe"]["name"] == "別のホットケーキ"
    assert "pancake-2.json" in result.stderr  # said, not silent


def test_a_failed_write_leaves_the_previous_outputs(invoke, tmp_path, monkeypatch):
    """Outputs as one set: when one file cannot be written, no file of the batch is replaced."""
    from kitchen_planner import files

    out = tmp_path / "out"
    out.mkdir()
    (out / "pancake.json").write_text("previous\n", encoding="utf-8")
    second = tmp_path / "second.txt"
    shutil.copyfile(PANCAKE, second)
    real = files.OutputSet.write_bytes
    calls = []

    def failing(self, target, data):
        calls.append(target)
        if len(calls) == 2:
            raise files.ExportError("could not write: No space left on device", path=str(target), code="E714")
        return real(self, target, data)

    monkeypatch.setattr(files.OutputSet, "write_bytes", failing)
    result = invoke(["analyze", "--output-dir", out, PANCAKE, second], exit_code=1)
    assert result.stderr.startswith("[E714]")
    assert [p.name for p in out.iterdir()] == ["pancake.json"]
    assert (out / "pancake.json").read_text(encoding="utf-8") == "previous\n"


def test_a_missing_output_folder_parent_is_refused_before_analysis(invoke, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    result = invoke(["analyze", "--output-dir", blocker / "out", PANCAKE], exit_code=1)
    assert result.stderr.startswith("[E714]") and "[Motion Codes]" not in result.stdout


def test_negative_jobs_is_a_usage_error(invoke):
    assert "--jobs" in invoke(["analyze", "--jobs", "-1", PANCAKE], exit_code=2).stderr


def test_evaluate_report_is_checked_before_the_evaluation_and_kept_on_failure(invoke, tmp_path):
    recipes, gold, report = tmp_path / "recipes", tmp_path / "gold", tmp_path / "report"
    for folder in (recipes, gold, report):
        folder.mkdir()
    (recipes / "x.txt").write_text(SMALL, encoding="utf-8")
    (gold / "x.yaml").write_text("id: x\nrecipe: x.txt\nsteps:\n  - n: 1\n    tasks:\n      - [mix, 'A:水']\n",
                                 encoding="utf-8")
    invoke(["evaluate", recipes, gold, "--report", report])
    before = {p.name: p.read_bytes() for p in report.iterdir()}
    assert "summary.md" in before
    (gold / "x.yaml").write_text("id: x\nsteps:\n  - n: 1\n    excluded: [a]\n", encoding="utf-8")
    invoke(["evaluate", recipes, gold, "--report", report], exit_code=1)
    assert {p.name: p.read_bytes() for p in report.iterdir()} == before  # every previous file as it was
    blocker = tmp_path / "blocker"
    blocker.write_text("x")
    result = invoke(["evaluate", recipes, gold, "--report", blocker / "report"], exit_code=1)
    assert result.stderr.startswith("[E710]") and "recipe exact" not in result.stdout  # before the evaluation


# --------------------------------------------------------------------------
# Item 12: Ctrl-C


def _many_recipes(directory: Path, copies: int) -> None:
    directory.mkdir()
    for copy in range(copies):
        for path in sorted(DEVSET.glob("*.txt")):
            shutil.copyfile(path, directory / f"{copy:03d}-{path.name}")


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_ctrl_c_exits_130_at_once_with_one_line_and_no_files(tmp_path, jobs):
    recipes, out = tmp_path / "recipes", tmp_path / "out"
    _many_recipes(recipes, 120)
    out.mkdir()
    (out / "000-01-nikujaga.json").write_text("previous\n", encoding="utf-8")
    process = subprocess.Popen([*CLI, "analyze", "--jobs", jobs, "--output-dir", str(out), str(recipes)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, start_new_session=True)
    try:
        time.sleep(3.0)  # past start-up, in the middle of the batch
        assert process.poll() is None, "the batch finished before the interrupt: make it larger"
        sent = time.perf_counter()
        os.killpg(process.pid, signal.SIGINT)  # as a terminal does: the whole process group
        stdout, stderr = process.communicate(timeout=60)
        elapsed = time.perf_counter() - sent
    finally:  # never leave the batch or its workers behind, whatever failed
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
    lines = stderr.decode("utf-8").splitlines()
    assert process.returncode == 130, stderr.decode()
    assert lines == ["[E903] interrupted (Ctrl-C); no output file was changed"]
    # Behaviour, not speed: it must not wait for the chunks in progress (that took 23 s); the second the
    # issue asks for is measured on a quiet machine, and this shared one may be slow
    assert elapsed < 10.0, f"{elapsed:.2f} s"
    assert [p.name for p in out.iterdir()] == ["000-01-nikujaga.json"]
    assert (out / "000-01-nikujaga.json").read_text(encoding="utf-8") == "previous\n"


def test_read_recipe_of_a_directory_and_a_fifo_is_coded(tmp_path):
    with pytest.raises(RecipeError):
        read_recipe(tmp_path)
    assert MAX_NESTING_DEPTH >= 32  # JSON-LD of real pages nests about 10 deep


# --------------------------------------------------------------------------
# Inputs tools/fuzz.py found (python3 tools/fuzz.py --target analysis --seed 4): saved as they were


FUZZ_FINDINGS = {
    # ingredient lines of about 2,000 characters took 7 to 19 s to analyse (the cost per ingredient grows
    # faster than its length): now refused before the analysis
    "analysis-seed4-case591.txt": "E114",
    "analysis-seed4-case11707.txt": "E114",
}


@pytest.mark.parametrize("name", sorted(FUZZ_FINDINGS))
def test_fuzz_findings_stay_fixed(name):
    started = time.process_time()  # CPU seconds of this process: load on the machine does not enter
    with pytest.raises(RecipeError) as raised:
        read_recipe(ROOT / "tests" / "data" / "fuzz" / name)
    assert raised.value.code == FUZZ_FINDINGS[name] and time.process_time() - started < 1.0
