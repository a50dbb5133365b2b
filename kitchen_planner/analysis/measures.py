"""Numbers with units, parsed one way everywhere: ingredient quantities, and S codes (durations, temperatures, counts).

The S units (分, 秒, 時間, 度 with ℃/°C/°, 回, ...) and the seconds a duration unit stands for come from
the S table (``vocab/S.tsv``: ``kind`` duration / temperature / count, column ``seconds``), so a unit
added there is recognised by extraction and by the planner alike.  Quantity units (g, 個, 尾, 合, ...) are
:data:`QUANTITY_UNITS`, one list for the ingredient list and for quantities written inside a step.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass
from typing import Iterable

from kitchen_planner.types import CodeType, VocabEntry

#: Units of ingredient quantities (ingredient lists, and quantities inside steps, which are not codes).
QUANTITY_UNITS = ("g", "kg", "mg", "cc", "ml", "l", "dl", "cm", "mm", "カップ", "個", "本", "枚", "袋", "片", "合",
                  "丁", "束", "株", "玉", "缶", "パック", "杯", "切れ", "房", "かけ", "つ", "尾", "匹", "粒", "さじ", "箱",
                  "膳", "人分", "cup", "tbsp", "tsp", "節", "切", "把", "尾分", "羽", "個分", "本分", "枚分")
#: Spoon measures, written before their number (大さじ1).
SPOON_UNITS = {"大さじ": "大さじ", "大匙": "大さじ", "大スプーン": "大さじ", "大": "大さじ",
               "小さじ": "小さじ", "小匙": "小さじ", "小スプーン": "小さじ", "小": "小さじ"}
#: Measuring containers before a number (計量カップ1杯, 茶碗1杯分): the span is a quantity, not a U or T code
#: (spec section 1: quantities inside a step are no codes).  A ladle or spoon before a number stays a tool:
#: 「生地をお玉1杯分流し入れる」 pours with the ladle (gold webstyle dev b12: T:お玉).
MEASURE_WORDS = ("計量カップ", "計量スプーン", "カップ", "お茶碗", "茶碗", "コップ")
#: Units that only appear inside steps and are never codes: power and percentages.
STEP_ONLY_UNITS = ("W", "w", "%")

_S_UNIT_KINDS = ("duration", "temperature", "count")


@dataclass(frozen=True)
class SUnits:
    """The S table's units: every written form -> its headword, and the seconds of a duration unit."""

    headword_by_form: tuple[tuple[str, str], ...]
    seconds_by_headword: tuple[tuple[str, float], ...]

    @functools.cached_property
    def number_pattern(self) -> re.Pattern[str]:
        """A number (or a range 2〜3) followed by one of the units: 3分, 180度, 2回, 1〜2時間."""
        forms = sorted((form for form, _ in self.headword_by_form), key=len, reverse=True)
        alternatives = "|".join(re.escape(form) for form in forms) or r"(?!)"
        return re.compile(rf"(?=\d)(?<![\d./])(\d+(?:\.\d+)?)(?:\s*[〜\-]\s*(\d+(?:\.\d+)?))?\s*({alternatives})(?!の\d|\d)")

    @functools.cached_property
    def duration_part_pattern(self) -> re.Pattern[str]:
        """One number with a duration unit (groups: number, unit as written): 1分, 30秒, 1.5時間."""
        forms = sorted((form for form, head in self.headword_by_form if self.seconds(head) is not None),
                       key=len, reverse=True)
        return re.compile(rf"(\d+(?:\.\d+)?)\s*({'|'.join(re.escape(form) for form in forms) or '(?!)'})")

    @functools.cached_property
    def compound_duration_pattern(self) -> re.Pattern[str]:
        """Durations written as one, each number with its unit: 1分30秒, 1時間30分, 1時間20分30秒."""
        part = self.duration_part_pattern.pattern
        return re.compile(rf"(?=\d)(?<![\d./]){part}(?:\s*{part})+(?!\d)")

    def compound_duration(self, text: str) -> tuple[tuple[str, str], ...] | None:
        """(number, unit headword) of each part of a compound duration, larger units first; None otherwise."""
        match = self.compound_duration_pattern.fullmatch(text.strip())
        if not match:
            return None
        parts = tuple((number, self.headword(unit))
                      for number, unit in self.duration_part_pattern.findall(match.group(0)))
        sizes = [self.seconds(unit) or 0.0 for _, unit in parts]
        return parts if all(a > b for a, b in zip(sizes, sizes[1:])) else None

    def headword(self, form: str) -> str:
        return dict(self.headword_by_form).get(form, form)

    def seconds(self, headword: str) -> float | None:
        return dict(self.seconds_by_headword).get(headword)


def s_units(rows: Iterable[VocabEntry]) -> SUnits:
    """The units among S rows (kinds duration, temperature, count)."""
    forms: dict[str, str] = {}
    seconds: dict[str, float] = {}
    for entry in rows:
        if entry.type != CodeType.S or entry.attribute("kind") not in _S_UNIT_KINDS:
            continue
        for form in (entry.word, *entry.variants):
            forms.setdefault(form, entry.word)
        if entry.attribute("kind") == "duration" and entry.attribute("seconds"):
            seconds[entry.word] = float(entry.attribute("seconds"))
    return SUnits(tuple(forms.items()), tuple(seconds.items()))


@functools.lru_cache(maxsize=4)
def default_s_units() -> SUnits:
    """The units of the default motion code database's S table (rows-only load, no tokeniser)."""
    from kitchen_planner.analysis.vocabulary import load_tables  # the loader needs this module's callers first

    return s_units(load_tables(None, (CodeType.S,))[CodeType.S])


def parse_duration_s(text: str, units: SUnits | None = None) -> float | None:
    """Seconds in an S code like ``3分``, ``30秒``, ``1時間``, ``2〜3分`` (the lower bound), ``1分30秒`` (the sum);
    None if not a duration."""
    units = units if units is not None else default_s_units()
    parts = units.compound_duration(text)
    if parts:
        return sum(float(number) * (units.seconds(unit) or 0.0) for number, unit in parts)
    match = units.number_pattern.match(text.strip().replace("~", "〜").replace("～", "〜"))
    if not match:
        return None
    per_unit = units.seconds(units.headword(match.group(3)))
    return None if per_unit is None else float(match.group(1)) * per_unit


def step_quantity_pattern() -> re.Pattern[str]:
    """Quantities written inside a step (大さじ1, 100g, 2〜3個, 600W, お玉1杯): spans that give no code."""
    spoons = "|".join(re.escape(s) for s in sorted((s for s in SPOON_UNITS if len(s) > 1), key=len, reverse=True))
    units = sorted({*QUANTITY_UNITS, *(u.upper() for u in QUANTITY_UNITS if u.isascii()), *STEP_ONLY_UNITS},
                   key=len, reverse=True)
    unit_alternatives = "|".join(re.escape(u) for u in units)
    measures = "|".join(re.escape(m) for m in sorted(MEASURE_WORDS, key=len, reverse=True))
    # every match starts with a spoon's or measure word's first character or a digit: the lookahead of those first
    # is the same pattern, and lets the engine leave other positions at once (the second part opens with a lookbehind)
    first = "".join(re.escape(c) for c in sorted({s[0] for s in SPOON_UNITS if len(s) > 1} |
                                                  {m[0] for m in MEASURE_WORDS}))
    return re.compile(
        rf"(?=[{first}]|\d)(?:(?:{spoons}|{measures})\s*\d+(?:\.\d+)?(?:/\d+)?(?:\s*[〜\-]\s*\d+(?:/\d+)?)?(?:杯)?"
        rf"|(?<![\d.])\d+(?:\.\d+)?(?:/\d+)?(?:\s*[〜\-]\s*\d+(?:\.\d+)?)?\s*(?:{unit_alternatives}))")
