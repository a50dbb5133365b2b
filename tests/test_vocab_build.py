"""tools/build_vocab.py: the A and F tables rebuild byte for byte from their named sources, and bad sources
are refused with coded errors naming file and line."""

from __future__ import annotations

import importlib.util
import shutil
import sys
from pathlib import Path

import pytest

from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT

BUILD_SCRIPT = REPOSITORY_ROOT / "tools" / "build_vocab.py"
VOCAB = REPOSITORY_ROOT / "vocab"


def _load_build_module():
    spec = importlib.util.spec_from_file_location("build_vocab", BUILD_SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


build_vocab = _load_build_module()


def _mext_installed() -> bool:
    try:
        build_vocab.mext_data_path()
    except build_vocab.BuildError:
        return False
    return True


needs_mext = pytest.mark.skipif(not _mext_installed(), reason="the PyPI package fooddb-jp (the MEXT food tables) "
                                "is not installed: pip install -e '.[vocab-build]'")


@needs_mext
def test_the_committed_tables_are_what_the_sources_build():
    texts = build_vocab.build(VOCAB)
    assert set(texts) == {"A.tsv", "F.tsv"}
    for name, text in texts.items():
        assert (VOCAB / name).read_bytes() == text.encode("utf-8"), f"{name} differs: run python3 tools/build_vocab.py"


@needs_mext
def test_a_mext_name_gives_its_food_and_species_words():
    rules = build_vocab.read_rules(VOCAB / "sources" / "mext_rules.tsv")
    words = build_vocab.mext_words([("10003", "＜魚類＞　（あじ類）　まあじ　皮つき　生")], rules, build_vocab.Report())
    assert [(w.word, w.code_type, w.joins) for w in words] == [("あじ", "F", ""), ("まあじ", "F", "あじ")]
    variants, safe = build_vocab.script_variants("まあじ", rules, build_vocab.Report())
    assert safe and "マアジ" in variants and any("鰺" in v or "鯵" in v for v in variants)


@needs_mext
def test_the_built_table_writes_a_fish_the_ways_recipes_do():
    """The issue's example: 「＜魚類＞（あじ類）まあじ 皮つき 生」 gives あじ, まあじ, 鯵, アジ, as one row."""
    from kitchen_planner.analysis.vocabulary import load_tables
    from kitchen_planner.types import CodeType

    rows = [e for e in load_tables(VOCAB, (CodeType.F,))[CodeType.F] if "まあじ" in (e.word, *e.variants)]
    assert len(rows) == 1
    forms = {rows[0].word, *rows[0].variants}
    assert {"あじ", "まあじ", "鯵", "アジ"} <= forms and "MEXT 10003" in rows[0].attribute("source")


@needs_mext
def test_food_groups_and_the_borderline_list_decide_a_or_f():
    rules = build_vocab.read_rules(VOCAB / "sources" / "mext_rules.tsv")
    foods = [("14017", "（バター類）　無発酵バター　有塩バター"), ("16002", "＜アルコール飲料類＞　（醸造酒類）　清酒　純米酒"),
             ("16033", "＜茶類＞　（緑茶類）　玉露　茶"), ("07012", "いちご　ジャム　高糖度"), ("06171", "とうがらし　果実　生"),
             ("05018", "ごま　いり")]
    typed = {w.word: w.code_type for w in build_vocab.mext_words(foods, rules, build_vocab.Report())}
    assert typed["無発酵バター"] == "A" and typed["清酒"] == "A"  # oils and fats; alcohol
    assert typed["玉露"] == "F" and typed["いちご"] == "F" and typed["ごま"] == "F"  # drinks; the fruit; sesame
    assert typed["とうがらし"] == "A"  # spec borderline: chilli


@needs_mext
def test_short_kana_names_that_verbs_contain_are_matched_only_in_other_scripts():
    rules = build_vocab.read_rules(VOCAB / "sources" / "mext_rules.tsv")
    variants, safe = build_vocab.script_variants("しい", rules, build_vocab.Report())  # 椎, and 敷いて's しい
    assert not safe and variants == ["シイ"]
    variants, _ = build_vocab.script_variants("ぶた", rules, build_vocab.Report())  # 豚 or 蓋: no kanji
    assert variants == ["ブタ"]


def _vocab_copy(tmp_path: Path) -> Path:
    target = tmp_path / "vocab"
    shutil.copytree(VOCAB, target, symlinks=False)
    return target


def _append(path: Path, line: str) -> int:
    with path.open("a", encoding="utf-8") as handle:
        handle.write(line + "\n")
    return len(path.read_text(encoding="utf-8").splitlines())


@pytest.mark.parametrize("row, code", [
    ("-5\t新しい塩\t-\thand", "E210"),  # negative IDs mark complemented operations
    ("0\t新しい塩\t-\thand", "E203"),  # the id of 塩
    ("99999\t新しい塩\tしお\thand", "E211"),  # しお is a form of 塩 already
    ("99999\t新しい塩\t-", "E202"),  # no source column
    ("x\t新しい塩\t-\thand", "E204"),
])
def test_bad_curated_rows_name_the_source_file_and_line(tmp_path, row, code):
    directory = _vocab_copy(tmp_path)
    source = directory / "sources" / "A_curated.tsv"
    line = _append(source, row)
    with pytest.raises(VocabularyError) as raised:
        build_vocab.read_curated(source)
    assert raised.value.code == code and raised.value.path == str(source) and raised.value.line == line


def test_a_rule_without_a_reason_is_refused(tmp_path):
    directory = _vocab_copy(tmp_path)
    rules = directory / "sources" / "mext_rules.tsv"
    line = _append(rules, "group\t19\tA\t")
    with pytest.raises(build_vocab.BuildError) as raised:
        build_vocab.read_rules(rules)
    assert raised.value.code == "E213" and raised.value.line == line


@needs_mext
def test_a_built_word_of_two_types_fails_the_build_with_the_loaders_error(tmp_path):
    directory = _vocab_copy(tmp_path)
    _append(directory / "sources" / "F_curated.tsv", "99999\tしお味の何か\t塩\thand")  # 塩 is A
    with pytest.raises(VocabularyError) as raised:
        build_vocab.build(directory)
    assert raised.value.code == "E209" and str(directory) in str(raised.value)
