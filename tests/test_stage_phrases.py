"""The phrase tables (vocab/phrases/*.tsv): every rule's phrases are reviewed data with an example.

Loading checks each row (its meaning is one of the table's, its example contains its pattern) and
refuses a bad row with a coded error naming file and line.
"""

from __future__ import annotations

import shutil

import pytest

from kitchen_planner.analysis.phrases import COLUMNS, FREE_TABLES, RESPELLING_TABLES, TABLE_MEANINGS, load_phrases, phrase_dir
from kitchen_planner.errors import VocabularyError


@pytest.fixture
def copied(tmp_path):
    target = tmp_path / "phrases"
    shutil.copytree(phrase_dir(), target)
    return target


def _append(path, *fields):
    with path.open("a", encoding="utf-8") as handle:
        handle.write("\t".join(fields) + "\n")


def test_every_table_loads_with_rows_and_sources():
    book = load_phrases()
    assert {t.name for t in book.tables} == set(TABLE_MEANINGS)
    for table in book.tables:
        assert table.rows, f"{table.name}.tsv has no rows"
        for row in table.rows:
            assert row.example and row.source and row.rule, (table.name, row.line)
            if table.name in RESPELLING_TABLES:
                assert len(row.meaning) == len(row.pattern) and row.meaning != row.pattern, (table.name, row.line)
            elif table.name in FREE_TABLES:  # a verb's headword: some V row's
                assert row.meaning in _v_headwords(), (table.name, row.line, row.meaning)
            else:
                assert row.meaning in TABLE_MEANINGS[table.name]


def _v_headwords() -> set[str]:
    from kitchen_planner.analysis.pipeline import load_default_vocabulary
    from kitchen_planner.types import CodeType
    return {entry.word for entry in load_default_vocabulary().entries(CodeType.V)}


def test_the_header_is_the_documented_one():
    for path in sorted(phrase_dir().glob("*.tsv")):
        header = next(line for line in path.read_text(encoding="utf-8").splitlines() if not line.startswith("#"))
        assert tuple(header.split("\t")) == COLUMNS, path.name


@pytest.mark.parametrize("fields, code", [
    (("ても最高", "ending", "2 comment", "焼いても美味しい。", "written"), "E223"),  # example lacks the pattern
    (("ても最高", "sometimes", "2 comment", "焼いても最高。", "written"), "E222"),  # unknown meaning
    (("ても最高", "ending", "2 comment", "焼いても最高。"), "E202"),  # a column missing (vocab_tables.py)
    (("ても最高", "ending", "2 comment", "焼いても最高。", ""), "E223"),  # no source
])
def test_a_bad_row_names_file_and_line(copied, fields, code):
    table = copied / "comments.tsv"
    line = len(table.read_text(encoding="utf-8").splitlines()) + 1
    _append(table, *fields)
    with pytest.raises(VocabularyError) as raised:
        load_phrases(copied)
    assert raised.value.code == code
    assert raised.value.path == str(table) and raised.value.line == line


def test_a_repeated_row_is_refused(copied):
    table = copied / "references.tsv"
    _append(table, "参照", "reference", "3a.16", "作り方は前のレシピを参照。", "written")
    with pytest.raises(VocabularyError) as raised:
        load_phrases(copied)
    assert raised.value.code == "E224" and raised.value.path == str(table)


def test_a_missing_or_unknown_table_is_refused(copied):
    (copied / "tips.tsv").unlink()
    with pytest.raises(VocabularyError) as raised:
        load_phrases(copied)
    assert raised.value.code == "E220" and "tips.tsv" in str(raised.value)
    (copied / "tips.tsv").write_text("\t".join(COLUMNS) + "\n", encoding="utf-8")
    (copied / "extra.tsv").write_text("\t".join(COLUMNS) + "\n", encoding="utf-8")
    with pytest.raises(VocabularyError) as raised:
        load_phrases(copied)
    assert raised.value.code == "E220" and "extra.tsv" in str(raised.value)


def test_a_lemma_table_checks_its_example_by_tokens(copied):
    table = copied / "intransitive_verbs.tsv"
    _append(table, "焦げる", "bake", "3a.14", "鍋が温まったら火を弱める。", "written")  # no token 焦げる
    with pytest.raises(VocabularyError) as raised:
        load_phrases(copied)
    assert raised.value.code == "E223"


def test_patterns_are_width_folded_like_sentences(copied):
    table = copied / "references.tsv"
    _append(table, "ＵＲＬ：", "reference", "3a.16", "ＵＲＬ：はこちら", "written")
    book = load_phrases(copied)
    assert "URL:" in book["references"].patterns()
