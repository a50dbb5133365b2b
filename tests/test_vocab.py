"""The motion code database: loading, validation errors naming file and line, coverage, longest match."""

from __future__ import annotations

import shutil

import pytest

from kitchen_planner.analysis.morphology import tokenize
from kitchen_planner.analysis.vocabulary import (
    OPERATIONS,
    default_vocab_dir,
    load_vocabulary,
)
from kitchen_planner.errors import VocabularyError
from kitchen_planner.types import CodeType

# The forms spec/motion-codes.md section 3 lists for each operation id (the contract's own table).
LISTED_FORMS = {
    "add": ["入れる", "加える", "投入する", "足す", "戻し入れる"],
    "pour": ["流す", "流し入れる", "注ぐ", "回しかける", "回し入れる", "かける"],
    "sprinkle": ["振る", "振りかける", "まぶす", "散らす", "塗す"],
    "mix": ["混ぜる", "かき混ぜる", "混ぜ合わせる", "和える", "溶く", "溶きほぐす", "絡める", "合わせる", "ほぐす", "転がす"],
    "whisk": ["泡立てる", "ホイップする"],
    "stir_fry": ["炒める", "炒め合わせる"],
    "bake": ["焼く", "焼き色をつける", "焼き目をつける", "焼き上げる", "蒸し焼きにする", "揚げ焼きにする"],
    "flip": ["返す", "ひっくり返す", "裏返す"],
    "transfer": ["移す", "盛る", "盛り付ける", "取り出す", "乗せる", "載せる", "並べる", "重ねる", "寄せる", "広げる", "戻す"],
    "boil": ["沸騰させる", "沸かす", "煮立てる", "煮立たせる"],
    "simmer": ["煮る", "煮込む", "煮詰める", "煮からめる", "炊く"],
    "parboil": ["茹でる", "湯がく", "下茹でする"],
    "heat": ["熱する", "温める", "加熱する", "予熱する", "火にかける", "火を通す", "火を弱める", "火を強める"],
    "heat_off": ["火を止める", "火から下ろす"],
    "microwave": ["レンジでチンする", "レンジで加熱する"],
    "steam": ["蒸す"],
    "deep_fry": ["揚げる"],
    "rest": ["寝かせる", "休ませる", "冷ます", "冷やす", "粗熱を取る", "蒸らす", "なじませる"],
    "marinate": ["漬け込む", "浸す", "さらす", "くぐらせる"],
    "cover": ["蓋をする", "ラップをする", "蓋を取る", "重しをする"],
    "drain": ["水気を切る", "湯を切る", "油を切る", "絞る", "水を切る", "漉す"],
    "skim": ["アクを取る", "灰汁を取る"],
    "cut": ["切る", "刻む", "みじん切りにする", "千切りにする", "薄切りにする", "輪切りにする", "ざく切りにする", "カットする",
            "ちぎる", "割く", "小房に分ける", "包丁を入れる"],
    "trim": ["取り除く", "除く", "外す"],
    "wipe": ["拭く", "拭き取る"],
    "spread": ["塗る", "塗り広げる"],
    "shape": ["丸める", "形を整える", "成形する", "まとめる", "のばす"],
    "peel": ["剥く", "皮を剥く"],
    "grate": ["すりおろす", "おろす"],
    "crush": ["潰す", "砕く"],
    "knead": ["揉む", "揉み込む", "こねる", "練る"],
    "wash": ["洗う", "研ぐ"],
    "crack": ["割る", "割り入れる"],
    "wrap": ["包む", "巻く", "挟む"],
    "season": ["味を調える", "味付けする", "調味する", "下味をつける"],
    "dissolve": ["溶かす"],
    "serve": ["添える", "飾る", "トッピングする"],
}


@pytest.fixture(scope="module")
def vocabulary():
    return load_vocabulary()


def test_every_type_has_a_table_with_stable_ids(vocabulary):
    for code_type in CodeType:
        rows = vocabulary.entries(code_type)
        assert rows, code_type
        assert len({r.id for r in rows}) == len(rows)


def test_every_operation_id_has_its_listed_forms(vocabulary):
    assert set(LISTED_FORMS) == set(OPERATIONS)
    for operation, forms in LISTED_FORMS.items():
        for form in forms:
            operations = {e.attribute("operation") for e in vocabulary.lookup_word(form) if e.type == CodeType.V}
            assert operation in operations, f"{form} should be {operation}, found {operations or 'nothing'}"


def test_v_rows_carry_operation_and_dependencies(vocabulary):
    for entry in vocabulary.entries(CodeType.V):
        assert entry.attribute("operation") in OPERATIONS
        assert entry.attribute("depends"), entry.source


def test_e_and_t_rows_carry_table_2_attributes(vocabulary):
    hot_plate = vocabulary.lookup_word("ホットプレート")[0]
    assert hot_plate.type == CodeType.E and hot_plate.attribute("heat") == "yes"
    assert hot_plate.attribute("model").startswith("package://kitchen_planner/")
    assert len(hot_plate.attribute("base_position").split(",")) == 4
    whisk = vocabulary.lookup_word("泡立て器")[0]
    assert whisk.type == CodeType.T and whisk.attribute("grab") == "yes"


@pytest.mark.parametrize("text, word, code_type", [
    ("熱したホットプレートに流す", "ホットプレート", CodeType.E),
    ("お玉ですくう", "お玉", CodeType.T),
    ("泡立て器で混ぜる", "泡立て器", CodeType.T),
    ("火を止める", "火を止める", CodeType.V),
])
def test_multi_word_entries_match_across_tokens_by_longest_match(vocabulary, text, word, code_type):
    morphemes = tokenize(text)
    keys = [m.key for m in morphemes]
    surfaces = [m.surface for m in morphemes]
    found = []
    index = 0
    while index < len(morphemes):
        length, entries = vocabulary.match_at(keys, surfaces, index)
        if length:
            found.extend((e.word, e.type, length) for e in entries)
            index += length
        else:
            index += 1
    assert any(w == word and t == code_type and n > 1 for w, t, n in found), found


@pytest.mark.parametrize("variant, headword", [("たまねぎ", "玉ねぎ"), ("タマネギ", "玉ねぎ"), ("玉葱", "玉ねぎ"),
                                              ("ボール", "ボウル"), ("かき混ぜる", "かき混ぜる")])
def test_script_variants_meet(vocabulary, variant, headword):
    assert headword in {e.word for e in vocabulary.lookup_word(variant)}


def _copy_vocab(tmp_path):
    target = tmp_path / "vocab"
    shutil.copytree(default_vocab_dir(), target)
    return target


def _append(path, line):
    with path.open("a", encoding="utf-8") as handle:
        handle.write(line + "\n")


def test_duplicate_id_names_file_and_line(tmp_path):
    directory = _copy_vocab(tmp_path)
    table = directory / "T.tsv"
    line_count = len(table.read_text(encoding="utf-8").splitlines())
    _append(table, "0\t新しい道具\t-\t-\t-\tno\tyes")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory)
    assert raised.value.code == "E203"
    assert str(table) in str(raised.value) and raised.value.line == line_count + 1


def test_unknown_table_is_refused(tmp_path):
    directory = _copy_vocab(tmp_path)
    (directory / "X.tsv").write_text("id\tword\tvariants\n0\tなにか\t-\n", encoding="utf-8")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory)
    assert raised.value.code == "E205" and "X.tsv" in str(raised.value)


def test_v_row_without_operation_id(tmp_path):
    directory = _copy_vocab(tmp_path)
    table = directory / "V.tsv"
    _append(table, "9999\tこがす\t-\t\tA,F\t\t")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory)
    assert raised.value.code == "E206" and str(table) in str(raised.value) and raised.value.line


def test_wrong_column_count_and_bad_id(tmp_path):
    directory = _copy_vocab(tmp_path)
    _append(directory / "C.tsv", "x\tごく弱火\t-\tlow")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory)
    assert raised.value.code == "E204"


def test_a_word_of_two_types_is_refused(tmp_path):
    directory = _copy_vocab(tmp_path)
    _append(directory / "U.tsv", "999\t泡立て器\t-\t-\t-\tno\tyes")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory)
    assert raised.value.code == "E209" and "泡立て器" in str(raised.value)


def test_vocabulary_is_immutable(vocabulary):
    with pytest.raises(AttributeError):
        vocabulary.directory = "elsewhere"  # frozen dataclass


def test_negative_id_is_refused(tmp_path):
    """Issue 13 item 10: a negative ID would turn a real verb into a complemented one."""
    directory = _copy_vocab(tmp_path)
    table = directory / "V.tsv"
    line_count = len(table.read_text(encoding="utf-8").splitlines())
    _append(table, "-3\tこがす\t-\tbake\tA,F\t\t")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory, use_cache=False)
    assert raised.value.code == "E210" and raised.value.path == str(table) and raised.value.line == line_count + 1


def test_a_word_twice_in_one_table_is_refused(tmp_path):
    directory = _copy_vocab(tmp_path)
    table = directory / "S.tsv"
    line_count = len(table.read_text(encoding="utf-8").splitlines())
    _append(table, "999\tよくよく\tよく\tdegree\t\t-")  # よく is row 0's word
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory, use_cache=False)
    assert raised.value.code == "E211" and raised.value.line == line_count + 1 and "よく" in str(raised.value)


def test_v_rows_may_share_a_word_as_different_senses_but_not_twice_as_one(tmp_path):
    directory = _copy_vocab(tmp_path)
    table = directory / "V.tsv"
    _append(table, "9990\t焼く\t-\tbake\tA,F\tduration\t")  # another condition: a sense of its own
    load_vocabulary(directory, use_cache=False)
    _append(table, "9991\t焼く\t-\tbake\tA,F\tduration\t")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory, use_cache=False)
    assert raised.value.code == "E211"


def test_a_malformed_row_names_file_and_line(tmp_path):
    directory = _copy_vocab(tmp_path)
    table = directory / "A.tsv"
    line_count = len(table.read_text(encoding="utf-8").splitlines())
    _append(table, "99999\t新しい塩\t-\thand\textra")
    with pytest.raises(VocabularyError) as raised:
        load_vocabulary(directory, use_cache=False)
    assert raised.value.code == "E202" and raised.value.path == str(table) and raised.value.line == line_count + 1


def test_the_compiled_index_is_cached_by_content_and_rebuilt_when_a_table_changes(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(cache))
    directory = _copy_vocab(tmp_path)
    first = load_vocabulary(directory)
    files = sorted(cache.glob("vocab-index-*.pickle"))
    assert len(files) == 1 and not list(cache.glob(".*tmp*"))  # written whole, no temporary left
    again = load_vocabulary(directory)
    assert again is not first and [e.word for e in again.entries(CodeType.T)] == [e.word for e in first.entries(CodeType.T)]
    assert again.lookup_word("泡立て器")[0].word == "泡立て器" and again.directory == str(directory)
    _append(directory / "T.tsv", "99\t新しい道具\t-\t-\t-\tno\tyes")
    changed = load_vocabulary(directory)
    assert changed.lookup_word("新しい道具") and len(list(cache.glob("vocab-index-*.pickle"))) == 2


def test_a_damaged_cache_file_is_compiled_afresh(tmp_path, monkeypatch):
    cache = tmp_path / "cache"
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(cache))
    directory = _copy_vocab(tmp_path)
    load_vocabulary(directory)
    (path,) = cache.glob("vocab-index-*.pickle")
    path.write_bytes(path.read_bytes()[:100])  # truncated by something else
    assert load_vocabulary(directory).lookup_word("ボウル")
    assert path.stat().st_size > 1000  # replaced by a whole index


def test_an_unwritable_cache_directory_means_no_cache(tmp_path, monkeypatch):
    blocker = tmp_path / "not-a-directory"
    blocker.write_text("a file where the cache directory would be", encoding="utf-8")
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(blocker / "cache"))
    vocabulary = load_vocabulary(_copy_vocab(tmp_path))
    assert vocabulary.lookup_word("ボウル") and blocker.is_file()


def test_more_than_the_papers_8207_words_with_variants(vocabulary):
    assert sum(1 + len(e.variants) for code_type in CodeType for e in vocabulary.entries(code_type)) > 8207


def test_vocab_stats_prints_counts_beside_the_papers_with_a_total(invoke):
    output = invoke(["vocab", "stats"]).stdout
    lines = {line.split()[0]: line.split()[1:] for line in output.splitlines() if line.strip()}
    assert lines["A"][2] == "2715" and lines["F"][2] == "5406" and lines["total"][2] == "8207"
    assert int(lines["total"][1]) > 8207
    assert sum(int(lines[t.value][1]) for t in CodeType) == int(lines["total"][1])


def test_vocab_lookup_shows_type_id_variants_and_source(invoke):
    output = invoke(["vocab", "lookup", "HM"]).stdout
    assert output.startswith("F") and "ホットケーキミックス" in output and "HM" in output and "F.tsv:" in output
    assert "MEXT 10003" in invoke(["vocab", "lookup", "マアジ"]).stdout
    missing = invoke(["vocab", "lookup", "タジン鍋"], exit_code=1).stdout
    assert "inferred E" in missing and "〜鍋" in missing


def test_vocab_unknown_lists_nouns_and_verbs_no_table_holds(invoke, tmp_path):
    recipe = tmp_path / "soup.txt"
    recipe.write_text("[材料]\nロマネスコ 1個\n[作り方]\n1. ロマネスコをタジン鍋で横に動かす。\n", encoding="utf-8")
    output = invoke(["vocab", "unknown", str(tmp_path)]).stdout
    assert "タジン鍋\tE inferred (head 〜鍋)" in output
    assert "動かす" in output.split("verbs in no table")[1]


# -- per-process set-up kept beside the index (issue 9 item 4) -------------------


def test_a_derived_value_is_built_once_per_content_and_rebuilt_when_damaged(tmp_path, monkeypatch):
    from kitchen_planner.analysis.vocabulary import cached_derivation, content_digest

    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(tmp_path / "cache"))
    builds = []

    def build():
        builds.append(1)
        return {"stem": ("row",)}

    digest = content_digest("table bytes", b"code bytes")
    assert cached_derivation("probe", digest, build) == {"stem": ("row",)}
    assert cached_derivation("probe", digest, build) == {"stem": ("row",)}
    assert len(builds) == 1
    (written,) = (tmp_path / "cache").glob("probe-*.pickle")
    written.write_bytes(b"not a pickle")
    assert cached_derivation("probe", digest, build) == {"stem": ("row",)} and len(builds) == 2
    assert cached_derivation("probe", content_digest("other bytes", b"code bytes"), build) and len(builds) == 3
    assert content_digest("ab", "c") != content_digest("a", "bc")


def _aged(path, seconds=60.0):
    """Set ``path``'s mtime ``seconds`` into the past (older than the racily-clean window)."""
    import os
    import time

    past = time.time() - seconds
    os.utime(path, (past, past))


def test_a_stamped_digest_is_reused_until_a_file_or_the_context_changes(tmp_path, monkeypatch):
    from kitchen_planner.analysis.vocabulary import content_digest, stamped_digest

    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(tmp_path / "cache"))
    table = tmp_path / "T.tsv"
    table.write_text("id\tword\n1\t箸\n", encoding="utf-8")
    _aged(table)
    computed = []

    def compute():
        computed.append(1)
        return content_digest(table.read_bytes())

    first = stamped_digest("probe", [table], "ctx", compute)
    assert stamped_digest("probe", [table], "ctx", compute) == first and len(computed) == 1  # stat only
    assert stamped_digest("probe", [table], "other ctx", compute) == first and len(computed) == 2
    table.write_text("id\tword\n1\t菜箸\n", encoding="utf-8")  # new size and mtime
    _aged(table, 30.0)
    changed = stamped_digest("probe", [table], "other ctx", compute)
    assert changed != first and len(computed) == 3
    assert stamped_digest("probe", [table], "other ctx", compute) == changed and len(computed) == 3


def test_a_file_changed_just_now_is_hashed_again_next_time(tmp_path, monkeypatch):
    """An edit within the file system's clock tick keeps size and mtime: such a file is never stamped."""
    from kitchen_planner.analysis.vocabulary import stamped_digest

    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(tmp_path / "cache"))
    table = tmp_path / "T.tsv"
    table.write_text("fresh", encoding="utf-8")
    computed = []
    for _ in range(2):
        stamped_digest("probe", [table], "ctx", lambda: computed.append(1) or "0" * 64)
    assert len(computed) == 2 and not list((tmp_path / "cache").glob("probe-stamp-*"))


def test_a_damaged_stamp_or_no_cache_means_hashing(tmp_path, monkeypatch):
    from kitchen_planner.analysis.vocabulary import stamped_digest

    table = tmp_path / "T.tsv"
    table.write_text("x", encoding="utf-8")
    _aged(table)
    computed = []
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", "off")
    for _ in range(2):
        stamped_digest("probe", [table], "ctx", lambda: computed.append(1) or "a" * 64)
    assert len(computed) == 2
    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(tmp_path / "cache"))
    stamped_digest("probe", [table], "ctx", lambda: computed.append(1) or "a" * 64)
    (stamp,) = (tmp_path / "cache").glob("probe-stamp-*.txt")
    stamp.write_bytes(b"\xff\xfe damaged")
    assert stamped_digest("probe", [table], "ctx", lambda: computed.append(1) or "a" * 64) == "a" * 64
    assert len(computed) == 4


def test_without_a_cache_a_derived_value_is_built_every_time(monkeypatch):
    from kitchen_planner.analysis.vocabulary import cached_derivation

    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", "off")
    builds = []
    for _ in range(2):
        cached_derivation("probe", "0" * 64, lambda: builds.append(1) or 1)
    assert len(builds) == 2


def test_cached_phrase_tables_and_verb_stems_equal_fresh_ones(tmp_path, monkeypatch):
    from kitchen_planner.analysis import extraction, phrases

    monkeypatch.setenv("KITCHEN_PLANNER_CACHE", str(tmp_path / "cache"))
    directory = str(phrases.phrase_dir())
    fresh_book = phrases._read_book(directory)
    phrases._cached_book.cache_clear()
    stamps = tuple(sorted((p.name, p.stat().st_mtime_ns) for p in phrases.phrase_dir().glob("*.tsv")))
    assert phrases._cached_book(directory, stamps) == fresh_book  # written
    phrases._cached_book.cache_clear()
    assert phrases._cached_book(directory, stamps) == fresh_book  # read back
    phrases._cached_book.cache_clear()
    vocabulary = load_vocabulary()
    assert vocabulary.digest
    extraction._renyou_index.cache_clear()
    built = extraction._build_renyou_index(vocabulary)
    assert extraction._renyou_index(vocabulary) == built and built
    extraction._renyou_index.cache_clear()
    assert extraction._renyou_index(vocabulary) == built  # from the cache file
    extraction._renyou_index.cache_clear()


def test_a_spelling_that_no_form_continues_ends_the_match_and_prefixes_match_nothing(vocabulary):
    morphemes = tokenize("フライパンにサラダ油を熱する")
    keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
    found = {(length, entry.word) for length, entries in vocabulary.matches_at(keys, surfaces, 0)
             for entry in entries}
    assert (1, "フライパン") in found
    assert vocabulary.lookup_word("フライパ") == ()  # a prefix of a form is no word


# ---------------------------------------------------------------------------
# Words real recipe sites use (issue 9, item 2): cookware and tools, operation forms, S adverbs.
# Each row was written for this test; positive and negative cases.

COOKWARE_AND_TOOLS = [
    # (sentence, the word as written, code type, headword)
    ("巻きすで巻く", "巻きす", CodeType.T, "巻きす"),
    ("計量カップに水を入れる", "計量カップ", CodeType.U, "計量カップ"),  # not マグカップ through カップ
    ("穴あきお玉ですくう", "穴あきお玉", CodeType.T, "穴あきお玉"),  # not お玉
    ("網じゃくしで引き上げる", "網じゃくし", CodeType.T, "穴あきお玉"),
    ("ハンドミキサーで泡立てる", "ハンドミキサー", CodeType.T, "ハンドミキサー"),  # not the E ミキサー
    ("ミキサーにかける", "ミキサー", CodeType.E, "ミキサー"),
    ("フードプロセッサーで撹拌する", "フードプロセッサー", CodeType.E, "フードプロセッサー"),
    ("スケッパーで切り分ける", "スケッパー", CodeType.T, "スケッパー"),
    ("ゴムべらで混ぜる", "ゴムべら", CodeType.T, "ゴムベラ"),
    ("キッチンばさみで切る", "キッチンばさみ", CodeType.T, "キッチンバサミ"),
    ("菜ばしで混ぜる", "菜ばし", CodeType.T, "菜箸"),
    ("ペーパータオルで拭く", "ペーパータオル", CodeType.T, "キッチンペーパー"),
    ("保存容器に移す", "保存容器", CodeType.U, "タッパー"),
    ("密閉容器に入れる", "密閉容器", CodeType.U, "タッパー"),
    ("フリーザーバッグに入れる", "フリーザーバッグ", CodeType.U, "ポリ袋"),
    ("網にのせて冷ます", "網", CodeType.U, "網"),
    ("焼き網で焼く", "焼き網", CodeType.E, "焼き網"),  # the grill over the flame, not the cooling rack
    ("天ぷら鍋に油を入れる", "天ぷら鍋", CodeType.E, "天ぷら鍋"),
    ("お弁当箱に詰める", "お弁当箱", CodeType.U, "弁当箱"),
    ("裏ごし器でこす", "裏ごし器", CodeType.U, "裏ごし器"),  # a sieve food is pressed through, U like ザル
    ("バーナーであぶる", "バーナー", CodeType.T, "バーナー"),  # not a loanword food
    ("たこ焼き器を熱する", "たこ焼き器", CodeType.E, "たこ焼き器"),  # not U through the ending 器
]


@pytest.mark.parametrize("text, written, code_type, headword", COOKWARE_AND_TOOLS)
def test_cookware_and_tools_sites_use_match_as_one_entry(vocabulary, text, written, code_type, headword):
    morphemes = tokenize(text)
    keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
    length, entries = vocabulary.match_at(keys, surfaces, 0)
    assert "".join(surfaces[:length]) == written
    assert [(e.type, e.word) for e in entries] == [(code_type, headword)]


@pytest.mark.parametrize("word", ["袋", "タイマー", "落とし蓋"])
def test_words_reviewed_out_of_the_cookware_tables(vocabulary, word):
    """Bare 袋 names the package as often as a bag; a timer is no code; a drop lid is named by the cover verb
    (vocab/sources/proposed_EUT.tsv gives each reason)."""
    assert not [e for e in vocabulary.lookup_word(word) if e.type in (CodeType.E, CodeType.U, CodeType.T)]


# (step text, an operation it must give).  Compounds take their first verb's operation (spec 3a rule 4), synonyms
# the listed operation (rule 15), noun + する forms and idioms the operation their noun names.
OPERATION_FORMS = [
    ("ボウルに卵を割りほぐす。", "crack"),
    ("ひき肉を粘りが出るまで練り混ぜる。", "knead"),
    ("なすのヘタを切り落とす。", "cut"),
    ("ほうれん草を流水で洗い流す。", "wash"),
    ("浮いてきたアクをすくい取る。", "skim"),
    ("ご飯を茶碗によそう。", "transfer"),
    ("鍋から取り上げて器に盛る。", "transfer"),
    ("スープを温め直す。", "heat"),
    ("きゅうりを塩もみする。", "knead"),
    ("トマトを湯むきする。", "peel"),
    ("ごぼうの皮を包丁の背でこそげる。", "peel"),
    ("ゴーヤの種とワタをスプーンでこそげ取る。", "trim"),
    ("ピーマンの種を抜く。", "trim"),
    ("大根を拍子木切りにする。", "cut"),
    ("玉ねぎを粗みじん切りにする。", "cut"),
    ("絹さやを塩ゆでする。", "parboil"),
    ("油揚げを湯通しする。", "parboil"),
    ("パスタを湯切りする。", "drain"),
    ("スープを裏ごしする。", "drain"),
    ("ラップを外す。", "cover"),
    ("落とし蓋をして弱火で煮る。", "cover"),
    ("耐熱皿にのせて電子レンジに2分かける。", "microwave"),
    ("材料をミキサーにかける。", "mix"),
    ("干ししいたけを水で戻す。", "transfer"),  # the listed 戻す as written (webstyle7 s03, webstyle9 g03)
    ("乾燥わかめを水につける。", "marinate"),
    ("ご飯を弁当箱に詰める。", "add"),
    ("全体に酢をかけ回す。", "pour"),
    ("表面をバーナーで炙る。", "bake"),
    ("なすを素揚げする。", "deep_fry"),
    ("冷蔵庫で冷やし固める。", "rest"),
    ("卵液を溶き入れる。", "mix"),
    ("キッチンペーパーで水気を拭う。", "wipe"),
    ("甘辛く煮付ける。", "simmer"),
    ("ボウルに水を張る。", "add"),
    ("きゅうりを麺棒でたたく。", "crush"),
    ("梅干しを包丁でたたく。", "cut"),
    ("大根を面取りする。", "cut"),
    ("ラップをかぶせて冷蔵庫で冷やす。", "cover"),
    ("重しをのせて一晩置く。", "cover"),
    ("仕上げにごま油をたらす。", "pour"),
    ("バターは室温に戻しておく。", "transfer"),  # the listed 戻す (webstyle6 m03, webstyle9 q07)
    ("バターは室温に置いておく。", "rest"),
    ("型で生地を抜く。", "cut"),
    ("ゼラチンを煮溶かす。", "simmer"),
    ("出てきた脂をキッチンペーパーで吸い取る。", "wipe"),
    ("浮いてきたアクを取り除く。", "skim"),
    ("豚肉は包丁の先で筋切りする。", "cut"),
    ("ラップをふんわりかけて冷蔵庫に入れる。", "cover"),
    ("キャベツを蒸し煮にする。", "steam"),
]


@pytest.mark.parametrize("text, operation", OPERATION_FORMS)
def test_operation_forms_real_recipes_use(text, operation):
    from kitchen_planner.analysis.pipeline import analyze_text

    analysis = analyze_text(f"テスト\n[材料]\n卵 1個\n[作り方]\n1. {text}\n", "forms.txt")
    assert operation in [task.operation for _, task in analysis.tasks], text


def test_a_skewer_taken_out_is_no_trim():
    """外す trims only what a trim removes (ヘタ, 芯, 種, 筋, ...): 竹串を外す gives no trim task."""
    from kitchen_planner.analysis.pipeline import analyze_text

    analysis = analyze_text("テスト\n[材料]\n鶏肉 1枚\n[作り方]\n1. 竹串を外す。\n2. ヘタを外す。\n", "skewer.txt")
    assert [(n, task.operation) for n, task in analysis.tasks] == [(2, "trim")]


@pytest.mark.parametrize("text, word", [("強めに焼く", "強めに"), ("静かに入れる", "静かに"), ("大きく混ぜる", "大きく"),
                                        ("軽めに焼く", "軽く"), ("しっかりめに焼く", "しっかり")])
def test_s_adverbs_of_manner_and_degree(vocabulary, text, word):
    morphemes = tokenize(text)
    keys, surfaces = [m.key for m in morphemes], [m.surface for m in morphemes]
    _, entries = vocabulary.match_at(keys, surfaces, 0)
    assert [(e.type, e.word) for e in entries] == [(CodeType.S, word)]


def test_big_is_a_manner_only_of_mixing_not_a_cut_size(vocabulary):
    row = next(e for e in vocabulary.lookup_word("大きく") if e.type == CodeType.S)
    assert "cut" not in row.attribute("ops").split(",") and "mix" in row.attribute("ops").split(",")


@pytest.mark.parametrize("text, not_coded", [("水を計量カップ1杯注ぐ。", "計量カップ"), ("ご飯を茶碗1杯分入れる。", "茶碗"),
                                             ("牛乳をコップ1杯加える。", "コップ")])
def test_a_measuring_tool_before_a_number_is_a_quantity_not_a_code(text, not_coded):
    """Spec section 1: quantities written inside a step are no codes; 計量カップ1杯 is a quantity like 大さじ1."""
    from kitchen_planner.analysis.pipeline import analyze_text

    analysis = analyze_text(f"テスト\n[材料]\n砂糖 大さじ1\n[作り方]\n1. {text}\n", "measure.txt")
    codes = [c for _, task in analysis.tasks for c in task.codes]
    assert analysis.tasks and not [c for c in codes if not_coded in (c.word, c.surface)], codes


def test_a_measuring_tool_without_a_number_is_still_a_code():
    from kitchen_planner.analysis.pipeline import analyze_text

    for step in ("お玉で煮汁をかける。", "生地をお玉1杯分流し入れる。"):  # the ladle pours: a tool (gold dev b12)
        analysis = analyze_text(f"テスト\n[材料]\n砂糖 大さじ1\n[作り方]\n1. {step}\n", "ladle.txt")
        assert ("T", "お玉") in [(c.type.value, c.word) for _, task in analysis.tasks for c in task.codes], step


@pytest.mark.parametrize("word, code_type", [("たれ", CodeType.F), ("合わせ調味料", CodeType.F), ("煮汁", CodeType.F),
                                             ("しいたけの戻し汁", CodeType.F), ("白身", CodeType.F), ("流水", CodeType.A),
                                             ("しいたけだし", CodeType.A), ("白髪ねぎ", CodeType.F)])
def test_made_intermediates_and_parts_are_f_and_water_is_a(vocabulary, word, code_type):
    """Spec section 1: a recipe's own たれ, 煮汁 and soaking liquid are F (a bought stock is A); water is A."""
    assert {e.type for e in vocabulary.lookup_word(word)} == {code_type}


def test_salt_and_pepper_written_as_two_items_are_not_the_blend(vocabulary):
    """「塩・こしょう」 names two list items (gold webstyle dev b10); 「塩こしょう」 is the blend."""
    assert not vocabulary.lookup_word("塩・こしょう") and vocabulary.lookup_word("塩こしょう")
