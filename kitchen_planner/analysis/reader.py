"""Recipe data (spec/recipe-format.md) and schema.org Recipe (JSON-LD, HTML) -> Recipe.

Files are read as bytes and decoded as UTF-8 (with or without BOM), UTF-16 (told by its BOM or where its NUL bytes
are), else in the charset an HTML page declares (``<meta charset>``, ``http-equiv``), else as Shift_JIS/CP932 or
EUC-JP told by the text; anything else, binary data, empty files and files over :data:`MAX_RECIPE_BYTES` are
refused with a coded :class:`RecipeError`.

An HTML page is read from its ``application/ld+json`` blocks, else its microdata or RDFa Recipe item, else the lists
under its visible 材料 / 作り方 headings (JSON-LD wins where both have steps: it is what the page publishes as data; a
JSON-LD Recipe that lists no ingredients takes the page's microdata or visible list); JSON-LD is read as pages ship
it (raw line breaks in strings, an HTML comment or CDATA wrapper, trailing commas, HTML tags and entities inside
texts, also written escaped, ``&lt;li&gt;``).  Of several Recipes on a page (a "goes well with" list, a plugin's
stub, a menu) the one the page marks as its own (a WebPage's ``mainEntity``, inline or by ``@id``;
``mainEntityOfPage``) is read, else the first in page order that has recipeInstructions
(:func:`_recipe_candidates`).  Steps may be HowToSteps (text, else description, else a name that is no mere label
like 手順1; or HowToDirection/HowToTip parts; a lone one that numbers every step is split), HowToSections (their names
become :attr:`Step.section`, nested ones joined by " / "), ItemList/ListItems (in their positions), ``{"@id": ...}``
references to nodes anywhere in the page's JSON-LD, or one text of numbered lines or HTML (a ``<p>``/``<li>`` a
step, a ``<br>`` inside one a line of it); media objects among them are no steps.  HowTo's own ``step`` and
``supply`` stand in for recipeInstructions and recipeIngredient.  Ingredients may be text, written amount first
(「200g 豚肉」), several on a line each with its amount (「豚肉 150g、キャベツ 1/4個」), a group named at an item's start
(「【下味】しょうゆ 大さじ1」), or HowToSupply/PropertyValue objects.  Recipe text with no ``[材料]``/``[作り方]`` brackets is read
under heading lines such as 「材料（2人分）」「作り方」 (vocab/reader/section_headings.tsv), the steps ending at 「コツ・ポイント」 and
the like; there, and on pages read by their visible headings, a line of the recipe's facts (「調理時間：40分」,
vocab/reader/recipe_facts.tsv) is no ingredient and no step.

Sites publish more than pages' JSON-LD (session 14, tests/fixtures/pages14): a Recipe is also found at any depth of
a site's JSON (an API answer, a list of posts; an untyped object with recipeIngredient and recipeInstructions), in a
page's JSON data scripts (``__NEXT_DATA__``, ``window.X = {...}``, a Nuxt devalue payload), in a string that holds
JSON-LD, in microformat classes (h-recipe, hRecipe), or in the rendered HTML field of a post (WordPress REST).  Loose
JSON (comments, a BOM, objects one after another, a JSON string of JSON, numbered-key objects for lists, value
objects) is read where its intent is plain; what is not JSON stays E107 with the file and line.

Limits bound the analysis's work, not only the bytes, and are checked before it starts
(README, bad input): :data:`MAX_STEPS`, :data:`MAX_STEP_CHARS`, :data:`MAX_LINE_CHARS`,
:data:`MAX_INGREDIENTS`, :data:`MAX_INGREDIENT_CHARS`, :data:`~kitchen_planner.files.MAX_NUMBER_DIGITS` and
:data:`~kitchen_planner.files.MAX_NESTING_DEPTH` (JSON-LD, microdata/RDFa items).

Errors:
    E101 empty file            E102 binary data            E103 file too large
    E104 unknown encoding, or UTF-16 cut short             E105 no [steps] section (nor a 作り方 heading line)
    E106 no steps              E108 file not found
    E107 bad JSON-LD / no Recipe in the file or page (saying where it was looked for); an ingredient object with no
         name; a step {"@id": ...} the JSON-LD does not hold
    E109 too many steps        E110 a step too long        E111 a line too long
    E112 JSON or microdata nested too deep                 E113 a number too long
    E114 an ingredient line too long                       E115 too many ingredients

A recipe data file (``.txt``) needs neither the JSON decoder nor the HTML parser: they are imported by
the JSON-LD and HTML readers, when a file turns out to be one.
"""

from __future__ import annotations

import functools
import re
import unicodedata
from dataclasses import dataclass, replace
from pathlib import Path

from kitchen_planner.errors import RecipeError
from kitchen_planner.analysis.measures import MEASURE_WORDS, QUANTITY_UNITS, SPOON_UNITS
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.analysis.variants import CONTINUING_COMMAS, continues_line
from kitchen_planner.files import MAX_NESTING_DEPTH, MAX_NUMBER_DIGITS, check_json_nesting
from kitchen_planner.types import Ingredient, Quantity, Recipe, Step

MAX_RECIPE_BYTES = 5 * 1024 * 1024  # a real recipe is a few kB; refuse anything over 5 MiB
# Limits on the analysis's work (benchmarks/bench_limits.py: the largest accepted recipe, 200 steps of
# 1,000 characters, analyses in time linear in its size and well under 1 GB of memory).
#: Most steps a recipe may have (real recipes have fewer than 30).
MAX_STEPS = 200
#: Most characters in one step (a long web step has about 400).
MAX_STEP_CHARS = 1000
#: Most characters on one line of a recipe file, or in one JSON-LD ingredient.
MAX_LINE_CHARS = 2000
#: Most ingredient lines (real lists have fewer than 40).
MAX_INGREDIENTS = 100
#: Most characters in one ingredient line (a long one, with its note, has about 40): the analysis's
#: cost per ingredient grows faster than its length.
MAX_INGREDIENT_CHARS = 100

class ListHeading(str):
    """A text a page writes among an item's values of a property with no itemprop of its own (「【A】」 between two
    recipeIngredient items): a heading of the values after it, which :func:`_group_heading_line` may take as a
    group header (made by :mod:`~kitchen_planner.analysis.html_items`)."""


_LONG_DIGITS = re.compile(rf"\d{{{MAX_NUMBER_DIGITS + 1},}}")

# ---------------------------------------------------------------------------
# Bytes -> text


def decode_recipe_bytes(data: bytes, source: str) -> str:
    """Decode a recipe file's bytes, trying the encodings Japanese text files use."""
    if not data.strip():
        raise RecipeError("the file is empty; a recipe needs a name, [ingredients] and [steps]",
                          path=source, code="E101")
    if len(data) > MAX_RECIPE_BYTES:
        raise RecipeError(f"the file is {len(data) / 1e6:.1f} MB; recipes are at most "
                          f"{MAX_RECIPE_BYTES // (1024 * 1024)} MiB", path=source, code="E103")
    if data.startswith(b"\xef\xbb\xbf"):
        data = data[3:]
    utf16 = _utf16_codec(data)
    if utf16 is not None:
        return _checked_text(_decoded_utf16(data, utf16, source), source)
    if b"\x00" in data[:65536]:
        raise RecipeError("the file holds binary data (NUL bytes), not recipe text", path=source, code="E102")
    declared = _declared_encoding(data[:4096])
    if declared == "iso2022_jp" and b"\x1b$" in data:  # 7-bit: it would read as UTF-8 with escape codes in it
        try:
            return _checked_text(data.decode(declared), source)
        except UnicodeDecodeError:
            pass
    candidates = []
    try:
        return _checked_text(data.decode("utf-8"), source)  # valid UTF-8 is never a coincidence for Japanese text
    except UnicodeDecodeError:
        pass
    if declared in ("cp932", "euc_jp"):
        try:  # the page's own <meta charset>: pages of mostly markup have too little Japanese to tell by
            return _checked_text(data.decode(declared), source)
        except UnicodeDecodeError:
            pass  # a declaration the bytes contradict: tell by the text, as for an undeclared file
    for encoding in ("cp932", "euc_jp"):
        try:
            text = data.decode(encoding)
        except UnicodeDecodeError:
            continue
        if _plausible_legacy().search(text) is None and _japanese_score(text) > 0.05:
            candidates.append((_japanese_score(text), encoding, text))
    if not candidates:
        raise RecipeError("the file is not UTF-8, Shift_JIS/CP932 or EUC-JP text; "
                          "re-save it in UTF-8", path=source, code="E104")
    candidates.sort(key=lambda c: -c[0])
    return _checked_text(candidates[0][2], source)


def _utf16_codec(data: bytes) -> str | None:
    """The codec of UTF-16 text: by its BOM, else by where its NUL bytes are.  Recipe files and pages always hold
    ASCII (markup, JSON punctuation, line ends, digits), whose UTF-16 code units have one NUL byte, all on the same
    side (odd positions: little-endian; even: big-endian); binary data has NULs on both sides."""
    if data.startswith((b"\xff\xfe", b"\xfe\xff")):
        return "utf-16"  # the BOM says which, and Python's codec reads it and takes it off
    head = data[:4096]
    if len(head) < 8:
        return None
    even, odd = head[0::2].count(0), head[1::2].count(0)
    if odd >= len(head) // 8 and even == 0:
        return "utf-16-le"
    if even >= len(head) // 8 and odd == 0:
        return "utf-16-be"
    return None


def _decoded_utf16(data: bytes, codec: str, source: str) -> str:
    try:
        return data.decode(codec)
    except UnicodeDecodeError as error:
        cut = " (an odd number of bytes: the file was cut short)" if len(data) % 2 else ""
        raise RecipeError(f"the file is UTF-16 but byte {error.start:,} is no UTF-16 character{cut}; "
                          "re-save it in UTF-8", path=source, code="E104") from None


_CONTROL_CHARACTER = re.compile("[\x00-\x08\x0b\x0e-\x1f]")  # below 32, but not \r \n \t \f


def _checked_text(text: str, source: str) -> str:
    control = len(_CONTROL_CHARACTER.findall(text))  # (a character-class scan, not a generator step per character)
    if control > max(8, len(text) // 100):
        raise RecipeError("the file holds binary data (control characters), not recipe text",
                          path=source, code="E102")
    return text


# <meta charset="Shift_JIS">, <meta http-equiv="Content-Type" content="text/html; charset=EUC-JP">, <?xml encoding=?>
_DECLARED_CHARSET = re.compile(rb"""<(?:meta\b[^>]*?charset|\?xml\b[^>]*?encoding)\s*=\s*["']?\s*([A-Za-z0-9_.:-]+)""",
                               re.IGNORECASE)
_CHARSET_CODECS = {"shift_jis": "cp932", "shift-jis": "cp932", "sjis": "cp932", "x-sjis": "cp932", "ms_kanji": "cp932",
                   "windows-31j": "cp932", "cp932": "cp932", "ms932": "cp932", "euc-jp": "euc_jp", "euc_jp": "euc_jp",
                   "x-euc-jp": "euc_jp", "eucjp": "euc_jp", "iso-2022-jp": "iso2022_jp", "utf-8": "utf-8",
                   "utf8": "utf-8"}


def _declared_encoding(head: bytes) -> str | None:
    """The Python codec of the charset an HTML or XML head declares (Shift_JIS is read as its superset CP932)."""
    match = _DECLARED_CHARSET.search(head)
    return _CHARSET_CODECS.get(match.group(1).decode("ascii").lower()) if match else None


@functools.cache
def _plausible_legacy() -> re.Pattern:
    """Characters a legacy decoding produces only from bytes that were never Japanese text: C1 controls,
    the vendor private-use area, and half-width katakana runs (compiled for the first non-UTF-8 file)."""
    return re.compile(r"[\u0080-\u009f\ue000-\uf8ff]|[\uff61-\uff9f]{4,}")


def _japanese_score(text: str) -> float:
    """Share of characters that are kana or common kanji: higher for the right decoding."""
    if not text:
        return 0.0
    kana = sum(1 for ch in text if "\u3040" <= ch <= "\u30ff")
    kanji = sum(1 for ch in text if "\u4e00" <= ch <= "\u9fff")
    odd = sum(1 for ch in text if "\uff61" <= ch <= "\uff9f" or "\ue000" <= ch <= "\uf8ff")
    return (2 * kana + kanji - 3 * odd) / len(text)


def read_recipe(path: str | Path) -> Recipe:
    """Read a recipe file in any supported format (recipe data, JSON-LD or HTML)."""
    path = Path(path)
    source = str(path)
    try:
        with path.open("rb") as handle:
            data = handle.read(MAX_RECIPE_BYTES + 1)
    except FileNotFoundError:
        raise RecipeError("no such file", path=source, code="E108") from None
    except IsADirectoryError:
        raise RecipeError("is a directory, not a recipe file", path=source, code="E108") from None
    except OSError as error:
        raise RecipeError(f"cannot read the file: {error.strerror}", path=source, code="E108") from None
    if len(data) > MAX_RECIPE_BYTES:
        size = path.stat().st_size
        raise RecipeError(f"the file is {size / 1e6:.1f} MB; recipes are at most "
                          f"{MAX_RECIPE_BYTES // (1024 * 1024)} MiB", path=source, code="E103")
    return parse_recipe_text(decode_recipe_bytes(data, source), source)


def parse_recipe_text(text: str, source: str = "<text>") -> Recipe:
    """Parse decoded text, choosing the format from its content."""
    stripped = text.lstrip("\ufeff \t\r\n")
    if stripped.startswith("{") or stripped.startswith("["):
        if not _looks_like_recipe_data(stripped):
            return parse_json_ld(stripped, source)
    head = stripped[:20000]
    # A page, or a page's recipe part saved alone (<div itemscope ...>, <article>, <ul>); no recipe data line starts so.
    if "<" in head and re.search(r"<(html|script|head|body|!doctype|meta|div|article|section|main|ul|ol|table)\b",
                                 head, re.IGNORECASE):
        return parse_html(stripped, source)
    return parse_recipe_data(text, source)


def _looks_like_recipe_data(text: str) -> bool:
    return bool(_SECTION.search(text))


# ---------------------------------------------------------------------------
# The recipe data format

_SECTION = re.compile(r"^\s*[\[［]\s*(ingredients|steps|材料|作り方)\s*[\]］]\s*$", re.IGNORECASE | re.MULTILINE)
_GROUP_HEADER = re.compile(r"^\s*(?:【([^】]+)】|＜([^＞]+)＞|<([^>]+)>|（([^）]+)）|\(([^)]+)\)|［([^］]+)］)\s*$")
LEADING_MARKS = "＊*◎○●☆★■□◆◇▲△※♪♥♡"
_LEADING_MARK = re.compile(rf"^\s*([{re.escape(LEADING_MARKS)}])\s*")
_LEADING_LETTER = re.compile(r"^\s*([A-Za-zＡ-Ｚａ-ｚ])(?:[\s\u3000]+|\s*[:：.．]\s*)")
# A step label (STEP1, Step 2:, ステップ3, 手順4, 工程5) is a step number too, unless a particle follows (手順1の…).
_STEP_NUMBER = re.compile(r"^\s*(?:(?:[Ss][Tt][Ee][Pp]|ステップ|手順|工程)\s*(\d+)(?!\d)\s*[\.．:：)）]?(?![のをにへでとはもがや])|\(\s*(\d+)\s*\)|（\s*(\d+)\s*）|([\u2460-\u2473\u2776-\u277f])|(\d+)\s*[\.．](?!\d)|(\d+)\s*[\)）:：、]|(\d+)[\s\u3000]+)\s*")

# A video timestamp opening a step ([03:10], [1:02:30], (05:40)): a transcript's step opener like a step number,
# no sentence of the step (webstyle9 NOTES 2; spec 3a rule 1 names no such bracket).
_TIMESTAMP = re.compile(r"^\s*[\[(]\s*(?:\d{1,2}:)?\d{1,2}:\d{2}\s*[\])][\s\u3000]*")


def _without_timestamp(text: str) -> str:
    """The step text without a leading video timestamp (fold_width keeps the length of these characters)."""
    match = _TIMESTAMP.match(fold_width(text))
    return text[match.end():] if match and match.end() < len(text) else text


def parse_recipe_data(text: str, source: str = "<text>") -> Recipe:
    """Parse the recipe data format (spec/recipe-format.md)."""
    lines = text.replace("\ufeff", "").splitlines()
    for index, line in enumerate(lines):
        _check_line(line, source, index + 1)
    sections: dict[str, int] = {}
    for index, line in enumerate(lines):
        match = _SECTION.match(line)
        if match:
            name = match.group(1).lower()
            kind = {"材料": "ingredients", "作り方": "steps"}.get(name, name)
            if kind in sections:
                raise RecipeError(f"a second [{kind}] section; a recipe has one", path=source,
                                  line=index + 1, code="E105")
            sections[kind] = index
    if "steps" not in sections:
        kept = [index for index, line in enumerate(lines) if not _is_fact_line(line)]  # 調理時間：40分: no line
        texts = [lines[index] for index in kept]
        found = _heading_sections(texts)
        if found is None:
            raise RecipeError("no [steps] (or [作り方]) section, nor a 作り方 heading line: the recipe data format "
                              "needs one", path=source, code="E105")
        head = [line.strip() for line in texts[:found.head_end] if line.strip()]
        return _renumbered(lambda: _recipe_from_sections(head[0] if head else "", texts, found, source,
                                                         "\n".join(head[1:])), [index + 1 for index in kept], source)
    head_end = min(sections.values())
    head = [(i, line.strip()) for i, line in enumerate(lines[:head_end]) if line.strip()]
    name = head[0][1] if head else ""
    description = "\n".join(line for _, line in head[1:])

    ingredients: tuple[Ingredient, ...] = ()
    if "ingredients" in sections:
        start = sections["ingredients"] + 1
        stop = sections["steps"] if sections["steps"] > start else len(lines)
        _check_ingredient_lines(lines, start, stop, source)
        ingredients = _parse_ingredient_lines(lines, start, stop)
    steps_start = sections["steps"] + 1
    steps_stop = len(lines)
    if sections.get("ingredients", -1) > sections["steps"]:
        steps_stop = sections["ingredients"]
    steps = _parse_step_lines(lines, steps_start, steps_stop, source)
    if not steps:
        raise RecipeError("the [steps] section is empty", path=source, line=sections["steps"] + 1, code="E106")
    _check_counts(steps, ingredients, source)
    return Recipe(name=name, description=description, ingredients=ingredients, steps=steps, source=source)


@dataclass(frozen=True)
class _Sections:
    """Where a page's sections are, as line indices: the head ends where the first heading is; the ingredients run
    from ``ingredients`` to ``ingredients_end`` (no list: both 0), the steps from ``steps`` to ``steps_end``."""

    head_end: int
    ingredients: int
    ingredients_end: int
    steps: int
    steps_end: int


def _reader_table(name: str, meanings: tuple[str, ...]):
    """The rows of vocab/reader/NAME.tsv (the configured vocabulary's, else the repository's)."""
    from kitchen_planner.analysis.phrases import _read_table
    from kitchen_planner.paths import REPOSITORY_ROOT, default_vocab_dir

    path = default_vocab_dir() / "reader" / f"{name}.tsv"
    if not path.is_file():
        path = REPOSITORY_ROOT / "vocab" / "reader" / f"{name}.tsv"
    return _read_table(path, meanings)


@functools.cache
def _section_headings() -> dict[str, str]:
    """Heading word -> section (ingredients, steps, after) from vocab/reader/section_headings.tsv."""
    return {row.pattern: row.meaning for row in _reader_table("section_headings", ("ingredients", "steps", "after"))}


@functools.cache
def _fact_line() -> re.Pattern:
    """A line of a recipe's facts (調理時間：40分, 難易度：★★☆): a label of vocab/reader/recipe_facts.tsv at its start
    (after marks), then a colon, or white space and a value."""
    labels = sorted((row.pattern for row in _reader_table("recipe_facts", ("fact",))), key=len, reverse=True)
    return re.compile(rf"^[{re.escape(_SECTION_HEADING_MARKS)}\s]*(?:{'|'.join(map(re.escape, labels))})"
                      r"(?:\s*[:：]|\s+(?=\S))")


def _is_fact_line(line: str) -> bool:
    return bool(_fact_line().match(fold_width(line).strip()))


_SECTION_HEADING_MARKS = "■□●○◆◇▼▽▲△★☆◎◉・*#＃♦❖✿"
_WRAPPED = re.compile(r"^[【\[［<＜《〈「『(（]\s*([^】\]］>＞》〉」』)）]+?)\s*[】\]］>＞》〉」』)）](.*)$")
_NOTE_TAIL = re.compile(r"\s*[(（\[［【<＜《〈][^)）\]］】>＞》〉]*[)）\]］】>＞》〉]$")


def _heading_kind(line: str) -> str | None:
    """The section a heading line opens (ingredients, steps, after), or None: the whole line is a heading word
    of vocab/reader/section_headings.tsv with its marks, brackets and servings note taken away
    (「■材料（2人分）」「＜作り方＞」「【材料】2人前」「コツ・ポイント」)."""
    label = fold_width(line).strip()
    if not label or len(label) > 40:
        return None
    label = label.lstrip(_SECTION_HEADING_MARKS + " \u3000")
    wrapped = _WRAPPED.match(label)
    if wrapped:
        label = f"{wrapped.group(1)} {wrapped.group(2)}".strip()
    label = _NOTE_TAIL.sub("", label).strip(" \u3000:")
    words = re.split(r"[ \u3000]+", label)
    if len(words) > 1 and _SERVINGS.match(words[-1]):
        label = " ".join(words[:-1])
    return _section_headings().get(label)


def _heading_sections(lines: list[str], levels: list[int] | None = None, need_ingredients: bool = False):
    """The sections of a text or page whose headings are lines (「材料（2人分）」 … 「作り方」 …), or None.

    The steps heading is the first one after the ingredients heading (if any).  The steps end at an "after" heading
    (コツ・ポイント, このレシピの生い立ち) or, on a page, at the next heading element of the steps heading's level
    or above (an h3 inside an h2's steps is a sub-heading).  With ``need_ingredients`` both headings must be there.
    """
    kinds = [_heading_kind(line) for line in lines]
    ingredients = next((i for i, kind in enumerate(kinds) if kind == "ingredients"), None)
    steps = next((i for i, kind in enumerate(kinds) if kind == "steps" and (ingredients is None or i > ingredients)),
                 None)
    if steps is None or (need_ingredients and ingredients is None):
        return None
    level = levels[steps] if levels else 0
    steps_end = len(lines)
    for index in range(steps + 1, len(lines)):
        heading = levels[index] if levels else 0
        if kinds[index] == "after" or (levels and heading and (not level or heading <= level)):
            steps_end = index
            break
    if ingredients is None:
        return _Sections(steps, 0, 0, steps + 1, steps_end)
    return _Sections(ingredients, ingredients + 1, steps, steps + 1, steps_end)


def _recipe_from_sections(name: str, lines: list[str], sections: _Sections, source: str,
                          description: str = "") -> Recipe:
    """A Recipe from lines whose sections :func:`_heading_sections` found (line numbers: index + 1)."""
    for index in range(sections.ingredients, sections.steps_end):
        _check_line(lines[index], source, index + 1)
    _check_ingredient_lines(lines, sections.ingredients, sections.ingredients_end, source)
    ingredients = _parse_ingredient_lines(lines, sections.ingredients, sections.ingredients_end)
    steps = _parse_step_lines(lines, sections.steps, sections.steps_end, source)
    if not steps:
        raise RecipeError("nothing under the 作り方 heading", path=source, line=sections.steps, code="E106")
    _check_counts(steps, ingredients, source)
    return Recipe(name=name, description=description, ingredients=ingredients, steps=steps, source=source)


def _check_line(line: str, source: str, number: int | None, limit: int = MAX_LINE_CHARS) -> None:
    digits = _LONG_DIGITS.search(line)
    if digits:
        raise RecipeError(f"a number of {len(digits.group(0)):,} digits; numbers have at most "
                          f"{MAX_NUMBER_DIGITS}", path=source, line=number, code="E113")
    if len(line) > limit:
        raise RecipeError(f"a line of {len(line):,} characters; lines have at most {limit:,}", path=source,
                          line=number, code="E111")


def _check_counts(steps: tuple[Step, ...], ingredients: tuple[Ingredient, ...], source: str) -> None:
    """Refuse a recipe whose analysis would be unbounded work (before any of it starts)."""
    if len(steps) > MAX_STEPS:
        raise RecipeError(f"{len(steps):,} steps; a recipe has at most {MAX_STEPS}", path=source,
                          line=steps[MAX_STEPS].line or None, code="E109")
    for step in steps:
        if len(step.text) > MAX_STEP_CHARS:
            raise RecipeError(f"step {step.n} has {len(step.text):,} characters; a step has at most "
                              f"{MAX_STEP_CHARS:,}", path=source, line=step.line or None, code="E110")
    if len(ingredients) > MAX_INGREDIENTS:
        raise RecipeError(f"{len(ingredients):,} ingredients; a recipe lists at most {MAX_INGREDIENTS}",
                          path=source, line=ingredients[MAX_INGREDIENTS].line or None, code="E115")


def _check_ingredient_lines(lines: list[str], start: int, stop: int, source: str, line_offset: int = 0) -> None:
    for index in range(start, stop):
        if len(lines[index].strip()) > MAX_INGREDIENT_CHARS:
            raise RecipeError(f"an ingredient line of {len(lines[index].strip()):,} characters; ingredient lines "
                              f"have at most {MAX_INGREDIENT_CHARS}", path=source,
                              line=line_offset or index + 1, code="E114")


# Ingredient lists as sites write them.  A line is one of
#   a group header:  【A】 【B 甘酢だれ】 【B（※先に混ぜる）】 ＜たれ＞ (b) ［ソース］ 《たれ》 『たれ』
#                    ―たれ―  --- ソース ---  ＝合わせ調味料＝  合わせ調味料：
#                    or a bare name (合わせ調味料, ソース, A) whose next lines are indented, drawn with ├/└
#                    or bulleted (・しょうゆ 大さじ1) where the name is not;
#   an item:         [mark] name [separator] quantity, the mark a group (☆, A, (a), or any leading
#                    symbol not on every line), the separator white space, …, ……, ・・・, ：, and the
#                    quantity possibly in brackets (豚肉（200g）); 「塩、こしょう 各少々」 is two items.
# A header's group lasts to the next header or blank line; a bare-name header's to its last indented
# or ├/└ line.  Group names are what Ingredient.groups holds, and what extraction expands in steps.

class _RarePattern:
    """A pattern few lines match, compiled when first needed: ``match(text)`` is None at once unless
    ``text`` starts with one of ``first`` (as every match does), so a recipe without such lines never
    compiles it (each CJK character class costs a process most of a millisecond to compile)."""

    __slots__ = ("_source", "_first", "_compiled")

    def __init__(self, source: str, first: str | None = None) -> None:
        self._source = source
        self._first = frozenset(first) if first is not None else None
        self._compiled: re.Pattern | None = None

    def match(self, text: str) -> re.Match | None:
        if self._first is not None and text[:1] not in self._first:
            return None
        if self._compiled is None:
            self._compiled = re.compile(self._source)
        return self._compiled.match(text)


_TREE_CHARS = "├└│┣┗┃┠┖┝┕┡┞┢┟"
_TREE_MARK = _RarePattern(rf"^[{_TREE_CHARS}]+[─━\-ー]*\s*", first=_TREE_CHARS)
_BULLET = _RarePattern(r"^[・･•‐\-–](?![・･•‐\-–])\s*", first="・･•‐-–")
_DECORATION = "-―─━－=＝~〜～"
_DECORATION_CLASS = re.escape(_DECORATION)
_DECORATED_HEADER = _RarePattern(rf"^([{_DECORATION_CLASS}ー・･*＊]+)\s*([^\s{_DECORATION_CLASS}・･*＊][^{_DECORATION_CLASS}]*?)"
                               rf"\s*([{_DECORATION_CLASS}ー・･*＊]*)$", first=_DECORATION + "ー・･*＊")
_MORE_BRACKETS = re.compile(r"^\s*(?:《([^》]+)》|〈([^〉]+)〉|『([^』]+)』|\[([^\]]+)\]|〔([^〕]+)〕)\s*$")
_ITEM_OPENERS = "(（【[［〈＜<《〔"
_LETTER_IN_BRACKETS = _RarePattern(r"^[(（【\[［〈＜<《〔]\s*([A-Za-zＡ-Ｚａ-ｚ])\s*[)）】\]］〉＞>》〕]\s*", first=_ITEM_OPENERS)
#: A group mark in brackets at the start of an item line (【☆】しょうゆ, [★]酒): the mark is the group.
_MARK_IN_BRACKETS = _RarePattern(r"^[(（【\[［〈＜<《〔]\s*(\S)\s*[)）】\]］〉＞>》〕]\s*(?=\S)", first=_ITEM_OPENERS)
#: A group named in square or angle brackets at the start of an item line with an amount (「【下味】しょうゆ 大さじ1」:
#: the line's group, as a 【下味】 header over it would be); round brackets are notes (（冷凍）えび).
_NAME_IN_BRACKETS = _RarePattern(r"^(?:【([^】\d]{2,10})】|［([^］\d]{2,10})］|\[([^\]\d]{2,10})\]|＜([^＞\d]{2,10})＞|"
                                 r"《([^》\d]{2,10})》|〔([^〕\d]{2,10})〕)\s*(?=\S)", first="【［[＜《〔")
_LEADER = re.compile(r"[…‥]+|[・･.．]{2,}|[:：]")
_EACH = re.compile(r"^(?:各々|各|それぞれ)\s*")
_BRACKET_TAIL = _RarePattern(r"^(.+?)\s*[(（\[［【]([^()（）\[\]［］【】]+)[)）\]］】]$")
_OPEN, _CLOSE = "(（[［「【《〈『〔", ")）]］」】》〉』〕"
_NOT_MARKS = set("・･、。，．,.…‥:：;；!！?？'\"〃々ー#%&@/\\_") | set(_DECORATION)
#: A bracketed line that gives the servings or the yield (（2人分）, 【4〜5人前】, (作りやすい分量)), not a group.
_SERVINGS = _RarePattern(r"^(?:約\s*)?[\d０-９]+(?:\s*[〜~～\-－]\s*[\d０-９]+)?\s*(?:人|人分|人前|個分|枚分|本分|台分|皿分|杯分|食分|名分)"
                       r"(?:\s*[(（][^)）]*[)）])?$|^作りやすい分量$|^分量$")


def _indent(raw: str) -> int:
    return len(raw) - len(raw.lstrip(" \t\u3000"))


def _is_symbol_mark(character: str) -> bool:
    """A leading character that can mark a group: a symbol (♦, ▼, ✿, 〇), not a letter, digit or punctuation."""
    if character in LEADING_MARKS or character in _NOT_MARKS or character in _OPEN + _CLOSE:
        return False
    return character in "〇◯" or unicodedata.category(character) in ("So", "Sm", "Sk") or (
        unicodedata.category(character) == "Po" and not character.isascii())


def _group_names(label: str) -> tuple[str, ...]:
    """The names a header answers to: 【☆調味料】 -> ☆, 調味料; 【B 甘酢だれ】 -> B, 甘酢だれ; 【B（※…）】 -> B."""
    label = fold_width(label).strip()
    label = re.sub(r"[(（][^)）]*[)）]", " ", label).strip()  # notes: 【B（※先に混ぜる）】
    label = label.strip(_DECORATION + " :：")
    if len(label) > 1 and label[0] == label[-1] == "ー":
        label = label.strip("ー").strip()
    if not label:
        return ()
    first, rest = label[0], label[1:].strip(" ・:：")
    if (first in fold_width(LEADING_MARKS) + LEADING_MARKS or _is_symbol_mark(first)) and rest:
        return first, rest
    letter = re.match(r"^([A-Za-z])(?:[\s:：・.)の]+(.*)|$)", label)
    if letter:
        return tuple(n for n in (letter.group(1), (letter.group(2) or "").strip()) if n)
    return (label,)


def _header_label(line: str) -> str | None:
    """The label of a line that is a group header by its own form (brackets, dashes, a trailing colon)."""
    for pattern in (_GROUP_HEADER, _MORE_BRACKETS):
        match = pattern.match(line)
        if match:
            return next(g for g in match.groups() if g)
    stripped = line.strip()
    decorated = _DECORATED_HEADER.match(stripped)
    if decorated and not re.search(r"\d", decorated.group(2)):
        lead, name, tail = decorated.groups()
        if not lead.strip("ー"):  # ー is also a letter (バター): only as many as lead the name close it
            if not stripped.endswith(lead) or len(stripped) <= 2 * len(lead):
                return None
            return stripped[len(lead):-len(lead)].strip() or None
        if tail or len(lead) >= 2:
            return name
    colon = re.match(r"^([^:：\d]+?)\s*[:：]$", stripped)
    if colon and not _LEADING_MARK.match(stripped):
        return colon.group(1)
    return None


#: Marks that open a heading line in an ingredient list (■合わせ調味料: a site's heading), not an item's group mark
#: (★砂糖 大さじ1): box, diamond and triangle marks.
HEADING_MARKS = "■□◆◇▼▽"


def _marked_heading(lines: list[str], index: int, start: int, stop: int) -> str | None:
    """The label of a heading written as a mark and a name (■合わせ調味料, ◆ タレ): a heading mark, no quantity, a
    mark that starts no item with a quantity, and an item with a quantity on the next line."""
    line = _item_text(lines[index])[0]
    if not line or line[0] not in HEADING_MARKS:
        return None
    rest = line[1:].strip(" \t\u3000")
    if not rest or _split_name_quantity(rest)[1]:
        return None
    following = index + 1
    if following >= stop or not lines[following].strip() or _header_label(lines[following]) is not None:
        return None
    if not _split_name_quantity(_item_text(lines[following])[0])[1]:
        return None
    for other in range(start, stop):
        text = _item_text(lines[other])[0]
        if other != index and text[:1] == line[0] and _split_name_quantity(text[1:].strip(" \t\u3000"))[1]:
            return None  # the mark of items (■豚肉 200g), not of headings
    return line


def _is_list_heading(raw: str) -> bool:
    """A line of an ingredient list that heads it rather than names an ingredient: the servings alone (2人分,
    4〜5人前, 作りやすい分量) or an ingredients heading copied with the list (材料（2人分）, ＜材料＞)."""
    line = fold_width(raw).strip()
    return bool(_SERVINGS.match(line)) or _heading_kind(line) == "ingredients"


def _item_text(raw: str) -> tuple[str, bool]:
    """An item line without its indentation, tree drawing and bullet; and whether it was drawn (├/└)."""
    line = raw.strip(" \t\u3000")
    tree = _TREE_MARK.match(line)
    if tree:
        line = line[tree.end():]
    bullet = _BULLET.match(line)
    if bullet and line[bullet.end():]:
        line = line[bullet.end():]
    return line.strip(" \t\u3000"), bool(tree)


def _bare_header_ends(lines: list[str], start: int, stop: int) -> dict[int, int]:
    """Bare-name headers (合わせ調味料 over indented or ├/└ lines): header index -> index after its last member."""
    headers: dict[int, int] = {}
    index = start
    while index < stop:
        raw = lines[index]
        following = index + 1
        if (raw.strip() and _header_label(raw) is None and not _TREE_MARK.match(raw.strip())
                and not _split_name_quantity(_item_text(raw)[0])[1] and following < stop):
            end = following
            bulleted = not _BULLET.match(raw.strip())  # A over ・しょうゆ…: bulleted lines under a bare name
            while end < stop and lines[end].strip() and (
                    _TREE_MARK.match(lines[end].strip()) or _indent(lines[end]) > _indent(raw) or
                    bulleted and _BULLET.match(lines[end].strip()) and
                    _split_name_quantity(_item_text(lines[end])[0])[1]):
                end += 1
            if end > following:
                headers[index] = end
                index = end
                continue
        index += 1
    return headers


def _consistent_marks(lines: list[str], start: int, stop: int) -> set[str]:
    """Leading symbols beyond LEADING_MARKS that mark a group: on some item lines, but not on every one."""
    firsts = [_item_text(lines[i])[0][:1] for i in range(start, stop)
              if lines[i].strip() and _header_label(lines[i]) is None]
    marks = {c for c in firsts if c and _is_symbol_mark(c)}
    return {mark for mark in marks if len(firsts) == 1 or firsts.count(mark) < len(firsts)}


def _parse_ingredient_lines(lines: list[str], start: int, stop: int) -> tuple[Ingredient, ...]:
    result: list[Ingredient] = []
    group: tuple[str, ...] = ()
    bare_headers = _bare_header_ends(lines, start, stop)
    marks = _consistent_marks(lines, start, stop)
    bare_group: tuple[str, ...] = ()
    bare_end = -1
    amount_lines: set[int] = set()
    for index in range(start, stop):
        if index in amount_lines:
            continue
        raw = lines[index]
        if index >= bare_end:
            bare_group = ()
        if not raw.strip():
            group = ()
            continue
        if _is_list_heading(raw):
            group = ()  # 「2人分」「材料（2人分）」 copied with the list: no ingredient, and the end of a group
            continue
        label = _header_label(raw)
        if label is None:
            label = _marked_heading(lines, index, start, stop)
        if label is not None:
            # A servings line names no group; any header ends the group before it (members belong to one).
            group = () if _SERVINGS.match(fold_width(label).strip()) else _group_names(label)
            bare_group, bare_end = (), -1
            continue
        if index in bare_headers:
            group = ()
            bare_group = _group_names(_item_text(raw)[0])
            bare_end = bare_headers[index]
            continue
        line, _ = _item_text(raw)
        groups = [*group, *bare_group]
        bracketed = _MARK_IN_BRACKETS.match(line)
        if bracketed and (bracketed.group(1) in LEADING_MARKS + fold_width(LEADING_MARKS) or
                          _is_symbol_mark(bracketed.group(1))):
            groups.append(fold_width(bracketed.group(1)))
            line = line[bracketed.end():]
        named = _NAME_IN_BRACKETS.match(line)
        if named and _split_name_quantity(line[named.end():])[1]:
            groups.extend(_group_names(next(g for g in named.groups() if g)))
            line = line[named.end():]
        mark = _LEADING_MARK.match(line)
        letter = _LEADING_LETTER.match(line) or _LETTER_IN_BRACKETS.match(line)
        if mark:
            groups.append(fold_width(mark.group(1)))
            line = line[mark.end():]
        elif line[:1] in marks or (line[:1] and _is_symbol_mark(line[:1])):
            if line[:1] in marks:
                groups.append(fold_width(line[:1]))
            line = line[1:].lstrip(" \t\u3000")
        elif letter and len(line) > letter.end():
            groups.append(fold_width(letter.group(1)).upper())
            line = line[letter.end():]
        amount_line = _amount_on_next_line(lines, index, stop, line)
        if amount_line is not None:
            line = f"{line} {lines[amount_line].strip()}"
            amount_lines.add(amount_line)
        for name, quantity_text in _split_items(line):
            quantity = parse_quantity(quantity_text) if quantity_text else None
            result.append(Ingredient(name=name, quantity=quantity, groups=tuple(dict.fromkeys(groups)),
                                     line=index + 1))
    return tuple(result)


def _amount_on_next_line(lines: list[str], index: int, stop: int, line: str) -> int | None:
    """The index of the line after LINES[INDEX] when that line is only the amount of this one's ingredient (a
    page's name and amount cells shown side by side by its style sheet, one a line in its text: 「じゃがいも」
    「2個」; tests/fixtures/pages14 visible-div-cells), else None."""
    following = index + 1
    if following >= stop or not line or _split_name_quantity(line)[1] or _names_an_amount(line):
        return None
    amount = lines[following].strip()
    return following if amount and _is_whole_quantity(amount) else None


def _split_items(line: str) -> list[tuple[str, str]]:
    """(name, quantity text) of each item on a line: 「塩、こしょう 各少々」 -> 塩 少々, こしょう 少々; items joined
    by 、 each with its own amount (「豚肉 150g、キャベツ 1/4個」, a site's one-string list) are read one by one."""
    joined = _split_outside_brackets(line, "、，,")
    if len(joined) > 1 and all(_has_own_amount(piece) for piece in joined):
        return [item for piece in joined for item in _split_items(piece.strip())]
    name, quantity_text = _split_name_quantity(line)
    if not name:
        return []
    each = _EACH.match(quantity_text)
    if each:
        quantity_text = quantity_text[each.end():]
    separators = "、，,・･" if each else "、，,"
    names = [n.strip() for n in _split_outside_brackets(name, separators)]
    names = [n for n in names if n]
    if len(names) < 2:
        return [(name, quantity_text)]
    return [(n, quantity_text) for n in names]


def _has_own_amount(piece: str) -> bool:
    """True when PIECE of a line is an item with a name and an amount of its own (not 「1,000g」's 000g)."""
    name, quantity = _split_name_quantity(piece.strip())
    return bool(name) and not fold_width(name[:1]).isdigit() and bool(quantity) and _names_an_amount(quantity)


def _split_outside_brackets(text: str, separators: str) -> list[str]:
    pieces, depth, current = [], 0, []
    for ch in text:
        if ch in _OPEN:
            depth += 1
        elif ch in _CLOSE:
            depth = max(0, depth - 1)
        elif ch in separators and depth == 0:
            pieces.append("".join(current))
            current = []
            continue
        current.append(ch)
    pieces.append("".join(current))
    return pieces


_SPACE_RUN = re.compile(r"[ \t\u3000]+")


def _amount_first(line: str) -> tuple[str, str] | None:
    """(name, quantity) of an ingredient line that gives its amount first, or None.

    Recipe plugins join amount, unit and name in that order (「200g 豚肉」「1/2個 玉ねぎ」「大さじ 2 カレー粉」「少々 塩」):
    the first one or two words are a whole quantity (a number with a unit, a spoon measure, a named vague amount,
    or a bare number) and what follows names no amount of its own, so it is the name."""
    stripped = line.strip(" \t\u3000")
    first = fold_width(stripped[:1])
    if not (first.isdigit() or stripped.startswith(_amount_openers())):
        return None
    words = _SPACE_RUN.split(stripped, maxsplit=2)
    for width in (2, 1):
        if len(words) <= width:
            continue
        amount = " ".join(words[:width])
        name = " ".join(words[width:])
        if _is_whole_quantity(amount) and not _names_an_amount(name):
            return name, amount
    return None


@functools.cache
def _amount_openers() -> tuple[str, ...]:
    """How a quantity written before its name can begin, besides a digit: a spoon measure, a measuring container
    (measures.py), a named vague amount (VAGUE_AMOUNTS, defined with the quantities below)."""
    return (*SPOON_UNITS, *MEASURE_WORDS, *VAGUE_AMOUNTS)


def _is_whole_quantity(text: str) -> bool:
    quantity = parse_quantity(text)
    if quantity.note is not None:
        return False
    if quantity.vague is not None:
        return True
    return quantity.value is not None and (quantity.unit is not None or bool(re.fullmatch(r"[\d./０-９]+", text)))


def _names_an_amount(text: str) -> bool:
    quantity = parse_quantity(text)
    return quantity.value is not None or quantity.vague is not None


def _split_name_quantity(line: str) -> tuple[str, str]:
    """Split a name from its quantity: at a leader (…, ……, ・・・, ：) or else the last white space outside
    brackets (卵(60g 程度) 2個); a quantity in closing brackets (豚肉（200g）) when there is no other; or, on a line
    written amount first (「200g 豚肉」「大さじ2 しょうゆ」「400 g 鶏もも肉」), the amount before the first space."""
    amount_first = _amount_first(line)
    if amount_first is not None:
        return amount_first
    depth = 0
    split_at = -1
    leader: tuple[int, int] | None = None
    position = 0
    while position < len(line):
        ch = line[position]
        if ch in _OPEN:
            depth += 1
        elif ch in _CLOSE:
            depth = max(0, depth - 1)
        elif depth == 0:
            found = _LEADER.match(line, position)
            if found and position > 0:
                leader = (position, found.end())
                position = found.end()
                continue
            if ch in " \t\u3000":
                split_at = position
        position += 1
    if leader is not None:
        name, quantity = line[:leader[0]].strip(), line[leader[1]:].strip()
        if name:
            return name, quantity
    if split_at >= 0:
        name, quantity = line[:split_at].strip(), line[split_at:].strip()
        if name:
            return name, quantity
        return quantity, ""
    name = line.strip()
    bracketed = _BRACKET_TAIL.match(name)
    if bracketed:
        inside = parse_quantity(bracketed.group(2))
        if inside.value is not None or inside.vague is not None:
            return bracketed.group(1).strip(), bracketed.group(2).strip()
    return name, ""

def _parse_step_lines(lines: list[str], start: int, stop: int, source: str) -> tuple[Step, ...]:
    body = [(i, lines[i]) for i in range(start, stop)]
    numbered = any(_step_number(line)[0] is not None for _, line in body if line.strip())
    has_blank = any(not line.strip() for _, line in body[: _last_content(body)])
    blocks: list[tuple[int, int | None, list[str]]] = []  # (first line, number, texts)
    for index, line in body:
        if not line.strip():
            if has_blank and not numbered and blocks and blocks[-1][2]:
                blocks.append((-1, None, []))
            continue
        number, text = _step_number(line) if numbered else (None, line.strip())
        text = _without_timestamp(text)
        if numbered and number is not None:
            blocks.append((index + 1, number, [text]))
        elif blocks and (numbered or has_blank or continues_line(blocks[-1][2])) and blocks[-1][0] != -1:
            blocks[-1][2].append(text)
        else:
            if blocks and blocks[-1][0] == -1:
                blocks.pop()
            blocks.append((index + 1, None, [text]))
    steps = []
    next_number = 1
    for first_line, number, texts in blocks:
        if first_line == -1 or not any(t.strip() for t in texts):
            continue
        n = number if number is not None else next_number
        next_number = n + 1
        steps.append(Step(n=n, text="\n".join(t for t in texts if t.strip()), line=first_line))
    return tuple(steps)


def _last_content(body: list[tuple[int, str]]) -> int:
    last = 0
    for position, (_, line) in enumerate(body):
        if line.strip():
            last = position
    return last


_CIRCLED = re.compile(r"^\s*([\u2460-\u2473\u2776-\u277f\u24f5-\u24fe])\s*")
#: A step number alone on its line, the step's text on the next (「1」 then 「玉ねぎを切る。」, as pages are copied).
_NUMBER_ALONE = re.compile(r"^\s*(\d{1,3})\s*$")


def _with_number_lines_joined(lines: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """(text, section) lines with each step number alone on its line joined to the text after it (「1」「切る」 ->
    「1 切る」), in the number's section."""
    joined: list[tuple[str, str]] = []
    for line, section in lines:
        if joined and _is_number_alone(joined[-1][0]) and not _is_number_alone(line):
            joined[-1] = (f"{joined[-1][0]} {line}", joined[-1][1])
        else:
            joined.append((line, section))
    return joined


# A step number after a sentence's end inside one line (「1. 切る。2. 炒める。」「①切る。②炒める。」), not a reference to a
# step (「。②の卵を」: a particle follows).
_INLINE_NUMBER = re.compile(r"(?<=[。．.！!？?）)])[\s\u3000]*(?:([0-9０-９]{1,2})\s*[.．)）]|([\u2460-\u2473]))\s*"
                            r"(?![のをにへでとはもがや])")


def _inline_numbered_steps(line: str) -> list[str]:
    """A line that numbers its steps inside it, 1 to n in order from its start, as the n steps; else the line.

    Instructions flattened into one string by a site's plugin write 「1. 切る。 2. 炒める。 3. 煮る。」."""
    number, _ = _step_number(line)
    if number != 1:
        return [line]
    cuts = []
    expected = 2
    for match in _INLINE_NUMBER.finditer(line):
        found = int(match.group(1)) if match.group(1) else ord(match.group(2)) - 0x2460 + 1
        if found == expected:
            cuts.append(match.start())
            expected += 1
    if not cuts:
        return [line]
    bounds = [0, *cuts, len(line)]
    return [line[a:b].strip() for a, b in zip(bounds, bounds[1:]) if line[a:b].strip()]


def _is_number_alone(line: str) -> bool:
    number, rest = _step_number(line)
    return number is not None and not rest


def _step_number(line: str) -> tuple[int | None, str]:
    alone = _NUMBER_ALONE.match(fold_width(line))
    if alone:
        return int(alone.group(1)), ""
    circled = _CIRCLED.match(line)
    if circled:  # ①鶏肉は…: a circled number needs no space after it
        return int(fold_width(circled.group(1))), line[circled.end():].strip()
    folded = fold_width(line)
    match = _STEP_NUMBER.match(folded)
    if not match:
        return None, line.strip()
    digits = next(g for g in match.groups() if g)
    if not digits.isdigit():
        digits = fold_width(digits)
    # Map the position back onto the original line: fold_width keeps lengths for these characters.
    rest = folded[match.end():] if len(folded) == len(line) else folded[match.end():]
    original_rest = line[len(line) - len(rest):] if len(folded) == len(line) else rest
    return int(digits), original_rest.strip()


# ---------------------------------------------------------------------------
# Quantities

VAGUE_AMOUNTS = ("少々", "適量", "適宜", "ひとつまみ", "一つまみ", "ひとつかみ", "お好みで", "お好み", "好みで",
                 "少量", "適当", "たっぷり", "少し", "ひとかけ", "適当量")
_SPOON = re.compile(r"(大さじ|大匙|大スプーン|小さじ|小匙|小スプーン|大|小)\s*([\d./と]+)\s*(〜|-)?\s*([\d./]+)?(杯)?")
_NUMBER = r"(\d+(?:\.\d+)?(?:と\d+/\d+)?(?:/\d+)?|半分|半)"
_COUNT = re.compile(_NUMBER + r"\s*(?:(〜|-)\s*" + _NUMBER + r")?\s*([A-Za-zａ-ｚ㏄]+|[^\d\s、,（(）)〜\-]{1,4})?")
_UNITS = QUANTITY_UNITS
_UNIT_ALIASES = {**SPOON_UNITS,
                 "㏄": "cc", "ｃｃ": "cc", "CC": "cc", "mL": "ml", "ML": "ml", "L": "l", "G": "g", "KG": "kg"}


def _number(text: str) -> float:
    if text in ("半分", "半"):
        return 0.5
    whole = 0.0
    if "と" in text:
        head, text = text.split("と", 1)
        whole = float(head)
    if "/" in text:
        numerator, denominator = text.split("/", 1)
        if not denominator or float(denominator) == 0:
            raise ValueError(text)
        return whole + float(numerator) / float(denominator)
    return whole + float(text)


def parse_quantity(text: str) -> Quantity:
    """Parse an ingredient quantity: a value with a unit, a range, or a named vague amount.

    ``大さじ1`` -> 1 大さじ; ``2〜3個`` -> 2..3 個; ``1個（大）`` -> 1 個, note 大;
    ``少々`` -> vague 少々.  Unparseable text keeps ``text`` with no value.
    """
    original = text
    folded = fold_width(text).strip()
    note_parts = re.findall(r"[（(]([^）)]*)[）)]", folded)
    core = re.sub(r"[（(][^）)]*[）)]", " ", folded).strip()
    spoon = _SPOON.search(core)
    if spoon:
        unit = _UNIT_ALIASES[spoon.group(1)]
        try:
            value = _number(spoon.group(2))
            upper = _number(spoon.group(4)) if spoon.group(4) else None
        except ValueError:
            value, upper = None, None
        if value is not None:
            rest = (core[:spoon.start()] + core[spoon.end():]).strip()
            open_ended = spoon.group(3) and not spoon.group(4)
            note = " ".join(p for p in [*note_parts, rest, "以上" if open_ended else ""] if p) or None
            return Quantity(text=original, value=value, upper=upper, unit=unit, note=note)
    for count in _COUNT.finditer(core):
        unit_text = count.group(4) or ""
        unit = None
        for candidate in sorted(_UNITS, key=len, reverse=True):
            if unit_text.lower().startswith(candidate.lower()):
                unit = _UNIT_ALIASES.get(candidate, candidate.lower() if candidate.isascii() else candidate)
                break
        if unit_text and unit is None and count.group(1) in ("半", "半分"):
            continue
        try:
            value = _number(count.group(1))
            upper = _number(count.group(3)) if count.group(3) else None
        except ValueError:
            continue
        if unit == "cup":
            unit = "カップ"
        rest = (core[:count.start()] + core[count.end():]).strip(" 、,")
        if unit is None and unit_text:
            rest = (unit_text + " " + rest).strip()
        note = " ".join(p for p in [*note_parts, rest] if p) or None
        # "カップ1" writes the unit first.
        if unit is None and core[:count.start()].strip().endswith("カップ"):
            unit = "カップ"
            note = " ".join(p for p in [*note_parts] if p) or None
        return Quantity(text=original, value=value, upper=upper, unit=unit, note=note)
    for vague in VAGUE_AMOUNTS:
        if vague in core:
            rest = core.replace(vague, "", 1).strip()
            note = " ".join(p for p in [*note_parts, rest] if p) or None
            return Quantity(text=original, vague=vague, note=note)
    return Quantity(text=original, note=folded or None)


# ---------------------------------------------------------------------------
# schema.org Recipe: JSON-LD and HTML


def parse_html(text: str, source: str = "<text>") -> Recipe:
    """Find the schema.org Recipe of an HTML page: in its ``application/ld+json`` blocks, else in its microdata
    or RDFa attributes (:mod:`~kitchen_planner.analysis.html_items`), else under its visible 材料 / 作り方
    headings (:mod:`~kitchen_planner.analysis.html_text`).  The first that gives a recipe is read; when none
    does, the error of the first that found something (a JSON-LD syntax error, a Recipe without steps) is raised,
    saying what else was looked for."""
    from kitchen_planner.analysis.html_blocks import ld_json_blocks

    errors: list[RecipeError] = []
    blocks = ld_json_blocks(text)
    documents = []
    for line, block in blocks:
        try:
            documents.append(_ld_document(_load_json(block, source, line), line))
        except RecipeError as error:
            errors.append(error)
    ids: dict[str, dict] = {}
    for document in documents:  # a Recipe may name its steps by @id in another block
        for ident, node in document.ids.items():
            ids.setdefault(ident, node)
    candidates = _recipe_candidates(documents)
    if candidates:
        try:
            recipe = _first_readable(candidates, source, ids)
            return recipe if recipe.ingredients else replace(recipe, ingredients=_page_ingredients(text, source))
        except RecipeError as error:
            errors.append(error)
    try:
        return _recipe_from_markup(text, source)
    except RecipeError as error:
        errors.append(error)
    try:
        return _recipe_from_data_scripts(text, source)
    except RecipeError as error:
        errors.append(error)
    try:
        return _recipe_from_visible_text(text, source)
    except RecipeError as error:
        errors.append(error)
    looked = (f'{len(blocks)} <script type="application/ld+json"> block(s), microdata (itemscope/itemprop) '
              'and RDFa (typeof/property) items, the page\'s JSON data scripts, and visible 材料 / 作り方 headings')
    found = [error for error in errors if not isinstance(error, _NothingFound)]
    if found:
        first = found[0]
        raise RecipeError(f"{first.message} (looked in {looked})", path=source, line=first.line, code=first.code)
    raise RecipeError(f"the HTML page has no schema.org Recipe: looked in {looked}", path=source, code="E107")


def _page_ingredients(text: str, source: str) -> tuple[Ingredient, ...]:
    """The ingredients a page shows where its JSON-LD Recipe lists none (JSON-LD and page disagree): those of its
    microdata/RDFa Recipe item, else the list under its visible 材料 heading; none when neither reads."""
    from kitchen_planner.analysis.html_items import ItemNestingError, schema_items

    try:
        for line, item in schema_items(text):
            if "Recipe" in _short_types(item):
                found = _node_ingredients(item, source, line)
                if found:
                    return found
        return _recipe_from_visible_text(text, source).ingredients
    except (RecipeError, ItemNestingError):
        return ()


class _NothingFound(RecipeError):
    """E107 for a place of a page that holds no recipe at all (not a recipe that is wrong)."""

    code = "E107"


def _recipe_from_markup(text: str, source: str) -> Recipe:
    """The first microdata or RDFa Recipe item of an HTML page."""
    from kitchen_planner.analysis.html_items import ItemNestingError, microformats_as_microdata, schema_items

    try:
        items = schema_items(text)
    except ItemNestingError as error:
        raise RecipeError("microdata/RDFa items nested too deep", path=source, line=error.line,
                          code="E112") from None
    for line, item in items:
        if "Recipe" in _short_types(item):
            return _recipe_from_node(item, source, line)
    as_microdata = microformats_as_microdata(text)
    if as_microdata is not None:
        return _recipe_from_markup(as_microdata, source)
    raise _NothingFound("no schema.org Recipe in the microdata/RDFa items", path=source)


def _recipe_from_data_scripts(text: str, source: str) -> Recipe:
    """The Recipe inside a page's JSON data scripts (``<script id="__NEXT_DATA__" type="application/json">``, an
    app's ``window.__INITIAL_STATE__ = {...}``: tests/fixtures/pages14 next-data, initial-state), at any depth.
    A script that is no JSON is code, not a fault of the page: it is passed over."""
    from kitchen_planner.analysis.html_blocks import data_blocks

    documents = []
    for line, block in data_blocks(text):
        try:
            data = _load_json(block, source, line)
        except RecipeError:
            continue
        documents.append(_ld_document(_devalued(data), line))
    ids = {ident: node for document in reversed(documents) for ident, node in document.ids.items()}
    candidates = _recipe_candidates(documents)
    if not candidates:
        raise _NothingFound("no Recipe in the page's JSON data scripts", path=source)
    return _first_readable(candidates, source, ids)


#: The wrappers devalue writes round a value (["Reactive", 5]): Vue's reactive kinds.
_DEVALUE_WRAPPERS = frozenset({"Reactive", "ShallowReactive", "Ref", "ShallowRef", "EmptyRef", "EmptyShallowRef"})


def _devalued(data):
    """DATA decoded from devalue's flat form when it is in that form (a Nuxt 3 page's __NUXT_DATA__: one list
    whose objects' values and lists' items are indices into it; tests/fixtures/pages14 nuxt-data-payload), else
    DATA.  Indices that are negative (devalue's undefined, NaN, ...) or lead round to themselves are None."""
    def is_index(value) -> bool:
        return isinstance(value, int) and not isinstance(value, bool)

    def flat(value) -> bool:
        if isinstance(value, dict):
            return all(is_index(v) for v in value.values())
        if isinstance(value, list):
            wrapped = len(value) == 2 and value[0] in _DEVALUE_WRAPPERS and is_index(value[1])
            return wrapped or all(is_index(v) for v in value)
        return True

    if not (isinstance(data, list) and len(data) > 1 and isinstance(data[0], (list, dict)) and data[0]
            and all(flat(value) for value in data)):
        return data
    resolving: set[int] = set()

    def value_at(index, depth: int):
        if not is_index(index) or not 0 <= index < len(data) or index in resolving or depth > MAX_NESTING_DEPTH:
            return None
        value = data[index]
        resolving.add(index)
        try:
            if isinstance(value, dict):
                return {key: value_at(v, depth + 1) for key, v in value.items()}
            if isinstance(value, list):
                if len(value) == 2 and value[0] in _DEVALUE_WRAPPERS:
                    return value_at(value[1], depth + 1)
                return [value_at(v, depth + 1) for v in value]
            return value
        finally:
            resolving.discard(index)

    return value_at(0, 0)


def _recipe_from_visible_text(text: str, source: str) -> Recipe:
    """The recipe under an HTML page's visible 材料 / 作り方 headings (no structured data)."""
    from kitchen_planner.analysis.html_text import visible_lines

    name, lines = visible_lines(text)
    lines = [line for line in lines if not _is_fact_line(line.text)]  # 調理時間：40分 beside a heading: no line
    texts = [line.text for line in lines]
    sections = _heading_sections(texts, [line.heading for line in lines], need_ingredients=True)
    if sections is None:
        raise _NothingFound("no 材料 / 作り方 headings in the page's text", path=source)
    title = next((i for i, line in enumerate(lines) if line.heading == 1), None)
    description = "\n".join(texts[title + 1:sections.head_end]) if title is not None else ""
    return _renumbered(lambda: _recipe_from_sections(name, texts, sections, source, description),
                       [line.line for line in lines], source)


def _renumbered(read, numbers: list[int], source: str) -> Recipe:
    """The recipe READ gives from a list of lines, its (and its error's) line numbers those of the file: line
    ``n`` of the list is line ``numbers[n - 1]`` (a page's visible lines, a text's lines without its fact lines)."""
    try:
        recipe = read()
    except RecipeError as error:
        line = numbers[error.line - 1] if error.line and error.line <= len(numbers) else None
        raise RecipeError(error.message, path=source, line=line, code=error.code) from None
    return Recipe(name=recipe.name, description=recipe.description,
                  ingredients=tuple(replace(i, line=numbers[i.line - 1]) for i in recipe.ingredients),
                  steps=tuple(replace(s, line=numbers[s.line - 1]) for s in recipe.steps), source=source)


_SCRIPT_WRAPPER_HEAD = re.compile(r"^\s*(?:/\*\s*)?(?://\s*)?(?:<!--|<!\[CDATA\[)(?:\s*\*/)?")
_SCRIPT_WRAPPER_TAIL = re.compile(r"(?:/\*\s*)?(?://\s*)?(?:-->|\]\]>)(?:\s*\*/)?\s*$")


def _without_script_wrappers(text: str) -> str:
    """A script's JSON without the HTML comment or CDATA wrapper old pages put round it (``<!-- ... -->``,
    ``//<![CDATA[ ... //]]>``), the wrapper blanked so that line and column numbers stay those of the page."""
    for pattern in (_SCRIPT_WRAPPER_HEAD, _SCRIPT_WRAPPER_TAIL):
        match = pattern.search(text)
        if match:
            text = text[:match.start()] + re.sub(r"\S", " ", match.group(0)) + text[match.end():]
    return text


def _without_trailing_commas(text: str) -> str:
    """JSON with the commas before a closing ``}`` or ``]`` blanked (``["塩 少々",]``), strings left alone."""
    out = list(text)
    inside, escaped, comma = False, False, -1
    for position, ch in enumerate(text):
        if inside:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                inside = False
            continue
        if ch == '"':
            inside, comma = True, -1
        elif ch == ",":
            comma = position
        elif ch in "}]":
            if comma >= 0:
                out[comma] = " "
            comma = -1
        elif not ch.isspace():
            comma = -1
    return "".join(out)


#: A JSON string (kept as it is), or a JavaScript comment outside one (``// to the line end``, ``/* ... */``).
_STRING_OR_COMMENT = re.compile(r'"(?:\\.|[^"\\])*"|//[^\n]*|/\*.*?\*/', re.DOTALL)


def _without_comments(text: str) -> str:
    """JSON with JavaScript comments outside its strings blanked, a comment's line ends kept so that line numbers
    stay the page's; an unclosed ``/*`` is left for the parser to refuse."""
    def blank(match: re.Match) -> str:
        found = match.group(0)
        return found if found.startswith('"') else re.sub(r"[^\r\n]", " ", found)

    return _STRING_OR_COMMENT.sub(blank, text) if "/" in text else text


def _json_values_in_sequence(text: str, load):
    """The JSON values of a text that writes several one after another (``{...}\n{...}``, two objects pasted into
    one script), as a list; None when the text is no such sequence."""
    import json

    decoder = json.JSONDecoder(strict=False, parse_int=_json_integer, parse_constant=lambda name: None)
    values, position = [], 0
    while True:
        while position < len(text) and text[position] in " \t\r\n,;":
            position += 1
        if position >= len(text):
            break
        if text[position] not in "{[":
            return None
        try:
            value, position = decoder.raw_decode(text, position)
        except json.JSONDecodeError:
            return None
        values.append(value)
    return values if len(values) > 1 else None


def _load_json(text: str, source: str, line_offset: int):
    """JSON as pages ship it: raw line breaks and tabs inside strings, an HTML comment or CDATA wrapper and a
    byte-order mark are read; JavaScript comments, trailing commas and several values one after another are read
    when the text is no valid JSON as it stands (tests/fixtures/pages14 ld-comments, ld-concatenated-objects).
    A JSON string that is itself JSON-LD (a CMS field serialized twice) is read as that JSON."""
    import json

    def load(candidate: str):
        return json.loads(candidate, strict=False, parse_int=_json_integer, parse_constant=lambda name: None)

    text = _without_script_wrappers(text)
    if text.lstrip().startswith("\ufeff"):
        text = text.replace("\ufeff", " ", 1)
    check_json_nesting(text, source, RecipeError, "E112", line_offset)
    try:
        try:
            data = load(text)
        except json.JSONDecodeError as error:
            repaired = _without_trailing_commas(_without_comments(text))
            try:
                data = load(repaired)
            except json.JSONDecodeError:
                data = _json_values_in_sequence(repaired, load)
                if data is None:
                    raise error from None
        if isinstance(data, str) and data.strip()[:1] in ("{", "["):
            try:
                data = load(data)
            except json.JSONDecodeError as error:
                raise RecipeError(f"invalid JSON in the JSON string the block holds: {error.msg}", path=source,
                                  line=line_offset or None, code="E107") from None
        return data
    except RecipeError as error:
        raise RecipeError(error.message, path=source, line=line_offset or None, code=error.code) from None
    except json.JSONDecodeError as error:
        raise RecipeError(f"invalid JSON: {error.msg}", path=source,
                          line=error.lineno + max(0, line_offset - 1), code="E107") from None
    except ValueError as error:  # a number json cannot convert
        raise RecipeError(f"invalid JSON: {error}", path=source, line=line_offset or None, code="E107") from None


def parse_json_ld(text: str, source: str = "<text>", line_offset: int = 0) -> Recipe:
    """Parse a schema.org ``Recipe`` from JSON-LD (object, list, ``@graph``, or inside a page's or list's item);
    of several Recipes, the one :func:`_recipe_candidates` puts first."""
    data = _load_json(text, source, line_offset)
    document = _ld_document(data, line_offset)
    candidates = _recipe_candidates([document])
    if not candidates:
        recipe = _recipe_in_html_fields(data, source)
        if recipe is not None:
            return recipe
        raise _NothingFound('no object with "@type": "Recipe" in the JSON-LD', path=source, line=line_offset or None)
    return _first_readable(candidates, source, document.ids)


#: Where an object of a site's JSON names what it is (a post's title; WordPress: {"title": {"rendered": ...}}).
_TITLE_PROPERTIES = ("title", "name", "headline")
#: A string that holds HTML: a block element's start tag.
_HTML_FIELD = re.compile(r"<(?:h[1-6]|p|ul|ol|li|div|table|section|article)\b", re.IGNORECASE)


def _recipe_in_html_fields(data, source: str) -> Recipe | None:
    """The recipe in the first HTML string of a site's JSON with no Recipe object that reads as one, named by the
    nearest object's title where the HTML names none: a CMS's API answer holding each post's rendered HTML
    (WordPress REST: content.rendered; tests/fixtures/pages14 wp-rest-post).  None when no field reads."""
    def title(node: dict, inherited: str) -> str:
        for key in _TITLE_PROPERTIES:
            value = node.get(key)
            if isinstance(value, dict):
                value = next((v for v in value.values() if isinstance(v, str)), "")
            text = _plain(_first_text(value))
            if text:
                return text
        return inherited

    def walk(node, name: str) -> Recipe | None:
        if isinstance(node, list):
            return next((found for item in node if (found := walk(item, name)) is not None), None)
        if isinstance(node, dict):
            name = title(node, name)
            return next((found for value in node.values() if (found := walk(value, name)) is not None), None)
        if isinstance(node, str) and _HTML_FIELD.search(node):
            try:
                recipe = parse_html(node, source)
            except RecipeError:
                return None
            return recipe if recipe.name else replace(recipe, name=name)
        return None

    return walk(data, "")


def _first_readable(candidates: list[tuple[dict, _LdDocument]], source: str, ids: dict[str, dict]) -> Recipe:
    """The first of CANDIDATES that reads as a recipe; else the error of the first."""
    first_error = None
    for recipe, document in candidates:
        try:
            return _recipe_from_node(recipe, source, document.line, ids)
        except RecipeError as error:
            first_error = first_error or error
    raise first_error


@dataclass(frozen=True)
class _LdDocument:
    """One JSON-LD document (a file, or a page's ld+json block): its first line, its Recipes in order, those it
    marks as the page's own (found under a mainEntity, or with mainEntityOfPage), the @ids its WebPages name as
    their mainEntity, and its nodes by @id."""

    line: int
    recipes: tuple[dict, ...]
    main: tuple[dict, ...]
    main_ids: frozenset[str]
    ids: dict[str, dict]


def _ld_document(data, line: int) -> _LdDocument:
    data = _normalized_ld(data)
    recipes: list[dict] = []
    main: list[dict] = []
    main_ids: set[str] = set()

    def walk(node, under_main: bool) -> None:
        if isinstance(node, list):
            for item in node:
                walk(item, under_main)
            return
        if not isinstance(node, dict):
            return
        if "Recipe" in _short_types(node):
            recipes.append(node)
            if under_main or node.get("mainEntityOfPage"):
                main.append(node)
            return
        entity = node.get("mainEntity")
        if isinstance(entity, dict) and isinstance(entity.get("@id"), str):
            main_ids.add(entity["@id"])
        # Where pages nest their Recipe: a graph, a WebPage's mainEntity, an ItemList's ListItem (item), a part.
        for key in ("@graph", "mainEntity", "itemListElement", "item", "hasPart"):
            if key in node:
                walk(node[key], key == "mainEntity")

    walk(data, False)
    if not recipes:
        recipes = _nested_recipes(data)
    ids: dict[str, dict] = {}
    _index_ids(data, ids)
    return _LdDocument(line, tuple(recipes), tuple(main), frozenset(main_ids), ids)


def _nested_recipes(data) -> list[dict]:
    """The Recipes anywhere in DATA, in document order, for JSON that does not nest its Recipe where JSON-LD does
    (a site's API answer, a list of posts, a page's ``__NEXT_DATA__`` or state blob: tests/fixtures/pages14
    api-nested-keys, next-data): objects typed Recipe under any key; else objects with no @type that carry both
    schema.org's recipeIngredient and recipeInstructions (a headless CMS's export: cms-no-type)."""
    typed: list[dict] = []
    untyped: list[dict] = []

    def walk(node) -> None:
        if isinstance(node, list):
            for item in node:
                walk(item)
        elif isinstance(node, dict):
            if "Recipe" in _short_types(node):
                typed.append(node)
                return
            if "@type" not in node and "recipeIngredient" in node and "recipeInstructions" in node:
                untyped.append(node)
                return
            for value in node.values():
                walk(value)

    walk(data)
    return typed or untyped


#: The keys of a JSON-LD value object ({"@value": "塩 少々", "@language": "ja"}:
#: https://www.w3.org/TR/json-ld11/#value-objects).
_VALUE_OBJECT_KEYS = frozenset({"@value", "@language", "@type", "@direction", "@index"})
#: A string that holds JSON-LD written as JSON (a headless CMS's SEO field: {"schema": {"raw": "{\"@type\": ...}"}}).
_JSON_LD_STRING = re.compile(r'^\s*[\[{].*"@type"\s*:.*[\]}]\s*$', re.DOTALL)


def _normalized_ld(node):
    """NODE with what sites write for JSON-LD's own forms replaced by those forms (tests/fixtures/pages14):
    a value object by its value (ld-value-objects); an object whose keys are all numbers by the list of its
    values in that order, as PHP's json_encode writes an array (ld-php-numbered-keys); a string that holds JSON-LD
    as JSON by that JSON (graphql-seo-raw)."""
    if isinstance(node, list):
        return [_normalized_ld(item) for item in node]
    if isinstance(node, dict):
        if "@value" in node and set(node) <= _VALUE_OBJECT_KEYS:
            return _normalized_ld(node["@value"])
        if node and all(isinstance(key, str) and key.isdigit() for key in node):
            return [_normalized_ld(node[key]) for key in sorted(node, key=int)]
        return {key: _normalized_ld(value) for key, value in node.items()}
    if isinstance(node, str) and len(node) > 20 and _JSON_LD_STRING.match(node):
        held = _json_held_in_string(node)
        return node if held is None else _normalized_ld(held)
    return node


def _json_held_in_string(text: str):
    """The JSON a string value holds, or None when it holds none (or JSON nested too deep to read)."""
    import json

    try:
        check_json_nesting(text, "<string>", RecipeError, "E112")
        return json.loads(text, strict=False, parse_int=_json_integer, parse_constant=lambda name: None)
    except (RecipeError, ValueError):
        return None


def _index_ids(node, ids: dict[str, dict]) -> None:
    """Every node of NODE that has an @id and more than a reference's keys, by its @id (the first of a name)."""
    if isinstance(node, list):
        for item in node:
            _index_ids(item, ids)
    elif isinstance(node, dict):
        ident = node.get("@id")
        if isinstance(ident, str) and not set(node) <= {"@id", "@type"}:
            ids.setdefault(ident, node)
        for value in node.values():
            if isinstance(value, (list, dict)):
                _index_ids(value, ids)


def _recipe_candidates(documents: list[_LdDocument]) -> list[tuple[dict, _LdDocument]]:
    """The Recipes of a page's (or file's) JSON-LD documents that may be its own, in the order to read them, each
    with the document it is in.

    Pages also carry other Recipes (a "goes well with" list, a plugin's stub of the same recipe, a menu).  The
    page's own is the one it marks so (a WebPage's mainEntity, inline or by @id; a Recipe with mainEntityOfPage)
    when it marks one, else any; of those, the first in page order that has recipeInstructions is read, the
    others only when it cannot be."""
    everything = [(recipe, document) for document in documents for recipe in document.recipes]
    main_ids = {ident for document in documents for ident in document.main_ids}
    marked = [(recipe, document) for recipe, document in everything
              if any(recipe is main for main in document.main) or recipe.get("@id") in main_ids]
    candidates = marked or everything
    return ([(r, d) for r, d in candidates if r.get("recipeInstructions")] +
            [(r, d) for r, d in candidates if not r.get("recipeInstructions")])


def _recipe_from_node(recipe: dict, source: str, line_offset: int, ids: dict[str, dict] | None = None) -> Recipe:
    """A Recipe from a schema.org Recipe object (JSON-LD, or a microdata/RDFa item in the same shape); IDS are the
    nodes its {"@id": ...} references may name."""
    ids = ids or {}
    # a Recipe is a CreativeWork: with no name, its headline names it (tests/fixtures/pages14 ld-headline-no-name)
    name = _plain(_first_text(recipe.get("name", ""))) or _plain(_first_text(recipe.get("headline", "")))
    description = _plain(_joined_text(recipe.get("description", "")))
    ingredients = _node_ingredients(recipe, source, line_offset)
    steps = []
    try:
        instructions = _instruction_texts(recipe.get("recipeInstructions") or recipe.get("step")
                                          or recipe.get("instructions"), ids)
        if len(instructions) == 1 and _numbered_from_one(instructions[0][0]):
            # one HowToStep that holds every step, numbered line by line (a plugin's single step box)
            instructions = _instruction_texts(instructions[0][0], ids, instructions[0][1])
    except _MissingReference as missing:
        raise RecipeError(f'recipeInstructions refers to {{"@id": "{missing}"}}, which the JSON-LD does not hold',
                          path=source, line=line_offset or None, code="E107") from None
    except _DeepReferences as deep:
        raise RecipeError(f'recipeInstructions refer through over {MAX_NESTING_DEPTH} nodes by @id (at "{deep}")',
                          path=source, line=line_offset or None, code="E112") from None
    for text_item, section in instructions:
        _check_line(text_item, source, line_offset or None, limit=max(MAX_LINE_CHARS, MAX_STEP_CHARS))
        number, body = _step_number(text_item)
        text_item = _without_timestamp(body if number is not None and body else text_item)
        steps.append(Step(n=len(steps) + 1, text=text_item, line=0, section=section))
        if len(steps) > MAX_STEPS:
            break
    if not steps:
        raise RecipeError("the Recipe has no recipeInstructions", path=source, line=line_offset or None,
                          code="E106")
    _check_counts(tuple(steps), ingredients, source)
    return Recipe(name=name, description=description, ingredients=ingredients, steps=tuple(steps),
                  source=source)


def _node_ingredients(recipe: dict, source: str, line_offset: int) -> tuple[Ingredient, ...]:
    """The ingredients of a schema.org Recipe object: text lines (group headers among them), ingredient objects,
    and a page's headings with no itemprop (:class:`ListHeading`)."""
    # HowTo's own properties (a Recipe is a HowTo): supply for the ingredients, step for the instructions
    # and data-vocabulary.org's ingredient (tests/fixtures/pages14 microdata-data-vocabulary)
    raw_ingredients = (recipe.get("recipeIngredient") or recipe.get("ingredients") or recipe.get("supply")
                       or recipe.get("ingredient") or [])
    if isinstance(raw_ingredients, (str, dict)):  # one item, written without its list
        raw_ingredients = [raw_ingredients]
    if isinstance(raw_ingredients, list) and any(isinstance(item, list) for item in raw_ingredients):
        # a list per ingredient group (tests/fixtures/pages14 ld-ingredients-list-of-lists): its items in order
        raw_ingredients = _flattened(raw_ingredients)
    if not isinstance(raw_ingredients, list):
        raise RecipeError(f"recipeIngredient must be a list of text, not {_json_kind(raw_ingredients)}",
                          path=source, line=line_offset or None, code="E107")
    lines: list[str] = []
    for position, item in enumerate(raw_ingredients, start=1):
        if item is None:  # a CMS's empty repeater row (tests/fixtures/pages14 ld-null-items)
            continue
        if isinstance(item, ListHeading):  # a page's heading with no itemprop among its ingredient items
            heading = _group_heading_line(item, first=not lines)
            if heading is not None:
                lines.append(heading)
            continue
        if isinstance(item, dict):
            item = _ingredient_object_text(item, position, source, line_offset)
        if not isinstance(item, str):
            raise RecipeError(f"recipeIngredient item {position} must be text, not {_json_kind(item)}",
                              path=source, line=line_offset or None, code="E107")
        lines_of_item = _plain(_headings_as_group_headers(item)).splitlines()
        if _BLOCK_TAG.search(item) or _BREAK_TAG.search(item):  # rich text: its blank lines are the markup's
            lines_of_item = [line for line in lines_of_item if line.strip()]
        for line in (lines_of_item or [""]):
            _check_line(line, source, line_offset or None)
            lines.append(line)
    _check_ingredient_lines(lines, 0, len(lines), source, line_offset)
    return _parse_ingredient_lines(lines, 0, len(lines))


#: An HTML heading element and its text (group 2); also as written escaped (&lt;h4&gt;…&lt;/h4&gt;).
_HTML_HEADING = re.compile(r"(?:<|&lt;)h([1-6])\b[^<>]*?(?:>|&gt;)(.*?)(?:<|&lt;)/h\1\s*(?:>|&gt;)",
                           re.IGNORECASE | re.DOTALL)


def _headings_as_group_headers(text: str) -> str:
    """An ingredient rich-text string with each heading in it a group header line (<h4>たれ</h4>: 【たれ】), the
    list's own heading (<h3>材料（2人分）</h3>) none (tests/fixtures/pages14 ld-ingredients-html-headings)."""
    if "h" not in text or not _HTML_HEADING.search(text):
        return text

    def header(match: re.Match) -> str:
        line = _group_heading_line(_plain(match.group(2)), first=False)
        return f"<br>{line}<br>" if line else "<br>"

    return _HTML_HEADING.sub(header, text)


def _flattened(items: list) -> list:
    """ITEMS with each list among them replaced by its own items, at any depth, in order."""
    flat: list = []
    for item in items:
        if isinstance(item, list):
            flat.extend(_flattened(item))
        else:
            flat.append(item)
    return flat


def _group_heading_line(text: str, first: bool) -> str | None:
    """The group header line (spec: 【X】) for a heading a page writes with no itemprop among its ingredient items
    (「【A】」, 「仕上げ用」), or None for what heads no group: the list's own heading (材料（2人分）), a note (※…),
    a sentence, text with an amount.  Before the first item only a header by its own form (【A】, ■たれ) is one:
    the page's other text there (a lead, a time) is no heading of the list."""
    text = text.strip()
    if not text or _is_list_heading(text) or text[0] in "※＊*" or text.endswith(("。", "．")):
        return None
    if _header_label(text) is not None:
        return text
    if text[0] in HEADING_MARKS and not _split_name_quantity(text[1:].strip())[1]:
        return f"【{text[1:].strip()}】"
    if first or _names_an_amount(text):
        return None
    return f"【{text}】"


#: Where an ingredient object (schema.org HowToSupply, PropertyValue) gives its amount, in the order looked at.
_AMOUNT_PROPERTIES = ("requiredQuantity", "amount", "value", "quantity")
#: Where an ingredient object gives the unit of a bare number amount (a recipe API's {"amount": "100", "unit": "g"};
#: schema.org's unitText on PropertyValue): tests/fixtures/pages14 ld-ingredients-unit-field.
_UNIT_PROPERTIES = ("unit", "unitText", "unitName")


def _ingredient_object_text(item: dict, position: int, source: str, line_offset: int) -> str:
    """An ingredient written as an object, as a line 「name amount」: a HowToSupply's requiredQuantity (text, or a
    QuantitativeValue's value and unitText), a PropertyValue's value."""
    name = _plain(_first_text(item.get("name")))
    if not name:
        raise RecipeError(f"recipeIngredient item {position} is an object with no name", path=source,
                          line=line_offset or None, code="E107")
    amount = next((item[key] for key in _AMOUNT_PROPERTIES if item.get(key) not in (None, "")), "")
    if isinstance(amount, dict):
        value = amount.get("value")
        unit = amount.get("unitText") or amount.get("unitCode") or ""
        amount = f"{_number_text(value)}{unit}" if value is not None else ""
    elif isinstance(amount, (int, float)) and not isinstance(amount, bool):
        amount = _number_text(amount)
    amount = _plain(amount) if isinstance(amount, str) else ""
    unit = next((_plain(item[key]) for key in _UNIT_PROPERTIES if isinstance(item.get(key), str)), "")
    if amount and unit and re.fullmatch(r"[\d./]+", amount):
        # a spoon measure is written before its number (大さじ2), any other unit after it (100g)
        amount = f"{unit}{amount}" if SPOON_UNITS.get(unit) and len(unit) > 1 else f"{amount}{unit}"
    return f"{name} {amount}".strip()


def _number_text(value) -> str:
    """A JSON number as a recipe writes it (150, not 150.0)."""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value) if not isinstance(value, (dict, list)) else ""


def _first_text(value) -> str:
    """A text property's value: the text, or the first text of several (a page that repeats its name)."""
    if isinstance(value, list):
        return next((v for v in value if isinstance(v, str)), "")
    return value if isinstance(value, str) else ""


def _joined_text(value) -> str:
    """A text property's value: the text, or several texts one a line."""
    if isinstance(value, list):
        return "\n".join(v for v in value if isinstance(v, str))
    return value if isinstance(value, str) else ""


def _json_integer(text: str) -> int:
    if len(text.lstrip("-")) > MAX_NUMBER_DIGITS:  # Python converts at most 4,300 digits; no recipe needs 41
        raise RecipeError(f"a number of {len(text):,} digits; numbers have at most {MAX_NUMBER_DIGITS}",
                          code="E113")
    return int(text)


def _json_kind(value) -> str:
    return {dict: "an object", list: "a list", bool: "true/false", int: "a number", float: "a number",
            type(None): "null"}.get(type(value), "text")


class _MissingReference(ValueError):
    """A {"@id": ...} reference in the instructions to a node the JSON-LD does not hold."""


class _DeepReferences(ValueError):
    """{"@id": ...} references in the instructions that lead through over MAX_NESTING_DEPTH nodes."""


#: schema.org types that are media, not instructions (https://schema.org/MediaObject and its kinds; a Clip of a
#: video): pages put a video of the method or a step's photo among the steps; they are no step.
MEDIA_TYPES = frozenset({"MediaObject", "ImageObject", "VideoObject", "AudioObject", "Clip", "VideoGameClip",
                         "MovieClip", "Photograph", "3DModel", "DataDownload"})


def _instruction_texts(node, ids: dict[str, dict], section: str = "", seen: set[str] | None = None,
                       depth: int = 0) -> list[tuple[str, str]]:
    """(text, section) of each step in a recipeInstructions value: text (numbered lines, HTML), a list, a
    HowToStep (its text, else its name; or its HowToDirection/HowToTip parts), a HowToSection (its steps, under
    its name), an ItemList of ListItems (in their positions), a reference to a node by @id (IDS; each node read
    once: SEEN, DEPTH references deep at most MAX_NESTING_DEPTH); media go."""
    if node is None:
        return []
    seen = set() if seen is None else seen
    if isinstance(node, str):
        if "h" in node and _HTML_HEADING.search(node):
            return _sectioned_instruction_texts(node, ids, section)
        text = _plain(node, breaks_in_blocks=True)
        lines = [(line.strip(), section) for line in re.split(rf"(?<![{CONTINUING_COMMAS}])\n+", text)
                 if line.strip()]  # 、\n: one sentence
        lines = _without_shared_bullet(lines)
        return [(step, section) for line, _ in _with_number_lines_joined(lines) for block in _block_steps(line)
                for step in _inline_numbered_steps(block)]
    if isinstance(node, list):
        texts: list[tuple[str, str]] = []
        for item in _in_positions(node):
            found = _instruction_texts(item, ids, section, seen, depth)
            if texts and found and _is_tip(item):  # a HowToTip among steps: a note on the step before it
                texts[-1] = ("\n".join([texts[-1][0], *(text for text, _ in found)]), texts[-1][1])
            else:
                texts.extend(found)
        return _with_number_lines_joined(texts)  # ["1", "切る。", "2", ...]: a number and its step
    if not isinstance(node, dict):
        return []
    if set(node) <= {"@id", "@type"} and isinstance(node.get("@id"), str):
        ident = node["@id"]
        if ident not in ids:
            raise _MissingReference(ident)
        if ident in seen:
            return []  # a node named again, or inside itself: read once
        if depth >= MAX_NESTING_DEPTH:
            raise _DeepReferences(ident)
        seen.add(ident)
        return _instruction_texts(ids[ident], ids, section, seen, depth + 1)
    kinds = _short_types(node)
    if kinds & MEDIA_TYPES:
        return []
    if "HowToStep" in kinds and "text" not in node and _is_step_parts(node.get("itemListElement")):
        # schema.org: a HowToStep's itemListElement holds its HowToDirection and HowToTip parts, one step
        parts = _instruction_texts(node.get("itemListElement"), ids, section, seen, depth)
        return [("\n".join(text for text, _ in parts), section)] if parts else []
    if "ListItem" in kinds and "item" in node:
        return _instruction_texts(node["item"], ids, section, seen, depth)
    if "HowToSection" in kinds or (("itemListElement" in node or "steps" in node) and "text" not in node):
        name = _plain(_first_text(node.get("name"))) if "HowToSection" in kinds else ""
        inner = " / ".join(part for part in (section, name) if part)
        # schema.org's superseded HowToSection.steps (tests/fixtures/pages14 ld-section-old-steps) is read too
        return _instruction_texts(node.get("itemListElement", node.get("steps")), ids, inner, seen, depth)
    markup = _joined_text(node.get("text"))
    if len(_LIST_ITEM_TAG.findall(markup)) >= 2:
        # a step's text that is a list of steps (one rich-text box: tests/fixtures/pages14 ld-one-step-html-list)
        return _instruction_texts(markup, ids, section, seen, depth)
    text = _plain(markup) or _plain(_joined_text(node.get("description")))
    if not text:
        name = _plain(_first_text(node.get("name")))  # a summary; not a label alone (手順1, STEP 2)
        text = "" if _is_number_alone(name) else name
    return [(text, section)] if text else []


def _sectioned_instruction_texts(text: str, ids: dict[str, dict], section: str) -> list[tuple[str, str]]:
    """The steps of an instructions rich-text string with headings in it (<h3>下ごしらえ</h3><ol>…</ol>), each
    heading the section of the steps after it (tests/fixtures/pages14 ld-instructions-html-headings)."""
    found: list[tuple[str, str]] = []
    position, current = 0, section
    for match in _HTML_HEADING.finditer(text):
        found.extend(_instruction_texts(text[position:match.start()], ids, current))
        name = _plain(match.group(2))
        current = " / ".join(part for part in (section, name) if part)
        position = match.end()
    found.extend(_instruction_texts(text[position:], ids, current))
    return found


#: Marks a list of steps may be bulleted with (「・切る。」); a hyphen only where every line has it.
_STEP_BULLETS = "・･•‐-–"


def _without_shared_bullet(lines: list[tuple[str, str]]) -> list[tuple[str, str]]:
    """LINES without their leading bullet when two or more lines all begin with the same one (an instructions
    string written as a bulleted list: tests/fixtures/pages14 ld-instructions-bullets)."""
    marks = {line[:1] for line, _ in lines}
    doubled = any(line[1:2] in _STEP_BULLETS for line, _ in lines)  # 「--」「・・」: a rule or an ellipsis
    if len(lines) < 2 or len(marks) != 1 or not marks <= set(_STEP_BULLETS) or doubled:
        return lines
    return [(line[1:].strip(), section) for line, section in lines]


_LIST_ITEM_TAG = re.compile(r"(?:<|&lt;)li\b", re.IGNORECASE)


def _numbered_from_one(text: str) -> bool:
    """True when TEXT's lines number two or more steps, the first 1 (「1. 割る\n2. 焼く」)."""
    numbers = [_step_number(line)[0] for line in text.splitlines() if line.strip()]
    found = [n for n in numbers if n is not None]
    return len(found) >= 2 and found[0] == 1 and numbers[0] == 1


def _in_positions(items: list) -> list:
    """A list's items in the order of their schema.org ``position`` when every item gives one as a number (an
    ItemList's ListItems), else as listed."""
    positions = [item.get("position") if isinstance(item, dict) else None for item in items]
    if len(items) < 2 or not all(isinstance(p, (int, float)) or (isinstance(p, str) and p.strip().isdigit())
                                 for p in positions):
        return items
    return [item for _, item in sorted(zip((float(p) for p in positions), items), key=lambda pair: pair[0])]


def _block_steps(block: str) -> list[str]:
    """The steps of one block of an instructions string (a <p> or <li>): one step, its <br> lines kept as lines,
    unless those lines are numbered (「<p>1. 切る<br>2. 焼く</p>」: one step a line)."""
    lines = [line.strip() for line in block.split(LINE_IN_BLOCK) if line.strip()]
    if any(_step_number(line)[0] is not None for line in lines[1:]):
        return lines
    return ["\n".join(lines)] if lines else []


_STEP_PARTS = frozenset({"HowToDirection", "HowToTip"})


def _short_types(item) -> set[str]:
    """ITEM's schema.org @type names without their vocabulary (https://schema.org/HowToTip, schema:HowToTip: HowToTip)."""
    kind = item.get("@type") if isinstance(item, dict) else None
    kinds = kind if isinstance(kind, list) else [kind]
    names = {re.split(r"[/#:]", k.strip())[-1] for k in kinds if isinstance(k, str)}
    # a type the reader knows, written in another case ("recipe": tests/fixtures/pages14 ld-type-lowercase)
    return {_KNOWN_TYPES.get(name.casefold(), name) for name in names}


#: The schema.org types the reader acts on, by their case-folded names.
_KNOWN_TYPES = {name.casefold(): name for name in ("Recipe", "HowToStep", "HowToSection", "HowToDirection",
                                                    "HowToTip", "ListItem", "ItemList", *MEDIA_TYPES)}


def _is_tip(item) -> bool:
    """True when ITEM is a schema.org HowToTip (a note in the instructions, shown unnumbered, no step of its own)."""
    return "HowToTip" in _short_types(item)


def _is_step_parts(items) -> bool:
    """True when ITEMS (a HowToStep's itemListElement) are all HowToDirection / HowToTip parts of that one step."""
    if not isinstance(items, list) or not items:
        return False
    return all(_short_types(item) & _STEP_PARTS for item in items)


_BREAK_TAG = re.compile(r"<br\s*/?>", re.IGNORECASE)
_BLOCK_TAG = re.compile(r"</?(?:p|div|li|ol|ul|h[1-6]|tr|dd|dt|dl|section|table|blockquote)(?:\s[^<>]*)?/?>",
                        re.IGNORECASE)
# An HTML tag or comment; not a bracketed group name of the recipe format (<タレ>, <A>: spec, group headers).
_TAG = re.compile(r"<!--.*?-->|<(?![A-Z]>)/?[A-Za-z][A-Za-z0-9]*(?:\s[^<>]*)?/?>", re.DOTALL)
_ENTITY = re.compile(r"&(?:[A-Za-z][A-Za-z0-9]{1,31}|#[0-9]{1,7}|#[xX][0-9A-Fa-f]{1,6});")
#: A <br> inside a block (<p>…<br>…</p>) in a text read with ``breaks_in_blocks``: a line of the block, not a block.
LINE_IN_BLOCK = "\x0b"


def _without_markup(text: str, breaks_in_blocks: bool) -> str:
    """TEXT with each block tag a line end and other tags gone; a <br> is LINE_IN_BLOCK when asked for and the text
    has blocks."""
    line_break = LINE_IN_BLOCK if breaks_in_blocks and _BLOCK_TAG.search(text) else "\n"
    return _TAG.sub("", _BLOCK_TAG.sub("\n", _BREAK_TAG.sub(line_break, text)))


def _plain(value, breaks_in_blocks: bool = False) -> str:
    """A JSON-LD text as plain text: a block tag or <br> ends a line, other tags go, entities are decoded (also
    when written twice, ``&amp;nbsp;``), HTML written escaped (``&lt;li&gt;``, a CMS field copied into JSON) is
    HTML too, and a no-break space is a space."""
    import html

    if not isinstance(value, str):
        return ""
    value = re.sub(r"[\ud800-\udfff]", "\ufffd", value)  # "\\ud800" in JSON is no character: it cannot be written out
    text = html.unescape(_without_markup(value, breaks_in_blocks))
    if _ENTITY.search(text):
        text = html.unescape(text)
    if "<" in text and _TAG.search(text):
        text = _without_markup(text, breaks_in_blocks)
    return text.replace("\u00a0", " ").strip()
