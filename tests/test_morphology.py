"""fugashi + UniDic: fields copied at once, lemma keys that unify script variants."""

from kitchen_planner.analysis.morphology import lemma_key, tokenize


def test_fields_survive_the_next_parse():
    first = tokenize("玉ねぎを炒める")
    tokenize("ホットケーキミックスと水をボールに入れ、泡立て器でよくかき混ぜる")  # reuses fugashi's buffers
    assert [m.surface for m in first] == ["玉ねぎ", "を", "炒める"]
    assert first[0].key == "玉葱" and first[2].key == "炒める"


def test_script_variants_share_a_key():
    keys = {tokenize(word)[0].key for word in ("玉ねぎ", "たまねぎ", "タマネギ", "玉葱")}
    assert keys == {"玉葱"}


def test_loanword_gloss_is_stripped_and_unknown_words_keep_their_surface():
    assert tokenize("ボール")[0].key == "ボール"
    assert lemma_key("ズッキーニ-zucchini", "ズッキーニ") == "ズッキーニ"
    assert lemma_key(None, "HM") == "HM"


def test_offsets_index_the_sentence():
    text = "3分焼き、ひっくり返します"
    for morpheme in tokenize(text):
        assert text[morpheme.start:morpheme.end] == morpheme.surface


def test_an_offset_places_the_tokens_in_a_longer_text():
    alone = tokenize("塩を振る")
    placed = tokenize("塩を振る", offset=10)
    assert [(m.start + 10, m.end + 10) for m in alone] == [(m.start, m.end) for m in placed]
    assert [m.surface for m in alone] == [m.surface for m in placed]


def test_a_reading_met_again_gives_the_same_fields():
    first = tokenize("鍋に水を入れ、水を沸かす")
    assert first[2].key == first[6].key and first[2].pos1 == first[6].pos1 == "名詞"
    assert tokenize("鍋に水を入れ、水を沸かす") == first


def test_every_field_is_the_one_fugashi_gives():
    """The per-reading cache and the positional construction put each UniDic field in its own place."""
    import fugashi

    text = "フライパンにバターを溶かし、ひと口大に切った鶏もも肉を皮目から焼く。HMを加えて混ぜる"
    nodes = [(node.surface, node.feature) for node in fugashi.Tagger()(text)]
    tokenize(text)  # the second call reads every field from the cache
    morphemes = tokenize(text, offset=5)
    assert len(morphemes) == len(nodes)
    for morpheme, (surface, feature) in zip(morphemes, nodes):
        assert morpheme.surface == surface
        assert (morpheme.pos1, morpheme.pos2, morpheme.pos3) == (feature.pos1, feature.pos2, feature.pos3)
        assert (morpheme.conj_type, morpheme.conj_form) == (feature.cType or "", feature.cForm or "")
        assert morpheme.lemma == (getattr(feature, "lemma", None) or "")
        assert morpheme.reading == (getattr(feature, "kana", None) or "")
        assert morpheme.key == lemma_key(morpheme.lemma, surface, getattr(feature, "orthBase", None) or "")
        assert text[morpheme.start - 5:morpheme.end - 5] == surface

