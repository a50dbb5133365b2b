"""fugashi + UniDic (unidic-lite) -> Morpheme tuples.

fugashi reads a node's features lazily from memory that the next parse
reuses, so every field is copied into a :class:`Morpheme` inside the parse
call (house style, item 1).
"""

from __future__ import annotations

import functools
import re
import threading

from kitchen_planner.analysis.fastvalues import builder
from kitchen_planner.errors import AnalysisError
from kitchen_planner.types import Morpheme

_local = threading.local()


def _tagger():
    tagger = getattr(_local, "tagger", None)
    if tagger is None:
        try:
            import fugashi
            tagger = fugashi.Tagger()
        except Exception as error:  # the dictionary is missing or broken
            raise AnalysisError(f"cannot start fugashi with UniDic: {error}; "
                                "install it with `pip install fugashi unidic-lite`", code="E301") from None
        _local.tagger = tagger
    return tagger


def kanji_in(text: str) -> set[str]:
    """The kanji of ``text`` (CJK unified ideographs and extension A)."""
    return {ch for ch in text if "\u4e00" <= ch <= "\u9fff" or "\u3400" <= ch <= "\u4dbf"}


def lemma_key(lemma: str | None, surface: str, written_base: str | None = None) -> str:
    """The matching key: the lemma without its loanword gloss, else the surface.

    UniDic merges some words under one lemma (揚げる and 上げる are both 上げる,
    炊く is 焚く): when the lemma shares no kanji with a kanji surface, the
    written dictionary form (orthBase: 揚げる) is the key instead.
    """
    if lemma and lemma != "*":
        key = lemma.split("-", 1)[0] if "-" in lemma and not lemma.startswith("-") else lemma
        surface_kanji = kanji_in(surface)
        if written_base and surface_kanji and not surface_kanji & kanji_in(key):
            key = written_base
    else:
        key = surface
    return key


#: (surface, raw feature string) -> a Morpheme's ``__dict__`` for that reading (start and end 0): the fields that
#: do not depend on the position, in field order, copied for each token.
_FIELDS: dict[tuple[str, str], dict] = {}
_FIELDS_LIMIT = 200_000  # distinct token readings kept (a few tens of MB at most); then started afresh
_new, _set_dict = object.__new__, object.__setattr__
_reading_template = builder(Morpheme)  # the template of a reading's fields (one per reading, not per token)


def _fields(surface: str, node) -> dict:
    """The position-free ``__dict__`` of one node's Morpheme (key, lemma, pos1-3, conjugation type and form,
    reading).  Parsing a node's features costs more than the whole parse, and a text repeats few readings: each
    is parsed once a process."""
    raw = node.feature_raw
    found = _FIELDS.get((surface, raw))
    if found is None:
        feature = node.feature
        lemma = getattr(feature, "lemma", None) or ""
        written_base = getattr(feature, "orthBase", None) or ""
        found = _reading_template(surface, lemma_key(lemma, surface, written_base), lemma, feature.pos1 or "",
                          feature.pos2 or "", feature.pos3 or "", feature.cType or "", feature.cForm or "",
                          getattr(feature, "kana", None) or "", 0, 0).__dict__
        if len(_FIELDS) >= _FIELDS_LIMIT:
            _FIELDS.clear()
        _FIELDS[(surface, raw)] = found
    return found


def tokenize(text: str, offset: int = 0) -> tuple[Morpheme, ...]:
    """Tokenise one sentence; offsets index ``text``, plus ``offset`` (the text's place in a longer one).

    The loop of :func:`_nodes` and :func:`_morpheme` written out in one (the same values, without a generator
    step and two calls per token: tokenising is most of the analysis's calls)."""
    tagger = getattr(_local, "tagger", None) or _tagger()
    find, known, new, set_dict = text.find, _FIELDS.get, _new, _set_dict
    morphemes = []
    append = morphemes.append
    position = 0
    for node in tagger(text):
        surface = node.surface
        start = find(surface, position) if surface else position
        if start < 0:
            start = position
        position = start + len(surface)
        fields = known((surface, node.feature_raw)) or _fields(surface, node)
        fields = {**fields, "start": start + offset, "end": position + offset}
        morpheme = new(Morpheme)
        set_dict(morpheme, "__dict__", fields)
        append(morpheme)
    return tuple(morphemes)


def token_at(text: str, position: int) -> Morpheme | None:
    """The token of ``tokenize(text)`` that covers character ``position`` of ``text``, or None.  Only that token is
    built: the nodes before it are read for their offsets alone, the nodes after it not at all (their starts never
    decrease)."""
    for node, surface, start, end in _nodes(text):
        if start > position:
            return None
        if position < end:
            return _morpheme(node, surface, start, end)
    return None


def _nodes(text: str):
    """(node, surface, start, end) of the tagger's nodes for ``text`` in order, offsets indexing ``text``."""
    position = 0
    for node in _tagger()(text):
        surface = node.surface
        start = text.find(surface, position) if surface else position
        if start < 0:
            start = position
        position = start + len(surface)
        yield node, surface, start, position


def _morpheme(node, surface: str, start: int, end: int) -> Morpheme:
    """The node's Morpheme at ``start``..``end``: its reading's fields copied (a dict copy in C), then the two
    positional ones, the same value as Morpheme(...) without a call per field."""
    fields = (_FIELDS.get((surface, node.feature_raw)) or _fields(surface, node)).copy()
    fields["start"] = start
    fields["end"] = end
    morpheme = _new(Morpheme)
    _set_dict(morpheme, "__dict__", fields)
    return morpheme


@functools.lru_cache(maxsize=65536)
def tokenize_word(word: str) -> tuple[Morpheme, ...]:
    """Tokenise a short dictionary word or ingredient name, cached (the values are immutable)."""
    return tokenize(word)


def word_keys(word: str) -> tuple[str, ...]:
    """The key sequence of a dictionary word, for building the matcher."""
    return tuple(m.key for m in tokenize_word(word))


_KANJI_CHARACTERS = ("\u4e00", "\u9fff"), ("\u3400", "\u4dbf"), ("\uf900", "\ufaff")


def is_hiragana_only(text: str) -> bool:
    """Whether every character of ``text`` is hiragana or the long-vowel mark ー (True for an empty text)."""
    return all("\u3040" <= ch <= "\u309f" or ch == "ー" for ch in text)


def has_kanji(text: str) -> bool:
    """Whether ``text`` has a kanji (CJK ideographs, extension A, compatibility ideographs, or 々)."""
    return any(low <= ch <= high for ch in text for low, high in _KANJI_CHARACTERS) or "々" in text


@functools.lru_cache(maxsize=65536)
def kana_spelling(word: str) -> str:
    """``word`` with each of its kanji words written in hiragana by UniDic's reading (玉ねぎ → たまねぎ,
    サラダ油 → サラダあぶら, 中火 → ちゅうび): how a recipe for children writes it.  Katakana stays katakana
    (カラメル is not からめる).  "" when the word has no kanji or a kanji word has no reading."""
    if not has_kanji(word):
        return ""
    parts = []
    for morpheme in tokenize_word(word):
        if has_kanji(morpheme.surface):
            if not morpheme.reading or morpheme.reading == "*":
                return ""
            parts.append(morpheme.reading.translate(_KATAKANA_TO_HIRAGANA))
        else:
            parts.append(morpheme.surface)
    return "".join(parts)


_KATAKANA_TO_HIRAGANA = {code_point: code_point - 0x60 for code_point in range(0x30A1, 0x30F7)}


#: Code types whose words get a kana spelling in the index: nouns, adverbs and heat words.  Verbs only as verbal
#: nouns with する (かねつする, かねつし): other kana verbs are conjugated, and UniDic reads them by their lemma
#: (いため → 炒める; a homophone lemma is kana_verbs.py's).
_READ_TYPES = frozenset("EUTAFCS")
#: Shortest kana spelling indexed: a one-kana word (ゆ, す, み) is a particle or a syllable of another word.
MIN_KANA_SPELLING = 2


_GODAN_CONTINUATIVE = dict(zip("くぐすつぬぶむるう", "きぎしちにびみりい"))
#: The stem of a godan verb's て/た form (音便): 切る → 切っ(て), 揉む → 揉ん(で), 焼く → 焼い(て).
_GODAN_EUPHONIC = dict(zip("るつうむぶぬくぐ", "っっっんんんいい"))
_COMPOUND_VERB = re.compile("^[\u3400-\u9fff]+[\u3041-\u3096]+[\u3400-\u9fff]+[\u3041-\u3096]+$")  # 回し入れる


def _verb_phrase_spellings(form: str) -> tuple[str, ...]:
    """Kana spellings of a verb form that UniDic splits when written in kana: a verbal noun with する (加熱する:
    かね|つ|する), a phrase with a noun and a particle (火を止める: ひ|を|とめる, ひ read as 碑) and a compound verb
    (回し入れる: まわし|いれる), in dictionary form and 連用形 (かねつし, ひをとめ, まわしいれ).  Other kana verbs are
    left to their lemma."""
    if not has_kanji(form):
        return ()
    tokens = tokenize_word(form)
    # a compound verb (回し入れる, 割り入れる): UniDic reads its kana spelling as two verbs or worse (まわし|いれる,
    # わりい|れる), so it is matched on the joined kana
    compound = len(tokens) == 1 and tokens[0].pos1 == "動詞" and bool(_COMPOUND_VERB.match(form))
    if len(tokens) < 2 and not form.endswith("する") and not compound:
        return ()
    if not form.endswith("する") and not any(m.pos1 == "助詞" for m in tokens) and not compound:
        return ()
    spelling = kana_spelling(form)
    if not spelling or tokens[-1].pos1 != "動詞":
        return ()
    last = tokens[-1]
    if spelling.endswith("する"):
        return spelling, spelling[:-2] + "し"
    if last.conj_type.startswith(("上一段", "下一段")) and spelling.endswith("る"):
        return spelling, spelling[:-1]
    if last.conj_type.startswith("五段") and spelling[-1] in _GODAN_CONTINUATIVE:
        euphonic = spelling[:-1] + _GODAN_EUPHONIC[spelling[-1]] if spelling[-1] in _GODAN_EUPHONIC else ""
        forms = (spelling, spelling[:-1] + _GODAN_CONTINUATIVE[spelling[-1]])
        return forms + (euphonic,) if euphonic and not compound else forms  # みずけをきっ|て: the te-form's stem
    return (spelling,)


def compound_verb_spellings(form: str) -> tuple[tuple[str, str], ...]:
    """For a compound verb written with kanji (回し入れる) that UniDic reads as one verb: (kana spelling, kanji
    form) of its dictionary form and of its 連用形 ((まわしいれる, 回し入れる), (まわしいれ, 回し入れ)); () otherwise."""
    if not _COMPOUND_VERB.match(form):
        return ()
    tokens = tokenize_word(form)
    if len(tokens) != 1 or tokens[0].pos1 != "動詞":
        return ()
    spellings = _verb_phrase_spellings(form)
    if len(spellings) != 2:
        return ()
    stem = form[:-1] + spellings[1][-1] if spellings[1][-1] != spellings[0][-1] else form[:-1]
    if tokens[0].conj_type.startswith(("上一段", "下一段")):
        stem = form[:-1]
    stem_tokens = tokenize_word(stem)
    if len(stem_tokens) != 1 or stem_tokens[0].pos1 != "動詞":
        return ()
    return (spellings[0], form), (spellings[1], stem)


@functools.lru_cache(maxsize=65536)
def reading_spellings(entry) -> tuple[str, ...]:
    """The kana spellings a vocabulary entry is also matched on (spec section 1: 玉ねぎ/たまねぎ are one
    word): :func:`kana_spelling` of each written form, for nouns, adverbs and heat words, two kana or more, and
    for a verbal noun with する or a verb phrase with a particle its dictionary form and 連用形 (かねつする,
    かねつし, ひをとめる, ひをとめ), three kana or more.  Cached per entry (a frozen row; the matcher asks for the
    same rows' spellings at every kana match)."""
    forms = (entry.word, *entry.variants)
    if entry.type.value == "V":
        spellings = []
        for form in forms:
            for written in _verb_phrase_spellings(form):
                if len(written) >= 3 and written not in forms and written not in spellings:
                    spellings.append(written)
        return tuple(spellings)
    if entry.type.value not in _READ_TYPES:
        return ()
    spellings = []
    for form in forms:
        spelling = kana_spelling(form)
        if len(spelling) >= MIN_KANA_SPELLING and spelling not in forms and spelling not in spellings:
            spellings.append(spelling)
    return tuple(spellings)


#: Okurigana a compound noun may be written without (卵焼き鍋/卵焼鍋, 溶き卵/溶卵, 切り身/切身): one kana between
#: two kanji, never a particle (鍋に油 is two words).
_OKURIGANA_IN_COMPOUND = re.compile("(?<=[\u3400-\u9fff])[きしりちみいげけえめびぎじひ](?=[\u3400-\u9fff])")


def without_okurigana(form: str) -> str:
    """``form`` with the okurigana inside its compound left out, as old cookbooks and some writers spell it
    (卵焼き鍋 → 卵焼鍋, 干し椎茸 → 干椎茸); "" when it has none or too little would be left."""
    folded = _OKURIGANA_IN_COMPOUND.sub("", form)
    return folded if folded != form and len(folded) >= 3 else ""


#: id(entry) -> (entry, its kana spellings, its written forms, the kanji of those): what :func:`reading_fits` reads
#: of a vocabulary row, made once per row.  A pure function of the row (the row itself is held in the value, so
#: its id cannot be reused while it is here); hashing a row (all its fields) cost more than the test itself.
_ENTRY_FORMS: dict[int, tuple] = {}
_ENTRY_FORMS_LIMIT = 100_000  # rows kept; then started afresh


def _entry_forms(entry) -> tuple:
    found = _ENTRY_FORMS.get(id(entry))
    if found is None or found[0] is not entry:
        forms = (entry.word, *entry.variants)
        found = (entry, reading_spellings(entry), forms, frozenset(kanji_in("".join(forms))))
        if len(_ENTRY_FORMS) >= _ENTRY_FORMS_LIMIT:
            _ENTRY_FORMS.clear()
        _ENTRY_FORMS[id(entry)] = found
    return found


@functools.lru_cache(maxsize=65536)
def _lemma_kanji(lemma: str) -> frozenset[str]:
    """:func:`kanji_in` of a token's lemma, once per lemma (a pure function of the word)."""
    return frozenset(kanji_in(lemma))


def spelled_in_kana(entries, surfaces: list[str]) -> bool:
    """Whether tokens ``surfaces`` (two or more, three kana or more in all) spell one of the entries in kana:
    UniDic splits a kana word it does not know into function words (ちゅうび → ちゅう|び, よわび → よ|わび),
    which no code may start on, unless they spell a vocabulary word's reading whole."""
    joined = "".join(surfaces)
    return len(surfaces) >= 2 and len(joined) >= 3 and any(joined in _entry_forms(entry)[1] for entry in entries)


def reading_fits(entries, morphemes, start: int, size: int) -> tuple:
    """The entries a span may be, where some match it only by a kana spelling (:func:`reading_spellings`).

    Several tokens are UniDic's split of a kana word it did not know (ちゅう|び, かね|つ|する, でん|し|レンジ): kept
    when they spell three kana or more (し|た is did, not 舌).  One token is a word UniDic
    knows: kept when UniDic's lemma for it shares a kanji with the entry's forms or has none, so a homophone
    stays itself (ラップなし: 無し, no 梨)."""
    if size == 1:
        token = morphemes[start]
        lemma_kanji = _lemma_kanji(token.lemma or "")
        if not lemma_kanji:
            return entries
        surface = token.surface
    else:
        lemma_kanji = frozenset()
        surface = "".join([token.surface for token in morphemes[start:start + size]])
    long_enough = len(surface) >= 3
    kept = []
    for entry in entries:
        _, spellings, forms, form_kanji = _ENTRY_FORMS.get(id(entry)) or _entry_forms(entry)
        if surface not in spellings or surface in forms:
            kept.append(entry)  # matched as written
        elif lemma_kanji & form_kanji if size == 1 else long_enough:
            kept.append(entry)
    return entries if type(entries) is tuple and len(kept) == len(entries) else tuple(kept)
