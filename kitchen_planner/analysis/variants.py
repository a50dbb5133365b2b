"""Ways of writing a step that keep its meaning, folded to the plain form before the analysis reads it.

spec/motion-codes.md section 1: a word is matched on its dictionary form, script variants are one word, and
quantities in a step are not codes.  Recipes written for children, old cookbooks and OCR'd pages spell the same
steps differently; each function here folds one such way of writing:

* a line that ends inside a sentence (after 、) continues on the next line (print wraps a long sentence);
* furigana, a reading in brackets right after the kanji it reads (包丁（ほうちょう）), is dropped, and so are ruby
  readings in 《》 and the bars OCR leaves inside a word (火｜から);
* pre-1946 kanji forms (燒く, 鹽) are written in their current forms (vocab/variants/old_kanji.tsv);
* pre-1946 kana spellings (歴史的仮名遣い: 洗ひ, 調へ, 合はせ, 切つて, さつと, やゝ) are written as today;
* kanji numerals and full-width digits of a quantity (十五分, 一〇分, 大さじ二, ２分) are written in digits;
* dialect endings and particles, humble auxiliaries and obligations are written in the standard plain form
  (炒めるとよ, 水ば入れて, 加熱いたします, 入れなければならない), and inline markdown emphasis and emoji
  selectors are dropped (**強火**で → 強火で), emphatic doubled sound words written plainly (もっちもち → もちもち:
  analysis/registers.py).

:func:`normalise_recipe` applies them to every step before sentence splitting.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import unicodedata

from kitchen_planner.analysis.morphology import has_kanji, token_at, tokenize
from kitchen_planner.analysis.registers import fold_decoration, fold_emphatic_doubling, fold_registers
from kitchen_planner.analysis.textnorm import katakana_to_hiragana
from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT
from kitchen_planner.types import Recipe
from kitchen_planner.vocab_tables import read_table

OLD_KANJI_TABLE = REPOSITORY_ROOT / "vocab" / "variants" / "old_kanji.tsv"


def normalise_recipe(recipe: Recipe) -> Recipe:
    """The recipe with every step's text folded by :func:`normalise_step` (the same object when none changes)."""
    steps = tuple(dataclasses.replace(step, text=normalise_step(step.text)) for step in recipe.steps)
    if all(new.text == old.text for new, old in zip(steps, recipe.steps)):
        return recipe
    return dataclasses.replace(recipe, steps=steps)


def normalise_step(text: str) -> str:
    """One step's text with broken lines joined, furigana dropped, old kanji, old kana spellings and kanji
    quantities folded."""
    text = join_broken_lines(text)
    text = drop_ruby_marks(text)
    text = drop_furigana(text)
    text = fold_old_kanji(text)
    text = fold_historical_kana(text)
    text = digits_in_quantities(text)
    text = fold_registers(fold_emphatic_doubling(fold_decoration(text)))
    return kanji_for_kana_ni(text)


# --------------------------------------------------------------------------
# Lines

#: The commas a sentence does not end at: a line ending in one continues on the next (the reader's JSON-LD split too).
CONTINUING_COMMAS = "、，,"
_BROKEN_LINE = re.compile(rf"([{CONTINUING_COMMAS}])[ \t\u3000]*\r?\n[ \t\u3000]*(?=\S)")


def continues_line(texts: list[str]) -> bool:
    """Whether the line after ``texts`` (a step's lines so far) continues it: the last one ends in a comma.
    The reader asks this where a line would otherwise start a step of its own (one step a line)."""
    return bool(texts) and texts[-1].rstrip().endswith(tuple(CONTINUING_COMMAS))


def join_broken_lines(text: str) -> str:
    """A line ending in a comma (、，,) joined to the next: no sentence ends at a comma."""
    return _BROKEN_LINE.sub(r"\1", text) if "\n" in text else text


# --------------------------------------------------------------------------
# Furigana

_KANA_IN_BRACKETS = re.compile(r"[（(]([\u3041-\u3096\u30a1-\u30faー]+)[）)]")


def drop_furigana(text: str) -> str:
    """Drop a bracketed kana reading right after the word it reads (鍋（なべ）に → 鍋に).

    The brackets go only when their kana equal UniDic's reading of the one to three words just before them and
    those words have a kanji: 卵（といたもの） (an explanation, not a reading) stays.
    """
    if "（" not in text and "(" not in text:
        return text
    out = []
    position = 0
    for match in _KANA_IN_BRACKETS.finditer(text):
        before = text[position:match.start()]
        if _reads(text[:match.start()], katakana_to_hiragana(match.group(1))):
            out.append(before)
        else:
            out.append(text[position:match.end()])
        position = match.end()
    out.append(text[position:])
    return "".join(out)


def _reads(before: str, reading: str) -> bool:
    """Whether ``reading`` is the reading of the last one to three words of ``before``, with a kanji in them."""
    if not before or not has_kanji(before[-6:]):
        return False
    tokens = tokenize(before[-12:])
    spelled = ""
    read = ""
    for token in reversed(tokens[-3:]):
        if not token.reading:
            return False
        spelled = token.surface + spelled
        read = katakana_to_hiragana(token.reading) + read
        if read == reading:
            return has_kanji(spelled)
        if len(read) >= len(reading):
            return False
    return False


#: Aozora-style ruby: ｜ opens the base, 《》 hold the reading (｜鍋《なべ》, 玉葱《たまねぎ》); a ｜ or | left between
#: two Japanese characters by OCR is a rule line, not a character (火｜から下ろす).
_RUBY_BASE_BAR = re.compile(r"[｜|](?=[^《》｜|\s]{1,20}《)")
_RUBY_READING = re.compile(r"《[\u3041-\u3096\u30a1-\u30faー]+》")
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_STRAY_BAR = re.compile(r"(?=[｜|])(?<=[\u3041-\u30ff\u3400-\u9fff々])[｜|](?=[\u3041-\u30ff\u3400-\u9fff々])")


def drop_ruby_marks(text: str) -> str:
    """Ruby readings in 《》 and the bars that open their bases or that OCR left inside a word, dropped
    (玉葱《たまねぎ》を → 玉葱を, 火｜から下ろす → 火から下ろす)."""
    if "《" in text:
        text = _RUBY_BASE_BAR.sub("", text)
        text = _RUBY_READING.sub("", text)
    return _STRAY_BAR.sub("", text) if "｜" in text or "|" in text else text


# --------------------------------------------------------------------------
# Old kanji


@functools.lru_cache(maxsize=1)
def old_kanji() -> dict[int, str]:
    """The old-form -> current-form table (vocab/variants/old_kanji.tsv: new, old), for str.translate (E202 a
    malformed table, E226 an old form that is not one character)."""
    table: dict[int, str] = {}
    for row in read_table(OLD_KANJI_TABLE, ("new", "old")).rows:
        current, old = row.cells
        if len(old) != 1 or not current:
            raise VocabularyError(f"column 2 (old) must be one character and column 1 (new) its current form, not "
                                  f"{row.text!r}", path=str(OLD_KANJI_TABLE), line=row.line, code="E226")
        table[ord(old)] = current
    return table


def fold_old_kanji(text: str) -> str:
    """Kanji in their pre-1946 forms written in the current forms (燒く → 焼く, 鹽 → 塩)."""
    if not _old_kanji_search()(text):
        return text  # (most texts have none: a character-class scan, not a table look-up per character)
    return text.translate(old_kanji())


@functools.lru_cache(maxsize=1)
def _old_kanji_search():
    """The ``search`` of a character class of every old form of :func:`old_kanji`."""
    return re.compile("[" + "".join(re.escape(chr(code)) for code in sorted(old_kanji())) + "]").search


# --------------------------------------------------------------------------
# Old kana spellings

#: Kana iteration marks: ゝ repeats the kana before, ゞ repeats it voiced (やゝ → やや, くゞる → くぐる).
_ITERATION = re.compile("([\u3041-\u3096])([ゝゞ])")
#: Kana of the old spelling written otherwise today, everywhere (ゐ, ゑ) or only where UniDic then reads a word
#: (hiragana after a kanji: 洗ひ → 洗い, 洗ふ → 洗う, 調へ → 調え, 合はせ → 合わせ, 切つて → 切って; さつと → さっと).
_ALWAYS_MODERN = str.maketrans({"ゐ": "い", "ゑ": "え"})
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_OLD_KANA = re.compile("(?=[ひふへほはつ])(?:(?<=[\u3400-\u9fff々])(?:[ひふへほ]|は(?=せ)|つ(?=[てた]))"
                       "|(?<=[\u3041-\u3096])つ(?=[てたとぷぱ]|く[りら]))")
_MODERN_KANA = {"ひ": "い", "ふ": "う", "へ": "え", "ほ": "お", "は": "わ", "つ": "っ"}
_WORD_CLASSES = ("動詞", "形容詞", "副詞")


def fold_historical_kana(text: str) -> str:
    """Kana of the old spelling (歴史的仮名遣い) written as today: iteration marks spelled out and ゐ/ゑ as い/え
    always; ひ ふ へ ほ after a kanji as い う え お and はせ as わせ where UniDic then reads a verb, adjective or
    adverb through that kana and did not before (洗ひ → 洗い, 味を調へ → 調え; 鍋へ stays: 鍋え reads no word);
    つ after a kanji before て/た, or second in a kana adverb (さつと, たつぷり), as っ where UniDic then reads a word
    through it (切つて → 切って, 煮詰まつたら → 煮詰まったら; 立つ stays)."""
    if "ゝ" in text or "ゞ" in text:
        text = _ITERATION.sub(lambda m: m.group(1) + (m.group(1) if m.group(2) == "ゝ" else _voiced(m.group(1))),
                              text)
    text = text.translate(_ALWAYS_MODERN)
    found = [m.start() for m in _OLD_KANA.finditer(text)]
    if not found:
        return text
    # The respelling is tried first and the text as written read only when UniDic reads a word through the
    # modern kana: most candidates (分ほど → 分おど) read none, and then the written reading cannot matter.
    for position in found:
        old = text[position]
        if old == "つ" and position >= 3 and text[position - 3:position - 1] == text[position - 1:position + 1]:
            continue  # a doubled sound word (ぷつぷつと, ふつふつ)
        candidate = text[:position] + _MODERN_KANA[old] + text[position + 1:]
        word = token_at(candidate, position)
        if word is None or word.pos1 not in _WORD_CLASSES or word.start >= position:
            continue
        written = token_at(text, position)
        if old == "つ":
            if written is not None and written.start < position and written.end > position + 1:
                continue  # a word spelled through the つ as written (まつたけ, かつて)
            if written is not None and written.pos1 == "動詞" and written.end == position + 1 and \
                    written.conj_form.startswith(("終止形", "連体形")) and text[position + 1:position + 2] == "と":
                continue  # a verb ending in つ before the conditional と (時間がたつと)
        elif written is not None and written.pos1 in _WORD_CLASSES and written.start < position:
            continue  # read as a word already (補ふ is UniDic's 補う)
        text = candidate
    return text


def _token_at(tokens, position: int):
    """The token that covers character ``position``, or None."""
    return next((token for token in tokens if token.start <= position < token.end), None)


def _voiced(kana: str) -> str:
    """The voiced kana of ``kana`` (く → ぐ), or ``kana`` itself when it has none."""
    voiced = chr(ord(kana) + 1)
    return voiced if unicodedata.normalize("NFD", voiced) != voiced else kana


# --------------------------------------------------------------------------
# 煮 written in kana

#: Where a clause or an adverbial of time ends, so that a に after it cannot be a particle: the start, a comma,
#: a space, ほど/くらい (about), a duration's unit (2分にる, 30秒ほどにたら, 、にたったら).
# (The lookahead (?=に) first is the same pattern: every alternative before に is zero-width, so a match starts at a
# に; it lets the engine leave every other position at once instead of trying the thirteen lookbehinds, 6x faster.)
_BEFORE_CLAUSE_NI = re.compile("(?=に)(?:^|(?<=[、，,。 \u3000])|(?<=ほど)|(?<=くらい)|(?<=ぐらい)|(?<=程)|(?<=\\d分)|(?<=\\d秒)"
                               "|(?<=時間)|(?<=ふん)|(?<=ぷん)|(?<=びょう))に(?=[\u3041-\u3096])")


_AFTER_PARTICLE_NI = ("な", "す", "し", "さ", "せ")


def kanji_for_kana_ni(text: str) -> str:
    """煮 of 煮る, 煮立つ, 煮込む written in kana at the start of a clause (、にたったら, 2分にる, 10ぷんほどにます),
    where UniDic may read the に as a particle: written 煮 where UniDic then reads a verb of 煮 starting there,
    followed by its ending (not 10分にする: 煮|する is no verb form)."""
    if "に" not in text:
        return text
    found = [m.start() for m in _BEFORE_CLAUSE_NI.finditer(text)]
    if not found:
        return text
    for position in found:
        if text.startswith(_AFTER_PARTICLE_NI, position + 1):
            continue  # これくらいになる, 10分にする: the particle に before なる/する
        written = token_at(text, position)
        if written is None or written.start != position or \
                written.pos1 not in ("助詞", "助動詞") and not written.lemma.startswith("煮"):
            continue  # (read as 煮る here, it is written 煮 too: the extractor reads the text after a number alone)
        candidate = text[:position] + "煮" + text[position + 1:]
        respelled = tokenize(candidate)
        verb = _token_at(respelled, position)
        if verb is None or verb.start != position or verb.pos1 != "動詞" or not verb.lemma.startswith("煮"):
            continue
        after = _token_at(respelled, verb.end)
        if verb.end - verb.start >= 2 or after is not None and (after.pos1 == "助動詞" or after.surface in ("て", "で")):
            text = candidate  # 煮る, 煮立っ|たら, 煮|ます; not 煮|する (10分にする)
    return text


# --------------------------------------------------------------------------
# Numerals

_KANJI_DIGITS = {ch: value for value, ch in enumerate("〇一二三四五六七八九")}
_KANJI_DIGITS["零"] = 0
_KANJI_UNITS = {"十": 10, "百": 100, "千": 1000}
_NUMERAL_CHARACTERS = frozenset(_KANJI_DIGITS) | frozenset(_KANJI_UNITS)
_NUMERAL = "[〇零一二三四五六七八九十百千]+"
#: Units and counters a quantity's number comes before (a duration, temperature or count is an S code).
#: A counter that a kana continues into another word is not one: 一回し (a swirl, 回す), 一分け, 一片付け, 一合わせ,
#: 一杯に (full).
_AFTER = (r"(?=分(?![けかき])|秒|時間|度|℃|個|本(?!当)|枚(?!肉)|回(?![しすさせ])|切れ|片(?!付)|粒|杯(?!に)|合(?![わいう])|寸"
          r"|グラム|ミリ|センチ|キロ|cc|CC|g|ml|mL|〜)")
# (the lookahead first is the same pattern, every match starting so: it lets the engine leave other positions at once)
_QUANTITY = re.compile(rf"(?={_NUMERAL})(?:(?:(?<=大さじ)|(?<=小さじ)|(?<=カップ)|(?<=約))({_NUMERAL})|({_NUMERAL}){_AFTER})")
#: 一寸 followed by these is a length (one sun, about 3 cm: 一寸角, 一寸五分位に切る), not ちょっと (a little).
_LENGTH_AFTER_ISSUN = re.compile(r"角|[〇一二三四五六七八九\d]分|位|程|くらい|ぐらい|ばかり|の(?:長さ|厚さ|幅|大きさ)|長さ|厚さ|幅|に切")
#: 十分 followed by these is ten minutes (十分ほど煮る); otherwise it is じゅうぶん (enough: 十分に冷ます).
_TEN_MINUTES_AFTER = ("ほど", "程", "くらい", "ぐらい", "位", "前後", "間", "〜", "~")


def kanji_value(numeral: str) -> int | None:
    """The value of a kanji numeral, positional (三〇〇) or with 十/百/千 (三百, 百八十); None if malformed."""
    if not numeral:
        return None
    if all(ch in _KANJI_DIGITS for ch in numeral):
        return int("".join(str(_KANJI_DIGITS[ch]) for ch in numeral))
    total, digit = 0, None
    for ch in numeral:
        if ch in _KANJI_DIGITS:
            if digit is not None:
                return None  # 二三百: digits run together before a unit
            digit = _KANJI_DIGITS[ch]
        elif ch in _KANJI_UNITS:
            total += (1 if digit is None else digit) * _KANJI_UNITS[ch]
            digit = None
        else:
            return None
    return total + (digit or 0)


def digits_in_quantities(text: str) -> str:
    """Kanji numerals of quantities written in digits: after 大さじ/小さじ/カップ/約, or before a unit or counter.

    Words that begin with a numeral stay as written: 一口大 has no unit after it, 一度 and 一回 are once, 二度揚げ
    and a single-digit 度 are not temperatures, and 十分 is ten minutes only before ほど/くらい/間 or after 約.
    """
    if _NUMERAL_CHARACTERS.isdisjoint(text):  # (a set look-up per character, not a generator step)
        return text

    def replace(match: re.Match) -> str:
        numeral = match.group(1) or match.group(2)
        value = kanji_value(numeral)
        if value is None:
            return numeral
        after = text[match.end():]
        if match.group(2):
            if after.startswith("度") and value < 10 or numeral == "一" and after.startswith("回"):
                return numeral  # 一度, 一回 (once) are adverbs; a temperature of one digit is no oven's
            if numeral == "一" and after.startswith("寸") and not _LENGTH_AFTER_ISSUN.match(after, 1):
                return numeral  # 一寸 is also ちょっと (a little): a length only before 角, 五分, 位, の長さ ...
            if numeral == "十" and after.startswith("分") and not after[1:].startswith(_TEN_MINUTES_AFTER) \
                    and text[max(0, match.start() - 1):match.start()] not in ("約", "〜", "~"):
                return numeral
        return str(value)

    return _QUANTITY.sub(replace, text)
