"""The coverage checklist of Japanese home-cooking vocabulary (vocab/sources/coverage_checklist.tsv) and the rows
added for it in session 14: each checklist item's own example gives what it expects, the items left uncovered are
exactly the ones whose ``basis`` says why, and the senses the new rows must keep apart stay apart."""

from __future__ import annotations

import importlib.util
import sys

import pytest

from kitchen_planner.analysis.pipeline import analyze_text
from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT

_SPEC = importlib.util.spec_from_file_location("lexicon_coverage", REPOSITORY_ROOT / "tools" / "lexicon_coverage.py")
lexicon_coverage = importlib.util.module_from_spec(_SPEC)
sys.modules[_SPEC.name] = lexicon_coverage  # dataclasses look their module up while the class is made
_SPEC.loader.exec_module(lexicon_coverage)


@pytest.fixture(scope="module")
def results():
    return [lexicon_coverage.check_item(item) for item in lexicon_coverage.read_checklist()]


def _tasks(sentence_text: str):
    analysis = analyze_text(f"t\n\n[ingredients]\n\n[steps]\n1. {sentence_text}\n")
    return [(task.operation, {f"{c.type.value}:{c.word}" for c in task.codes})
            for step in analysis.steps for sentence in step.sentences for task in sentence.tasks]


def test_the_checklist_is_broad_and_every_family_is_there():
    items = lexicon_coverage.read_checklist()
    families = {item.family for item in items}
    assert len(items) >= 600
    assert {"heating", "mixing", "moving", "preparing", "resting", "E", "U", "T", "C", "S", "sequence"} <= families
    assert len({item.id for item in items}) == len(items)


def test_every_item_is_covered_except_those_whose_basis_says_why(results):
    missing = [r for r in results if r.status == "missing"]
    assert all("Uncovered" in r.item.basis for r in missing), [(r.item.item, r.found) for r in missing
                                                               if "Uncovered" not in r.item.basis]
    assert len(missing) <= 3  # the three items whose basis says why (はたく, the foil cover, さらし): no more (seven
    # before phrasing14 covered 八分立て, 三枚におろす, 塩をする and 打ち粉をする)


def test_no_item_without_an_operation_gets_a_task_from_its_verb(results):
    flagged = [r for r in results if "flagged" in r.status]
    assert not flagged, [(r.item.item, r.found) for r in flagged]
    assert all(r.item.basis.startswith(("uncovered", "not S")) for r in results if r.item.expected == "none")


@pytest.mark.parametrize("text, operation", [
    ("暖かい場所で生地を一次発酵させる。", "rest"),           # 発酵させる: 寝かせる for a time (rule 15)
    ("米を1時間浸水させる。", "marinate"),                    # 浸水させる: 浸す
    ("あさりを塩水に入れて砂抜きする。", "marinate"),
    ("すり鉢で黒ごまを擂る。", "crush"),                      # 擂る with a mortar: すりつぶす
    ("絞り袋で天板に生地を絞り出す。", "pour"),               # not 絞る's drain (webstyle13 NOTES 10)
    ("さばのエラを取る。", "trim"),
    ("鍋全体をアルミホイルで覆う。", "cover"),
    ("パセリをあしらう。", "serve"),
    ("鯛の切り身を湯引きする。", "parboil"),
    ("食パンを軽くトーストする。", "bake"),
    ("なすを油通しする。", "deep_fry"),
    ("鶏もも肉に塩こしょうする。", "sprinkle"),
])
def test_the_new_operation_rows(text, operation):
    assert operation in [op for op, _ in _tasks(text)]


def test_the_mortar_sense_of_suru_needs_a_mortar_so_rubbing_is_no_grinding():
    assert "crush" not in [op for op, _ in _tasks("レモンの皮を塩でこすってから洗う。")]
    assert "crush" in [op for op, _ in _tasks("すりこぎで山椒を擂る。")]


def test_a_lid_set_ajar_is_one_cover_not_a_cover_and_a_transfer():
    assert [op for op, _ in _tasks("鍋の蓋をずらしてのせ、弱火で10分煮る。")] == ["cover", "simmer"]


@pytest.mark.parametrize("text, code", [
    ("ミルクパンで牛乳を温める。", "E:鍋"),        # two tokens, ミルク|パン, not F:パン
    ("蒸し茶碗に卵液を注ぐ。", "U:プリンカップ"),   # not 蒸す + 茶碗
    ("飯台にご飯を広げる。", "U:飯台"),
    ("こね台に生地を取り出す。", "U:まな板"),
    ("肉たたきで豚肉をたたく。", "T:肉たたき"),
    ("ガーゼでだしを漉す。", "T:ふきん"),
])
def test_the_new_cookware_words(text, code):
    assert any(code in codes for _, codes in _tasks(text))


def test_a_half_cut_is_no_sushi_tub():
    assert not any("U:飯台" in codes for _, codes in _tasks("レモンを半切りにして絞る。"))


def test_a_storage_note_about_freezing_stays_a_condition():
    analysis = analyze_text("t\n\n[ingredients]\n\n[steps]\n1. 鍋に水を入れる。冷凍する場合は保存袋に入れてください。\n")
    assert analysis.steps[0].sentences[1].excluded is not None


def test_a_malformed_checklist_row_names_its_line(tmp_path):
    path = tmp_path / "checklist.tsv"
    header = "\t".join(lexicon_coverage.COLUMNS)
    path.write_text(f"{header}\n1\theating\t焼く\t焼く\tV:bake\t焼く。\tspec 3\n", encoding="utf-8")
    with pytest.raises(VocabularyError, match=r"checklist.tsv:2: 7 cells, expected 8 .*column 8 \(basis\) is missing"):
        lexicon_coverage.read_checklist(path)
    path.write_text(f"{header}\n1\theating\t焼く\t焼か\tV:bake\t焼く。\tspec 3\tspec 3\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"checklist.tsv:2: form '焼か' is not written"):
        lexicon_coverage.read_checklist(path)
    path.write_text(f"{header}\n1\theating\t焼く\t焼く\tbake\t焼く。\tspec 3\tspec 3\n", encoding="utf-8")
    with pytest.raises(ValueError, match=r"checklist.tsv:2: expected 'bake'"):
        lexicon_coverage.read_checklist(path)


def test_an_item_the_analysis_misses_is_reported_missing(tmp_path):
    item = lexicon_coverage.ChecklistItem(id=1, family="heating", item="焼く", form="焼く", expected="V:boil",
                                          example="魚を焼く。", source="test", basis="test", line=1)
    result = lexicon_coverage.check_item(item)
    assert result.status == "missing" and "bake" in result.found
