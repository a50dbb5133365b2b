"""Ways of writing a step that keep its meaning, folded to the plain form before the analysis reads it.

spec/motion-codes.md section 1: a word is matched on its dictionary form, script variants are one word, and
quantities in a step are not codes.  Recipes written for children, old cookbooks and OCR'd pages spell the same
steps differently; each function here folds one such way of writing:

* a line that ends inside a sentence (after 、) continues on the next line (print wraps a long sentence);
* furigana, a reading in brackets right after the kanji it reads (包丁（ほうちょう）), is dropped;
* pre-1946 kanji forms (燒く, 鹽) are written in their current forms (vocab/variants/old_kanji.tsv);
* kanji numerals and full-width digits of a quantity (十五分, 一〇分, 大さじ二, ２分) are written in digits.

:func:`normalise_recipe` applies them to every step before sentence splitting.
"""

from __future__ import annotations

import dataclasses
import functools
import re

from kitchen_planner.analysis.morphology import has_kanji, tokenize
from kitchen_planner.analysis.textnorm import katakana_to_hiragana
from kitchen_planner.paths import REPOSITORY_ROOT
from kitchen_planner.types import Recipe

OLD_KANJI_TABLE = REPOSITORY_ROOT / "vocab" / "variants" / "old_kanji.tsv"


def normalise_recipe(recipe: Recipe) -> Recipe:
    """The recipe with every step's text folded by :func:`normalise_step` (the same object when none changes)."""
    steps = tuple(dataclasses.replace(step, text=normalise_step(step.text)) for step in recipe.steps)
    if all(new.text == old.text for new, old in zip(steps, recipe.steps)):
        return recipe
    return dataclasses.replace(recipe, steps=steps)


def normalise_step(text: str) -> str:
    """One step's text with broken lines joined, furigana dropped, old kanji and kanji quantities folded."""
    text = join_broken_lines(text)
    text = drop_furigana(text)
    text = fold_old_kanji(text)
    return digits_in_quantities(text)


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


# --------------------------------------------------------------------------
# Old kanji


@functools.lru_cache(maxsize=1)
def old_kanji() -> dict[int, str]:
    """The old-form -> current-form table (vocab/variants/old_kanji.tsv: current, old), for str.translate."""
    table: dict[int, str] = {}
    for line in OLD_KANJI_TABLE.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        current, old = line.split("\t")[:2]
        table[ord(old)] = current
    return table


def fold_old_kanji(text: str) -> str:
    """Kanji in their pre-1946 forms written in the current forms (燒く → 焼く, 鹽 → 塩)."""
    return text.translate(old_kanji())


# --------------------------------------------------------------------------
# Numerals

_KANJI_DIGITS = {ch: value for value, ch in enumerate("〇一二三四五六七八九")}
_KANJI_DIGITS["零"] = 0
_KANJI_UNITS = {"十": 10, "百": 100, "千": 1000}
_NUMERAL = "[〇零一二三四五六七八九十百千]+"
#: Units and counters a quantity's number comes before (a duration, temperature or count is an S code).
#: A counter that a kana continues into another word is not one: 一回し (a swirl, 回す), 一分け, 一片付け, 一合わせ,
#: 一杯に (full).
_AFTER = (r"(?=分(?![けかき])|秒|時間|度|℃|個|本(?!当)|枚|回(?![しすさせ])|切れ|片(?!付)|粒|杯(?!に)|合(?![わいう])"
          r"|グラム|ミリ|センチ|キロ|cc|CC|g|ml|mL|〜)")
_QUANTITY = re.compile(rf"(?:(?<=大さじ)|(?<=小さじ)|(?<=カップ)|(?<=約))({_NUMERAL})|({_NUMERAL}){_AFTER}")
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
    if not any(ch in _KANJI_DIGITS or ch in _KANJI_UNITS for ch in text):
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
            if numeral == "十" and after.startswith("分") and not after[1:].startswith(_TEN_MINUTES_AFTER) \
                    and text[max(0, match.start() - 1):match.start()] not in ("約", "〜", "~"):
                return numeral
        return str(value)

    return _QUANTITY.sub(replace, text)
