"""Constructions of Japanese recipe writing that decide codes (session 14, phrasing14): numbers that belong to a word
(八分立て, 七分目, 三枚におろす, 二度揚げ, 数回), light verbs after a seasoning or flour (塩をする, 打ち粉をする,
塩こしょうする) and alternatives (AかB, AまたはB).  The checklist vocab/sources/construction_checklist.tsv holds the
constructions with the spec basis of each; the sentences here are written for these tests, none from a corpus."""

from __future__ import annotations

import importlib.util
import sys

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.paths import REPOSITORY_ROOT

_SPEC = importlib.util.spec_from_file_location("lexicon_coverage", REPOSITORY_ROOT / "tools" / "lexicon_coverage.py")
lexicon_coverage = importlib.util.module_from_spec(_SPEC)
sys.modules.setdefault(_SPEC.name, lexicon_coverage)
_SPEC.loader.exec_module(lexicon_coverage)
CONSTRUCTIONS = REPOSITORY_ROOT / "vocab" / "sources" / "construction_checklist.tsv"


def _tasks(sentence_text: str) -> list[tuple[str, set[str]]]:
    analysis = analyze_text(f"t\n\n[ingredients]\n\n[steps]\n1. {sentence_text}\n")
    return [(task.operation, {f"{c.type.value}:{c.word}" for c in task.codes})
            for step in analysis.steps for sentence in step.sentences for task in sentence.tasks]


def _s_codes(sentence_text: str) -> set[str]:
    return {code for _, codes in _tasks(sentence_text) for code in codes if code.startswith("S:")}


def test_every_construction_of_the_checklist_is_covered():
    items = lexicon_coverage.read_checklist(CONSTRUCTIONS)
    assert len(items) >= 70 and {i.family for i in items} == {"number", "lightverb", "alternative"}
    missing = [(r.item.item, r.found) for r in map(lexicon_coverage.check_item, items) if r.status != "covered"]
    assert not missing


def test_the_checklist_reader_refuses_an_unknown_expectation(tmp_path):
    bad = tmp_path / "bad.tsv"
    header = "\t".join(lexicon_coverage.COLUMNS)
    bad.write_text(header + "\n1\tnumber\tx\t切る\tno:Q\t切る。\tsrc\tbasis\n", encoding="utf-8")
    with pytest.raises(ValueError, match="bad.tsv:2"):
        lexicon_coverage.read_checklist(bad)


# -- numbers that count tenths (vocab/phrases/tenths_words.tsv) ---------------------------------------------------

def test_a_whipping_degree_is_whisk_with_no_duration():
    tasks = _tasks("ボウルに卵白を入れ、ハンドミキサーで7分立てにする。")
    assert [op for op, _ in tasks] == ["add", "whisk"]
    assert not _s_codes("ボウルに卵白を入れ、ハンドミキサーで7分立てにする。")
    assert not _s_codes("生クリームを九分立てに泡立てる。")  # the kanji numeral, folded to 9分立て


def test_a_fill_level_is_no_duration_but_minutes_stay_minutes():
    assert not _s_codes("型の8分目までソースを注ぐ。")
    assert _s_codes("弱火で8分蒸す。") == {"S:8分"}
    assert _s_codes("トースターで5分目安に焼く。") == {"S:5分"}  # 目安 (a guideline): minutes, no fill level
    assert not _s_codes("2回目の生地を流す。")  # an ordinal stays no count


# -- numbers inside a verb (vocab/phrases/counted_verbs.tsv, V rows 771 and 281) -----------------------------------

def test_filleting_a_fish_is_cut_and_grating_stays_grate():
    assert _tasks("いわしは3枚におろして小骨を抜く。")[0][0] == "cut"
    assert _tasks("かれいを五枚におろす。")[0][0] == "cut"
    assert _tasks("大根をおろし金でおろす。")[0][0] == "grate"


def test_frying_twice_is_deep_fry_with_no_temperature():
    tasks = _tasks("油の温度を上げて2度揚げする。")
    assert tasks[-1][0] == "deep_fry" and not any(code.startswith("S:") for code in tasks[-1][1])
    assert _s_codes("揚げ油を170度に熱する。") == {"S:170度"}  # a real temperature
    assert _s_codes("170度揚げ油で揚げる。") == {"S:170度"}  # 揚げ after a temperature of three digits


def test_pork_belly_written_with_a_numeral_stays_one_food():
    assert _tasks("豚三枚肉を角切りにする。") == [("cut", {"F:豚バラ肉"})]


# -- counts without a number (vocab/phrases/word_counts.tsv) -------------------------------------------------------

def test_a_count_word_is_s_and_keeps_the_object_of_the_next_verb():
    tasks = _tasks("バターに砂糖を数回に分けて加え、よく混ぜる。")
    assert tasks[0][0] == "add" and {"A:砂糖", "S:数回"} <= tasks[0][1]
    assert _tasks("途中で数回ひっくり返す。") == [("flip", {"S:数回"})]


# -- light verbs (V rows 772 and 749; the seasoning inside a sprinkle row is coded) ---------------------------------

def test_salting_with_suru_is_sprinkle_with_the_salt_and_the_food():
    tasks = _tasks("さんまに塩をして15分置く。")
    assert [op for op, _ in tasks] == ["sprinkle", "rest"]
    assert {"A:塩"} <= tasks[0][1] and "S:15分" in tasks[1][1]


def test_dusting_flour_with_suru_is_sprinkle_of_the_flour():
    tasks = _tasks("台に打ち粉をしてから生地をのせる。")
    assert tasks[0] == ("sprinkle", {"F:打ち粉"}) and tasks[1][0] == "transfer"


def test_salt_and_pepper_fused_with_suru_codes_the_seasoning_once():
    tasks = _tasks("手羽先に塩こしょうし、小麦粉をまぶす。")
    assert tasks[0][0] == "sprinkle" and {c for c in tasks[0][1] if c.startswith("A:")} == {"A:塩こしょう"}


def test_salt_then_pepper_with_suru_codes_both():
    tasks = _tasks("豚肉に塩、胡椒をする。")
    assert tasks == [("sprinkle", {"F:豚肉", "A:塩", "A:こしょう"})]


def test_a_seasoning_inside_another_verb_stays_uncoded():
    assert _tasks("かぶを塩ゆでする。") == [("parboil", {"F:かぶ"})]


def test_a_cut_noun_with_nisuru_is_still_cut():
    assert _tasks("トマトをくし形切りにする。")[0][0] == "cut"


# -- alternatives (vocab/phrases/alternative_marks.tsv) -------------------------------------------------------------

@pytest.mark.parametrize("text, expected", [
    ("卵をフォークか菜箸で溶きほぐす。", ("mix", {"F:卵", "T:フォーク"})),
    ("天板またはバットに並べる。", ("transfer", {"U:天板"})),
    ("フライパン、または鍋で炒める。", ("stir_fry", {"E:フライパン"})),
    ("塩か醤油で味を調える。", ("season", {"A:塩"})),
    ("揚げたなすをバットかペーパータオルの上に取り出す。", ("transfer", {"F:茄子", "U:バット"})),  # a U, then a T
    ("牛乳か水を少しずつ加える。", ("add", {"F:牛乳", "S:少しずつ"})),  # an F, then an A
])
def test_the_alternative_after_ka_or_matawa_gives_no_code(text, expected):
    assert _tasks(text)[-1] == expected


@pytest.mark.parametrize("text, expected", [
    ("にんじんやごぼうを炒める。", ("stir_fry", {"F:人参", "F:牛蒡"})),   # や lists both
    ("ボウルに卵と砂糖を入れる。", ("add", {"U:ボウル", "F:卵", "A:砂糖"})),  # と lists both
])
def test_a_list_keeps_every_member(text, expected):
    assert _tasks(text)[0] == expected


def test_alternative_conditions_keep_both_numbers():
    # numbers are no things offered one for another: two conditions, both coded (rule 7; ../shared/recipes gold)
    assert _s_codes("オーブンを180度にして10分、または200度にして8分焼く。") >= {"S:180度", "S:10分", "S:200度", "S:8分"}
