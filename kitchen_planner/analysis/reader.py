"""Recipe data (spec/recipe-format.md) and schema.org Recipe (JSON-LD, HTML) -> Recipe.

Files are read as bytes and decoded as UTF-8 (with or without BOM),
Shift_JIS/CP932 or EUC-JP; anything else, binary data, empty files and files
over :data:`MAX_RECIPE_BYTES` are refused with a coded :class:`RecipeError`.

Errors:
    E101 empty file            E102 binary data            E103 file too large
    E104 unknown encoding      E105 no [steps] section     E106 no steps
    E107 bad JSON-LD / no Recipe in it                     E108 file not found
"""

from __future__ import annotations

import html
import json
import re
from html.parser import HTMLParser
from pathlib import Path

from kitchen_planner.errors import RecipeError
from kitchen_planner.analysis.measures import QUANTITY_UNITS, SPOON_UNITS
from kitchen_planner.analysis.textnorm import fold_width
from kitchen_planner.types import Ingredient, Quantity, Recipe, Step

MAX_RECIPE_BYTES = 5 * 1024 * 1024  # a real recipe is a few kB; refuse anything over 5 MiB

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
    if b"\x00" in data[:65536]:
        raise RecipeError("the file holds binary data (NUL bytes), not recipe text "
                          "(UTF-16 is not supported: save it as UTF-8)", path=source, code="E102")
    candidates = []
    for encoding in ("utf-8", "cp932", "euc_jp"):
        try:
            text = data.decode(encoding)
        except UnicodeDecodeError:
            continue
        if encoding == "utf-8":
            candidates.append((1.0, encoding, text))
            break  # valid UTF-8 is never a coincidence for Japanese text
        if _PLAUSIBLE_LEGACY.search(text) is None and _japanese_score(text) > 0.05:
            candidates.append((_japanese_score(text), encoding, text))
    if not candidates:
        raise RecipeError("the file is not UTF-8, Shift_JIS/CP932 or EUC-JP text; "
                          "re-save it in UTF-8", path=source, code="E104")
    candidates.sort(key=lambda c: -c[0])
    text = candidates[0][2]
    control = sum(1 for ch in text if ord(ch) < 32 and ch not in "\r\n\t\f")
    if control > max(8, len(text) // 100):
        raise RecipeError("the file holds binary data (control characters), not recipe text",
                          path=source, code="E102")
    return text


# Characters a legacy decoding produces only from bytes that were never Japanese text:
# C1 controls, the vendor private-use area, and half-width katakana runs.
_PLAUSIBLE_LEGACY = re.compile(r"[\u0080-\u009f\ue000-\uf8ff]|[\uff61-\uff9f]{4,}")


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
    if re.search(r"<(html|script|head|body|!doctype)\b", stripped[:20000], re.IGNORECASE):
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
_LEADING_LETTER = re.compile(r"^\s*([A-Za-zＡ-Ｚａ-ｚ])[\s\u3000]+")
_STEP_NUMBER = re.compile(r"^\s*(?:\(\s*(\d+)\s*\)|（\s*(\d+)\s*）|([\u2460-\u2473\u2776-\u277f])|(\d+)\s*[\.．](?!\d)|(\d+)\s*[\)）:：、]|(\d+)[\s\u3000]+)\s*")


def parse_recipe_data(text: str, source: str = "<text>") -> Recipe:
    """Parse the recipe data format (spec/recipe-format.md)."""
    lines = text.replace("\ufeff", "").splitlines()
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
        raise RecipeError("no [steps] (or [作り方]) section: the recipe data format needs one",
                          path=source, code="E105")
    head_end = min(sections.values())
    head = [(i, line.strip()) for i, line in enumerate(lines[:head_end]) if line.strip()]
    name = head[0][1] if head else ""
    description = "\n".join(line for _, line in head[1:])

    ingredients: tuple[Ingredient, ...] = ()
    if "ingredients" in sections:
        start = sections["ingredients"] + 1
        stop = sections["steps"] if sections["steps"] > start else len(lines)
        ingredients = _parse_ingredient_lines(lines, start, stop)
    steps_start = sections["steps"] + 1
    steps_stop = len(lines)
    if sections.get("ingredients", -1) > sections["steps"]:
        steps_stop = sections["ingredients"]
    steps = _parse_step_lines(lines, steps_start, steps_stop, source)
    if not steps:
        raise RecipeError("the [steps] section is empty", path=source, line=sections["steps"] + 1, code="E106")
    return Recipe(name=name, description=description, ingredients=ingredients, steps=steps, source=source)


def _split_group_header(label: str) -> tuple[str, ...]:
    label = fold_width(label.strip())
    names = [label]
    if label and label[0] in fold_width(LEADING_MARKS) + LEADING_MARKS and len(label) > 1:
        names = [label[0], label[1:].strip()]
    return tuple(n for n in names if n)


def _parse_ingredient_lines(lines: list[str], start: int, stop: int) -> tuple[Ingredient, ...]:
    result = []
    group: tuple[str, ...] = ()
    for index in range(start, stop):
        raw = lines[index]
        if not raw.strip():
            group = ()
            continue
        header = _GROUP_HEADER.match(raw)
        if header:
            label = next(g for g in header.groups() if g)
            group = _split_group_header(label)
            continue
        line = raw.strip()
        groups = list(group)
        mark = _LEADING_MARK.match(line)
        if mark:
            groups.append(fold_width(mark.group(1)))
            line = line[mark.end():]
        else:
            letter = _LEADING_LETTER.match(line)
            if letter and len(line) > letter.end():
                groups.append(fold_width(letter.group(1)).upper())
                line = line[letter.end():]
        name, quantity_text = _split_name_quantity(line)
        if not name:
            continue
        quantity = parse_quantity(quantity_text) if quantity_text else None
        result.append(Ingredient(name=name, quantity=quantity, groups=tuple(dict.fromkeys(groups)),
                                 line=index + 1))
    return tuple(result)


def _split_name_quantity(line: str) -> tuple[str, str]:
    """Split at the last run of white space outside brackets (卵(60g 程度) 2個)."""
    depth = 0
    split_at = -1
    for position, ch in enumerate(line):
        if ch in "(（[［「【":
            depth += 1
        elif ch in ")）]］」】":
            depth = max(0, depth - 1)
        elif ch in " \t\u3000" and depth == 0:
            split_at = position
    if split_at < 0:
        return line.strip(), ""
    name, quantity = line[:split_at].strip(), line[split_at:].strip()
    if not name:
        return quantity, ""
    return name, quantity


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
        if numbered and number is not None:
            blocks.append((index + 1, number, [text]))
        elif blocks and (numbered or has_blank) and blocks[-1][0] != -1:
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


def _step_number(line: str) -> tuple[int | None, str]:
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


class _LdJsonExtractor(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.blocks: list[tuple[int, str]] = []
        self._inside = False
        self._line = 0
        self._buffer: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag == "script" and any(k == "type" and (v or "").strip().lower() == "application/ld+json"
                                   for k, v in attrs):
            self._inside = True
            self._line = self.getpos()[0]
            self._buffer = []

    def handle_endtag(self, tag):
        if tag == "script" and self._inside:
            self.blocks.append((self._line, "".join(self._buffer)))
            self._inside = False

    def handle_data(self, data):
        if self._inside:
            self._buffer.append(data)


def parse_html(text: str, source: str = "<text>") -> Recipe:
    """Find the schema.org Recipe in an HTML page's ``application/ld+json`` blocks."""
    extractor = _LdJsonExtractor()
    extractor.feed(text)
    extractor.close()
    if not extractor.blocks:
        raise RecipeError('the HTML page has no <script type="application/ld+json"> block with a Recipe',
                          path=source, code="E107")
    errors = []
    for line, block in extractor.blocks:
        try:
            return parse_json_ld(block, source, line_offset=line)
        except RecipeError as error:
            errors.append(error)
    first = errors[0]
    raise RecipeError(first.message, path=source, line=first.line, code=first.code)


def parse_json_ld(text: str, source: str = "<text>", line_offset: int = 0) -> Recipe:
    """Parse a schema.org ``Recipe`` from JSON-LD (object, list, or ``@graph``)."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise RecipeError(f"invalid JSON: {error.msg}", path=source,
                          line=error.lineno + max(0, line_offset - 1), code="E107") from None
    recipe = _find_recipe_node(data)
    if recipe is None:
        raise RecipeError('no object with "@type": "Recipe" in the JSON-LD', path=source,
                          line=line_offset or None, code="E107")
    name = _plain(recipe.get("name", ""))
    description = _plain(recipe.get("description", ""))
    ingredients = []
    raw_ingredients = recipe.get("recipeIngredient") or recipe.get("ingredients") or []
    if isinstance(raw_ingredients, str):
        raw_ingredients = [raw_ingredients]
    for position, item in enumerate(raw_ingredients):
        line = _plain(item if isinstance(item, str) else str(item))
        if not line:
            continue
        mark = _LEADING_MARK.match(line)
        groups: tuple[str, ...] = ()
        if mark:
            groups = (fold_width(mark.group(1)),)
            line = line[mark.end():]
        ingredient_name, quantity_text = _split_name_quantity(line)
        ingredients.append(Ingredient(name=ingredient_name,
                                      quantity=parse_quantity(quantity_text) if quantity_text else None,
                                      groups=groups, line=position + 1))
    steps = []
    for text_item in _instruction_texts(recipe.get("recipeInstructions")):
        number, body = _step_number(text_item)
        steps.append(Step(n=len(steps) + 1, text=body if number is not None else text_item, line=0))
    if not steps:
        raise RecipeError("the Recipe has no recipeInstructions", path=source, code="E106")
    return Recipe(name=name, description=description, ingredients=tuple(ingredients), steps=tuple(steps),
                  source=source)


def _find_recipe_node(data):
    if isinstance(data, list):
        for item in data:
            found = _find_recipe_node(item)
            if found is not None:
                return found
        return None
    if not isinstance(data, dict):
        return None
    kind = data.get("@type")
    kinds = kind if isinstance(kind, list) else [kind]
    if any(isinstance(k, str) and k.split("/")[-1] == "Recipe" for k in kinds):
        return data
    for key in ("@graph", "mainEntity", "itemListElement"):
        if key in data:
            found = _find_recipe_node(data[key])
            if found is not None:
                return found
    return None


def _instruction_texts(node) -> list[str]:
    if node is None:
        return []
    if isinstance(node, str):
        text = _plain(node)
        return [line.strip() for line in re.split(r"\n+", text) if line.strip()]
    if isinstance(node, list):
        return [t for item in node for t in _instruction_texts(item)]
    if isinstance(node, dict):
        kind = node.get("@type")
        kinds = kind if isinstance(kind, list) else [kind]
        if "HowToSection" in kinds or ("itemListElement" in node and "text" not in node):
            return _instruction_texts(node.get("itemListElement"))
        text = node.get("text") or node.get("name") or ""
        return [_plain(text)] if _plain(text) else []
    return []


def _plain(value) -> str:
    if not isinstance(value, str):
        return ""
    text = re.sub(r"<br\s*/?>", "\n", value, flags=re.IGNORECASE)
    text = re.sub(r"<[^>]+>", "", text)
    return html.unescape(text).strip()
