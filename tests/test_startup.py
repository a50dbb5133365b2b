"""What `kitchen-planner analyze` loads at start-up (issue 9 item 4; speed itself is benchmarks/bench_startup.py).

A recipe data file is read without the JSON-LD and HTML readers' modules, planning's types are not created
for analysis, the phrase tables' ending tests are string tests equal to the regular expressions they
replace, the phrase tables' on-disk cache follows their content, the compiled index is decoded on use and
checked when read, and the console entry runs a plain ``analyze`` without click, printing what click would.
"""

from __future__ import annotations

import random
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from kitchen_planner.analysis.phrases import (CLOSING_MARKS, FINAL_PARTICLES, PhraseEnding, default_phrases,
                                              load_phrases, phrase_dir)

ROOT = Path(__file__).resolve().parents[1]

#: Modules the analysis of a recipe data (.txt) file has no use for.
NOT_FOR_TEXT = ("html", "html.parser", "kitchen_planner.analysis.html_blocks", "kitchen_planner.plan_types")


def _modules_after_analyze(recipe: Path) -> set[str]:
    probe = ("import sys; from kitchen_planner.cli import main\n"
             "try:\n    main(['analyze', sys.argv[1]])\nexcept SystemExit:\n    pass\n"
             "print(' '.join(sorted(sys.modules)))")
    completed = subprocess.run([sys.executable, "-c", probe, str(recipe)], capture_output=True, text=True,
                               cwd=ROOT, check=True)
    return set(completed.stdout.strip().splitlines()[-1].split())


def test_analysing_a_recipe_data_file_imports_no_html_parser_nor_planning_types():
    loaded = _modules_after_analyze(ROOT / "examples" / "pancake.txt")
    assert "kitchen_planner.analysis.pipeline" in loaded  # the probe did analyse
    assert not loaded & set(NOT_FOR_TEXT)
    assert not {m for m in loaded if m.startswith("kitchen_planner.cli.")}


def test_an_html_recipe_still_loads_the_html_reader():
    html_recipes = sorted((ROOT / "tests" / "data" / "devset").glob("*.html"))
    assert html_recipes
    loaded = _modules_after_analyze(html_recipes[0])
    assert {"html.parser", "kitchen_planner.analysis.html_blocks"} <= loaded


def test_planning_types_are_importable_from_types_as_the_same_classes():
    from kitchen_planner import plan_types, types
    from kitchen_planner.types import Plan, PlanSegment  # the import every planning module uses

    assert Plan is plan_types.Plan and PlanSegment is plan_types.PlanSegment
    for name in types.PLANNING_TYPES:
        assert getattr(types, name) is getattr(plan_types, name)
    with pytest.raises(AttributeError):
        types.NoSuchType  # noqa: B018


# -- the ending tests (comment endings, decisive comments, 〜を作る lines) ----------------------------


def _regex_it_replaces(phrases: tuple[str, ...]) -> re.Pattern:
    alternation = "|".join(re.escape(p) for p in phrases)
    return re.compile(rf"(?:{alternation})(?:{FINAL_PARTICLES})*[{re.escape(CLOSING_MARKS)}]*$")


@pytest.mark.parametrize("text, expected", [
    ("ごまを振っても美味しい。", True),
    ("美味しいですよ♪", True),  # final particles, then closing marks
    ("美味しいですね！！", True),
    ("美味しい\n", True),  # `$` before a final line break
    ("美味しい♪です", False),  # a particle after a closing mark
    ("美味しいものを作る", False),  # the phrase is not at the end
    ("", False),
])
def test_an_ending_test_decides_like_its_regular_expression(text, expected):
    ending = PhraseEnding(("美味しい", "おいしい"))
    assert ending.search(text) is expected
    assert bool(_regex_it_replaces(ending.phrases).search(text)) is expected


def test_the_ending_tests_of_every_phrase_table_agree_with_their_regular_expressions():
    """Random sentences built from the tables' own phrases, the particles, the closing marks and other text."""
    book = default_phrases()
    pieces = [*FINAL_PARTICLES.split("|"), *CLOSING_MARKS, "\n", "あ", "す", "で", "焼いて", "ですよ", "ー"]
    randomness = random.Random(20261217)
    checked = 0
    for table, meaning in (("comments", "ending"), ("comments", "decisive"), ("not_procedure", "dish"),
                           ("not_procedure", "end")):
        ending = book[table].ending_pattern(meaning)
        assert ending.phrases
        expected = _regex_it_replaces(ending.phrases)
        for _ in range(3000):
            phrase = randomness.choice(ending.phrases)
            parts = [randomness.choice(pieces) for _ in range(randomness.randint(0, 2))]
            if randomness.random() < 0.8:
                parts.append(phrase[randomness.randint(0, 1):])  # the phrase, or all of it but its first character
            parts += [randomness.choice(pieces) for _ in range(randomness.randint(0, 4))]
            text = "".join(parts)
            assert ending.search(text) == bool(expected.search(text)), (table, meaning, text)
            checked += 1
    assert checked == 12000


def test_an_ending_test_without_phrases_matches_like_the_empty_alternation():
    assert PhraseEnding(()).search("なんでも") and _regex_it_replaces(()).search("なんでも")


# -- the phrase tables' cache ---------------------------------------------------------------------------


@pytest.fixture
def copied(tmp_path):
    target = tmp_path / "phrases"
    shutil.copytree(phrase_dir(), target)
    return target


def test_the_phrase_cache_is_rebuilt_when_a_table_changes(copied, tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(cache))
    before = load_phrases(copied)
    assert len(list(cache.glob("phrases-*.pickle"))) == 1
    assert load_phrases(copied) == before  # read back (the same content, the same cache file)
    with (copied / "tips.tsv").open("a", encoding="utf-8") as handle:
        handle.write("ワンポイント\tlabel\ttips\tワンポイント：焼きすぎない\twritten for this test\n")
    after = load_phrases(copied)
    assert "ワンポイント" in after["tips"].patterns() and "ワンポイント" not in before["tips"].patterns()
    assert len(list(cache.glob("phrases-*.pickle"))) == 2


def test_the_phrase_tables_write_no_cache_when_it_is_off(copied, tmp_path, monkeypatch):
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", "off")
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert load_phrases(copied)["comments"].rows
    assert not (tmp_path / "xdg").exists()


# -- the ingredient list's rare line shapes, compiled only for a line that could be one ------------------


@pytest.mark.parametrize("name, example", [
    ("_TREE_MARK", "├ しょうゆ 大さじ1"),
    ("_BULLET", "・しょうゆ 大さじ1"),
    ("_DECORATED_HEADER", "―たれ―"),
    ("_LETTER_IN_BRACKETS", "(A) しょうゆ 大さじ1"),
    ("_MARK_IN_BRACKETS", "【☆】しょうゆ 大さじ1"),
])
def test_a_rare_line_pattern_is_skipped_only_for_lines_it_could_not_match(name, example):
    """The first characters a pattern is tried for are exactly those its regular expression can start
    with: the example line, with any other first character (every one of the BMP), does not match."""
    from kitchen_planner.analysis import reader

    rare = getattr(reader, name)
    assert rare.match(example)
    full = re.compile(rare._source)
    assert full.match(example)
    for point in range(1, 0x10000):
        character = chr(point)
        if 0xD800 <= point <= 0xDFFF or character in rare._first:
            continue
        assert full.match(character + example[1:]) is None, (name, character)  # in place of the first
        assert full.match(character + example) is None, (name, character)  # before the whole line


# -- the compiled index: decoded on use, checked when read ---------------------------------------------


@pytest.fixture(scope="module")
def default_index():
    from kitchen_planner.analysis.vocabulary import load_vocabulary

    return load_vocabulary()


def _written_and_read(vocabulary, path: Path):
    from kitchen_planner.analysis.vocabulary import _read_cached_index, _write_cached_index

    _write_cached_index(path, vocabulary)
    return _read_cached_index(path, vocabulary.directory)


def _answers(vocabulary, texts):
    from kitchen_planner.analysis.morphology import tokenize

    found = []
    for text in texts:
        found.append([(e.type, e.id) for e in vocabulary.lookup_word(text)])
        tokens = tokenize(text)
        keys, surfaces = [t.key for t in tokens], [t.surface for t in tokens]
        for start in range(len(tokens)):
            found.append((vocabulary.may_start_at(keys[start], surfaces[start]),
                          [(n, [(e.type, e.id) for e in entries]) for n, entries in
                           vocabulary.matches_at(keys, surfaces, start)]))
    return found


def test_an_index_read_from_its_cache_file_answers_as_the_one_written(default_index, tmp_path):
    """Every row's forms alone and run together in sentences, looked up and matched: the same entries."""
    from kitchen_planner.types import CodeType

    read = _written_and_read(default_index, tmp_path / "vocab-index-test.pickle")
    assert read is not None and read is not default_index and len(read) == len(default_index)
    forms = [form for _, entries in default_index.tables for entry in entries for form in (entry.word, *entry.variants)]
    randomness = random.Random(9)
    sentences = ["".join(randomness.choice(forms) for _ in range(3)) + "を入れる" for _ in range(300)]
    assert _answers(read, forms[::7] + sentences) == _answers(default_index, forms[::7] + sentences)
    for code_type in CodeType:
        assert read.entries(code_type) == default_index.entries(code_type)


def test_a_read_index_decodes_only_the_parts_a_lookup_needs(default_index, tmp_path):
    from kitchen_planner.analysis.vocabulary import ROW_BLOCK

    read = _written_and_read(default_index, tmp_path / "vocab-index-test.pickle")
    assert not read._opened and not any(read._blocks) and not any(read._made)  # nothing decoded yet
    (pot,) = [e for e in read.lookup_word("鍋") if e.word == "鍋"]
    assert set(read._opened) == {"鍋"}  # the spelling's shard, which is also its lemma key's
    assert len(read.shards) > 100
    rows = [number for number, entry in enumerate(read._made) if entry is not None]
    assert read._made[rows[0]] is pot
    assert [n for n, block in enumerate(read._blocks) if block is not None] == sorted({r // ROW_BLOCK for r in rows})


@pytest.mark.parametrize("damage", ["a byte changed", "truncated", "empty"])
def test_a_damaged_index_file_is_not_read(default_index, tmp_path, damage):
    """The shards are decoded later, on use: the whole file is checked (CRC-32) when it is read, so a
    changed byte anywhere means compiling afresh, never a wrong or undecodable shard mid-analysis."""
    from kitchen_planner.analysis.vocabulary import _read_cached_index

    path = tmp_path / "vocab-index-test.pickle"
    assert _written_and_read(default_index, path) is not None
    data = bytearray(path.read_bytes())
    if damage == "a byte changed":
        data[len(data) // 2] ^= 0x01
    elif damage == "truncated":
        data = data[:-1]
    else:
        data = bytearray()
    path.write_bytes(bytes(data))
    assert _read_cached_index(path, default_index.directory) is None


# -- the console entry (pyproject.toml [project.scripts]) -------------------------------------------------

CONSOLE = [sys.executable, "-c", "import sys; from kitchen_planner.console import main; sys.exit(main())"]
CLICK_GROUP = [sys.executable, "-c", "import sys; from kitchen_planner.cli import main; sys.exit(main())"]
PANCAKE = str(ROOT / "examples" / "pancake.txt")


def test_the_console_script_is_the_light_entry():
    text = (ROOT / "pyproject.toml").read_text(encoding="utf-8")
    assert 'kitchen-planner = "kitchen_planner.console:main"' in text


@pytest.mark.parametrize("arguments, expected", [
    (["analyze", "a.txt"], (("a.txt",), "tree", 1)),
    (["analyze", "a.txt", "b"], (("a.txt", "b"), "tree", 1)),
    (["analyze", "--format", "json", "a.txt"], (("a.txt",), "json", 1)),
    (["analyze", "a.txt", "--format=tree", "--jobs", "2"], (("a.txt",), "tree", 2)),
    (["analyze", "--jobs=0", "a.txt"], (("a.txt",), "tree", 0)),
    (["analyze"], None),  # no recipe: click's usage error
    (["analyze", "--help"], None),
    (["--help"], None),
    (["plan", "a.txt"], None),
    (["analyze", "--format", "xml", "a.txt"], None),
    (["analyze", "--format", "json", "--format", "tree", "a.txt"], None),  # repeated: click decides
    (["analyze", "--jobs", "-1", "a.txt"], None),
    (["analyze", "--jobs", "２", "a.txt"], None),  # a full-width digit: not an ASCII number
    (["analyze", "--jobs"], None),
    (["analyze", "--output-dir", "out", "a.txt"], None),
    (["analyze", "--scheduler", "tcp://x:1", "a.txt"], None),
    (["analyze", "--", "-a.txt"], None),
    (["analyze", "-"], None),
    (["analyze", "--form", "json", "a.txt"], None),
])
def test_only_a_plain_analyze_command_line_skips_click(arguments, expected):
    from kitchen_planner.console import plain_analyze_request

    assert plain_analyze_request(arguments) == expected


def _empty_and_mixed_folders(tmp_path: Path) -> tuple[Path, Path]:
    empty, mixed = tmp_path / "empty", tmp_path / "mixed"
    empty.mkdir()
    mixed.mkdir()
    for path in sorted((ROOT / "tests" / "data" / "devset").glob("*.txt"))[:2]:
        shutil.copyfile(path, mixed / path.name)
    (mixed / "notes.md").write_text("not a recipe\n", encoding="utf-8")
    (mixed / "broken.txt").write_bytes(b"\xff\xfe\x00broken")
    return empty, mixed


@pytest.mark.parametrize("case", ["tree", "json", "json=", "folder json", "folder tree", "missing", "one missing",
                                  "empty folder", "bad format", "negative jobs", "help", "no recipe"])
def test_the_console_entry_prints_what_the_click_group_prints(case, tmp_path):
    """The same stdout and stderr bytes and exit code, whether the plain path or click runs the command."""
    empty, mixed = _empty_and_mixed_folders(tmp_path)
    arguments = {"tree": ["analyze", PANCAKE], "json": ["analyze", "--format", "json", PANCAKE],
                 "json=": ["analyze", PANCAKE, "--format=json", "--jobs=1"],
                 "folder json": ["analyze", "--format", "json", str(mixed)], "folder tree": ["analyze", str(mixed)],
                 "missing": ["analyze", str(tmp_path / "none.txt")],
                 "one missing": ["analyze", str(tmp_path / "none.txt"), PANCAKE],
                 "empty folder": ["analyze", str(empty)], "bad format": ["analyze", "--format", "xml", PANCAKE],
                 "negative jobs": ["analyze", "--jobs", "-1", PANCAKE], "help": ["analyze", "--help"],
                 "no recipe": ["analyze"]}[case]
    plain = subprocess.run([*CONSOLE, *arguments], capture_output=True, cwd=ROOT, timeout=120)
    through_click = subprocess.run([*CLICK_GROUP, *arguments], capture_output=True, cwd=ROOT, timeout=120)
    assert (plain.returncode, plain.stdout, plain.stderr) == \
        (through_click.returncode, through_click.stdout, through_click.stderr)
    assert b"Traceback" not in plain.stderr
    if case in ("tree", "json", "json="):
        assert plain.returncode == 0 and plain.stdout
    if case in ("folder json", "folder tree", "one missing"):  # the readable recipes, then exit 1
        assert plain.returncode == 1 and plain.stdout and b"[E" in plain.stderr  # coded
    if case in ("missing", "empty folder"):
        assert plain.returncode == 1 and not plain.stdout and b"[E" in plain.stderr


def test_a_plain_analyze_imports_no_click_and_turns_the_collector_back_on():
    probe = ("import gc, sys\nfrom kitchen_planner.console import main\n"
             "code = main(['analyze', sys.argv[1]])\n"
             "print(code, 'click' in sys.modules, gc.isenabled(), gc.get_freeze_count() > 0)")
    completed = subprocess.run([sys.executable, "-c", probe, PANCAKE], capture_output=True, text=True, cwd=ROOT,
                               check=True)
    assert completed.stdout.strip().splitlines()[-1] == "0 False True True"


def test_a_command_for_click_runs_with_the_collector_on():
    probe = ("import gc, sys\nfrom kitchen_planner.console import main\n"
             "try:\n    main(['analyze', '--help'])\nexcept SystemExit as leaving:\n"
             "    print(leaving.code, 'click' in sys.modules, gc.isenabled())")
    completed = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, cwd=ROOT, check=True)
    assert completed.stdout.strip().splitlines()[-1] == "0 True True"


@pytest.mark.parametrize("jobs", ["1", "2"])
def test_ctrl_c_in_a_plain_analyze_exits_130_with_one_line(tmp_path, jobs):
    import os
    import signal
    import time

    recipes = tmp_path / "recipes"
    recipes.mkdir()
    for copy in range(120):
        for path in sorted((ROOT / "tests" / "data" / "devset").glob("*.txt")):
            shutil.copyfile(path, recipes / f"{copy:03d}-{path.name}")
    process = subprocess.Popen([*CONSOLE, "analyze", "--jobs", jobs, str(recipes)], stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, cwd=ROOT, start_new_session=True)
    try:
        time.sleep(3.0)  # past start-up, in the middle of the batch
        assert process.poll() is None, "the batch finished before the interrupt: make it larger"
        os.killpg(process.pid, signal.SIGINT)  # as a terminal does: the whole process group
        _, stderr = process.communicate(timeout=60)
    finally:
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
    assert process.returncode == 130, stderr.decode()
    assert stderr.decode("utf-8").splitlines() == ["[E903] interrupted (Ctrl-C); no output file was changed"]
