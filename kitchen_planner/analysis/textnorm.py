"""Text normalisation shared by every stage: width and wave-dash folding, kana folding, sentence splitting.

The one normaliser of the toolkit: analysis output and evaluation both fold 〜, ～, ~ and ∼ to 〜.
"""

from __future__ import annotations

import re
import unicodedata


def fold_width(text: str) -> str:
    """Fold full-width ASCII (digits, letters, brackets, marks) to half-width and
    half-width katakana to full-width (NFKC), keeping the wave dash as 〜.

    Circled numbers (①) become plain digits; ~ and ～ both become 〜.
    """
    if _HAS_NEGATIVE_CIRCLED(text):
        text = text.translate(_NEGATIVE_CIRCLED)
    text = unicodedata.normalize("NFKC", text)
    # str.translate looks every character up: only when a wave dash to fold is there (after NFKC, ～ is ~)
    return text.translate(_WAVE_DASHES) if "~" in text or "∼" in text or "〰" in text else text


_NEGATIVE_CIRCLED = {0x2776 + number: str(number + 1) for number in range(10)}  # ❶..❿ -> 1..10 (NFKC keeps them)
_HAS_NEGATIVE_CIRCLED = re.compile("[\u2776-\u277f]").search
_WAVE_DASHES = str.maketrans({"~": "〜", "∼": "〜", "〰": "〜"})  # after NFKC, ～ is already ~
_KATAKANA_TO_HIRAGANA = {code_point: code_point - 0x60 for code_point in range(0x30A1, 0x30F7)}


def katakana_to_hiragana(text: str) -> str:
    """Katakana to hiragana (ー and other marks unchanged)."""
    return text.translate(_KATAKANA_TO_HIRAGANA)


_SENTENCE_END = "。！？!?．"
_OPEN = "「（(『【［["
_CLOSE = "」）)』】］]"


def split_sentences(text: str) -> list[tuple[str, bool]]:
    """Split a step into sentences at 。！？!?． and line breaks (spec 3a rule 1).

    Text inside 「」, （）, () belongs to its sentence.  Returns (sentence, ended)
    pairs: ``ended`` is True when the sentence closed with a punctuation mark
    rather than a line break or the end of the text.
    """
    sentences: list[tuple[str, bool]] = []
    depth = 0
    current: list[str] = []

    def flush(ended: bool) -> None:
        sentence = "".join(current).strip()
        if sentence:
            sentences.append((sentence, ended))
        current.clear()

    decorating = False  # right after a sentence's end mark: emoji there decorate it (…完成！🎉 次は…)
    for ch in text:
        if decorating:
            if _is_pictograph(ch) and sentences:
                sentences[-1] = (sentences[-1][0] + ch, True)
                continue
            if ch in " \u3000" and sentences:
                continue
            decorating = False
        if ch in _OPEN:
            depth += 1
        elif ch in _CLOSE and depth:
            depth -= 1
        if ch in "\r\n":
            depth = 0
            flush(False)
            continue
        current.append(ch)
        if ch in _SENTENCE_END and depth == 0:
            flush(True)
            decorating = True
    flush(False)
    # Glue runs of terminal punctuation (出来上がり!!) and lone marks to the sentence before, and a closing bracket
    # whose opening one is not there (…置く。』 of an OCR'd page) too.
    merged: list[tuple[str, bool]] = []
    for sentence, ended in sentences:
        if merged and all(c in _SENTENCE_END or c in _CLOSE for c in sentence):
            merged[-1] = (merged[-1][0] + sentence, True)
        else:
            merged.append((sentence, ended))
    return merged


def _is_pictograph(ch: str) -> bool:
    """An emoji or pictograph, or a joiner or selector inside one; not the marks recipes use for groups and tips
    (★, ◆, ■, ●: the geometric shapes and stars), nor ©, ® and ™ (credits)."""
    if ch in "\u200d\ufe0e\ufe0f\u20e3" or "\U0001F3FB" <= ch <= "\U0001F3FF":
        return True
    return ch >= "\u2300" and unicodedata.category(ch) == "So" and not ("\u25a0" <= ch <= "\u25ff" or ch in "★☆")


def has_japanese(text: str) -> bool:
    """Whether ``text`` has kana or a CJK ideograph (a character class this wide takes ms to compile)."""
    return any("\u3040" <= c <= "\u30ff" or "\u3400" <= c <= "\u9fff" or "\uf900" <= c <= "\ufaff" for c in text)
