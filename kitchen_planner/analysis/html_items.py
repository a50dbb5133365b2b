"""schema.org items written in an HTML page's attributes: microdata and RDFa Lite, as JSON-LD-shaped objects.

Microdata (HTML Living Standard, "Microdata"): an element with ``itemscope`` starts an item whose types are its
``itemtype`` IRIs; ``itemprop="a b"`` on a descendant adds its value to the nearest enclosing item under each
name.  RDFa Lite (W3C RDFa Lite 1.1): ``typeof`` starts an item, ``property`` names a value, ``vocab`` or a
``schema:`` prefix says whose terms they are.  A property's value is, in this order: the item its element starts,
its ``content`` attribute, the URL of a link or media element (``href``, ``src``, ``data``), ``datetime`` or
``value``, else the element's text.

An item becomes ``{"@type": [short type names], property: value or [values]}`` (https://schema.org/Recipe and
schema:Recipe are both ``Recipe``), so the JSON-LD reader's Recipe code reads it unchanged.  Text keeps the page's
line structure where it has one: a block element (``p``, ``li``, ``div``, ``h2`` ...) or ``<br>`` ends a line in
the values of :data:`MULTILINE_PROPERTIES` (instructions, a step's text, descriptions); every other value is one
line.  Source white space collapses as a browser shows it; neighbouring elements such as
``<span>玉ねぎ</span><span>1/2個</span>`` are kept apart by a space (name and amount), phrasing elements such as
``<b>`` are not; ruby readings (``<rt>``), scripts and styles are no text.  In those multi-line values a line
holding a metadata property (:data:`METADATA_PROPERTIES`: 「調理時間：<time itemprop="totalTime">…」) and only labels
is no line, nor a ``<figcaption>`` among other lines.  A text with no itemprop between an item's recipeIngredient
values (「【A】」, an h3) is kept before the next one as a :class:`~kitchen_planner.analysis.reader.ListHeading`.
RDFa 1.1 beyond Lite: ``rel`` makes the typed nodes inside its element values of its properties, and ``about``
(or ``resource`` on a typed element) names a subject whose properties may be written anywhere on the page.  Not
read: ``itemref`` and RDFa's ``rev``.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace
from html.parser import HTMLParser

from kitchen_planner.analysis.html_blocks import feed_page
from kitchen_planner.analysis.reader import ListHeading
from kitchen_planner.files import MAX_NESTING_DEPTH

#: Properties whose text keeps its lines (one a step, as the page shows them).
MULTILINE_PROPERTIES = frozenset({"recipeInstructions", "text", "description", "itemListElement", "step",
                                  "instructions"})  # data-vocabulary.org's name of recipeInstructions
#: Most items and property elements open inside each other (real pages nest about 5): the JSON-LD limit.
MAX_ITEM_DEPTH = MAX_NESTING_DEPTH

VOID_ELEMENTS = frozenset({"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source",
                           "track", "wbr", "param", "keygen"})
BLOCK_ELEMENTS = frozenset({"address", "article", "aside", "blockquote", "dd", "div", "dl", "dt", "fieldset",
                            "figcaption", "figure", "footer", "form", "h1", "h2", "h3", "h4", "h5", "h6", "header", "hr",
                            "li", "main", "nav", "ol", "p", "pre", "section", "table", "tbody", "thead", "tfoot", "tr",
                            "ul", "caption"})
#: Elements inside a word (<b>鶏</b>肉): no space at their edges.
PHRASING_ELEMENTS = frozenset({"b", "i", "em", "strong", "u", "s", "small", "big", "font", "mark", "ruby", "rb", "sub",
                               "sup", "abbr", "q", "code", "kbd", "var", "cite", "dfn", "time", "data", "bdi", "bdo",
                               "ins", "del", "nobr", "tt"})
#: Elements whose content is no text of the page.
HIDDEN_ELEMENTS = frozenset({"script", "style", "rt", "rp", "template", "noscript", "title"})
#: Elements whose end tag a page may omit: the start of a sibling of the same kind ends them (HTML's optional end
#: tags), looked for up to the element that holds the siblings (a <li> closes the open <li> of its own <ul>).
IMPLIED_ENDS = {"li": frozenset({"ul", "ol"}), "dt": frozenset({"dl"}), "dd": frozenset({"dl"}),
                "tr": frozenset({"table", "tbody", "thead", "tfoot"}), "td": frozenset({"tr"}),
                "th": frozenset({"tr"}), "option": frozenset({"select", "datalist"}), "p": BLOCK_ELEMENTS}
_IMPLIED_END_REACH = 16  # open elements looked through for the sibling (each start tag costs at most this)


def implied_end(open_tags: list[str], tag: str) -> int | None:
    """The depth of the open element that the start of ``tag`` ends by HTML's optional end tags, or None."""
    holders = IMPLIED_ENDS.get(tag)
    if holders is None:
        return None
    siblings = ("dt", "dd") if tag in ("dt", "dd") else ("td", "th") if tag in ("td", "th") else (tag,)
    for depth in range(len(open_tags) - 1, max(-1, len(open_tags) - 1 - _IMPLIED_END_REACH), -1):
        if open_tags[depth] in siblings:
            return depth
        if open_tags[depth] in holders:
            return None
    return None


_URL_ATTRIBUTE = {"a": "href", "area": "href", "link": "href", "img": "src", "audio": "src", "video": "src",
                  "source": "src", "embed": "src", "iframe": "src", "track": "src", "object": "data"}

LINE_BREAK, SOFT_BREAK = "\x01", "\x02"
#: Around the text of a metadata property (METADATA_PROPERTIES) and of a <figcaption>, in the collected text.
METADATA_START, METADATA_END, CAPTION_START, CAPTION_END = "\x03", "\x04", "\x05", "\x06"
_MARKED = re.compile("\x03[^\x04]*\x04|\x05[^\x06]*\x06")
_MARKS = re.compile("[\x03-\x06]")
#: A Recipe's properties that say something about the recipe, not a step of it: written inside an instructions
#: element (「調理時間：<time itemprop="totalTime">70分</time>」), the line that holds them is no step.
METADATA_PROPERTIES = frozenset({"totalTime", "cookTime", "prepTime", "performTime", "recipeYield", "yield",
                                 "nutrition", "calories", "author", "datePublished", "dateModified", "recipeCategory",
                                 "recipeCuisine", "keywords", "aggregateRating", "ratingValue", "review",
                                 "suitableForDiet", "estimatedCost", "image", "video", "thumbnailUrl"})
#: Elements whose text, with no itemprop of its own, may head a group of an item's properties (a list item
#: 「【A】」 or an h3 「仕上げ用」 among the recipeIngredient items): a :class:`~kitchen_planner.analysis.reader.ListHeading`.
HEADING_CANDIDATES = frozenset({"li", "dt", "dd", "p", "div", "span", "th", "td", "tr", "caption", "strong", "b",
                                "h2", "h3", "h4", "h5", "h6"})
_MAX_HEADING_PIECES = 64  # text pieces in an element beyond which it is a block of the page, not a heading
#: Properties whose values a page groups under headings with no itemprop.
GROUPED_PROPERTIES = frozenset({"recipeIngredient"})


class ItemNestingError(ValueError):
    """Items or property elements nested deeper than :data:`MAX_ITEM_DEPTH` (the line of the one too deep)."""

    def __init__(self, line: int) -> None:
        super().__init__(line)
        self.line = line


@dataclass(frozen=True)
class _Open:
    """An open element that matters: it starts an item, names properties, or both."""

    tag: str
    properties: tuple[str, ...]
    item: dict | None
    fixed_value: str | None  # content / href / src / datetime, when the element gives one
    text_start: int  # index into the collector's text pieces where this element's text begins
    chain: bool = False  # RDFa rel: the items started inside it are its properties' values, not its text
    marked: bool = False  # a metadata property's element: its text is between METADATA_START and METADATA_END


class _Collector(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.items: list[tuple[int, dict]] = []
        self._tags: list[str] = []  # every open element, for end-tag matching
        self._tag_counts: dict[str, int] = {}
        self._frames: list[tuple[int, _Open]] = []  # (depth in _tags, frame)
        self._pieces: list[str] = []
        self._hidden = 0
        self._subjects: dict[str, dict] = {}  # RDFa resource/about names -> their item
        self._listed: set[int] = set()  # id() of the items in self.items
        self._candidates: dict[int, tuple[int, int]] = {}  # depth -> (text start, values finished before it)
        self._finished = 0  # property values finished so far
        self._pending: dict[int, str] = {}  # id(item) -> the heading text last seen in it, for its next value

    # -- elements

    def handle_starttag(self, tag, attrs):
        ended = implied_end(self._tags, tag)
        if ended is not None:
            self._close(ended)
        attributes = {name.lower(): (value if value is not None else "") for name, value in attrs}
        self._edge(tag)
        if tag == "br":
            self._pieces.append(LINE_BREAK)
        frame = self._frame_for(tag, attributes)
        if tag in VOID_ELEMENTS:
            if frame is not None:
                self._finish(frame, frame.fixed_value or "")
            return
        self._tags.append(tag)
        self._tag_counts[tag] = self._tag_counts.get(tag, 0) + 1
        if tag in HIDDEN_ELEMENTS:
            self._hidden += 1
        if tag == "figcaption":
            self._pieces.append(CAPTION_START)
        if frame is None and tag in HEADING_CANDIDATES:
            self._candidates[len(self._tags) - 1] = (len(self._pieces), self._finished)
        if frame is not None and frame.item is None and any(p in METADATA_PROPERTIES for p in frame.properties):
            self._pieces.append(METADATA_START)  # its own value starts after the mark
            frame = replace(frame, text_start=len(self._pieces), marked=True)
        if frame is not None:
            if len(self._frames) >= MAX_ITEM_DEPTH:
                raise ItemNestingError(self.getpos()[0])
            self._frames.append((len(self._tags) - 1, frame))

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in VOID_ELEMENTS and self._tags and self._tags[-1] == tag:
            self._close(len(self._tags) - 1)

    def handle_endtag(self, tag):
        if tag in VOID_ELEMENTS:
            return
        if not self._tag_counts.get(tag):
            return  # an end tag with no open element: ignored, as browsers do
        depth = len(self._tags) - 1
        while self._tags[depth] != tag:
            depth -= 1
        self._close(depth)
        self._edge(tag)

    def handle_data(self, data):
        if not self._hidden:
            self._pieces.append(data)

    def close(self):
        super().close()
        if self._tags:
            self._close(0)

    # -- frames

    def _frame_for(self, tag: str, attributes: dict[str, str]) -> _Open | None:
        names = attributes.get("itemprop", "") + " " + attributes.get("property", "")
        properties = _property_names(names)
        chained = _property_names(attributes.get("rel", "")) if "rel" in attributes and tag not in ("a", "link") else ()
        item = None
        starts_item = "itemscope" in attributes or "typeof" in attributes
        if starts_item:
            kinds = (attributes.get("itemtype", "") + " " + attributes.get("typeof", "")).split()
            item = self._subject(attributes.get("about") or attributes.get("resource") or attributes.get("itemid"))
            item["@type"] = [*item["@type"], *(_short_name(k) for k in kinds if _short_name(k))]
            properties = tuple(dict.fromkeys((*properties, *chained)))  # rel with typeof: the new item is the value
            chained = ()
            if not properties and self._frames and self._frames[-1][1].chain:
                properties = self._frames[-1][1].properties  # a typed node inside a rel element: its value
        elif "about" in attributes:
            item = self._subject(attributes["about"])  # RDFa about: the properties inside are that subject's
        if chained:
            return _Open(tag, chained, None, None, len(self._pieces), chain=True)
        if not properties and item is None:
            return None
        fixed = None
        if "content" in attributes:
            fixed = attributes["content"]
        elif tag in _URL_ATTRIBUTE and _URL_ATTRIBUTE[tag] in attributes:
            fixed = attributes[_URL_ATTRIBUTE[tag]]
        elif tag in ("time", "data", "meter") and (attributes.get("datetime") or attributes.get("value")):
            fixed = attributes.get("datetime") or attributes.get("value")
        line = self.getpos()[0]
        if item is not None and starts_item and id(item) not in self._listed:
            self._listed.add(id(item))
            self.items.append((line, item))
        return _Open(tag, properties, item, fixed, len(self._pieces))

    def _subject(self, name: str | None) -> dict:
        """The item an RDFa resource / about name (or a microdata itemid) stands for: one item for one name."""
        if not name:
            return {"@type": []}
        return self._subjects.setdefault(name.strip(), {"@type": []})

    def _close(self, depth: int) -> None:
        """Close the open element at ``depth`` and every element opened inside it."""
        while len(self._tags) > depth:
            tag = self._tags.pop()
            self._tag_counts[tag] -= 1
            if tag in HIDDEN_ELEMENTS:
                self._hidden -= 1
            if tag == "figcaption":
                self._pieces.append(CAPTION_END)
            candidate = self._candidates.pop(len(self._tags), None)
            if candidate is not None:
                self._heading_seen(*candidate)
            if self._frames and self._frames[-1][0] == len(self._tags):
                _, frame = self._frames.pop()
                self._finish(frame, None)

    def _heading_seen(self, text_start: int, finished_before: int) -> None:
        """An element with no itemprop closed: its text is a possible heading of its item's next values when no
        property value was inside it and it is inside an item but in none of its properties."""
        if finished_before != self._finished or not self._frames:
            return
        innermost = self._frames[-1][1]
        if innermost.item is None or innermost.properties or len(self._pieces) - text_start > _MAX_HEADING_PIECES:
            return
        text = _one_line(visible_text("".join(self._pieces[text_start:])))
        if text and len(text) <= 40:
            self._pending[id(innermost.item)] = text

    def _finish(self, frame: _Open, fixed: str | None) -> None:
        if not frame.properties or frame.chain:
            return  # an RDFa rel element's values are the items inside it, which added themselves
        if frame.item is not None:
            value: object = frame.item
        elif fixed is not None or frame.fixed_value is not None:
            value = _one_line(fixed if fixed is not None else frame.fixed_value)
        else:
            text = "".join(self._pieces[frame.text_start:])
            multiline = any(p in MULTILINE_PROPERTIES for p in frame.properties)
            value = visible_text(text, item_lines=True) if multiline else _one_line(visible_text(text))
        if frame.marked:
            self._pieces.append(METADATA_END)
        owner = next((f.item for _, f in reversed(self._frames) if f.item is not None and f is not frame), None)
        if owner is None:
            return  # a property outside any item (RDFa on the page itself): nothing of a recipe
        self._finished += 1
        pending = self._pending.pop(id(owner), None)
        for name in frame.properties:
            if pending is not None and name in GROUPED_PROPERTIES:
                owner.setdefault(name, []).append(ListHeading(pending))
            owner.setdefault(name, []).append(value)

    def _edge(self, tag: str) -> None:
        """The start or end of an element: a line break for a block, a soft break for a neighbour element."""
        if tag in BLOCK_ELEMENTS:
            self._pieces.append(LINE_BREAK)
        elif tag not in PHRASING_ELEMENTS and tag not in HIDDEN_ELEMENTS:
            self._pieces.append(SOFT_BREAK)


def _property_names(names: str) -> tuple[str, ...]:
    """The property names of an itemprop / property / rel value, once each, without their vocabulary."""
    return tuple(dict.fromkeys(_current_name(_short_name(n)) for n in names.split() if _short_name(n)))


def _short_name(name: str) -> str:
    """A type or property name without its vocabulary (https://schema.org/Recipe, schema:Recipe -> Recipe)."""
    return re.split(r"[/#:]", name.strip())[-1]


#: schema.org properties superseded by another (https://schema.org/ingredients: "superseded by recipeIngredient"):
#: a page that writes both on one element (itemprop="ingredients recipeIngredient") gives the value once.
SUPERSEDED_PROPERTIES = {"ingredients": "recipeIngredient"}


def _current_name(name: str) -> str:
    return SUPERSEDED_PROPERTIES.get(name, name)


_SPACES = re.compile(r"[ \t\r\n\f\v\u00a0]+")


def visible_text(text: str, item_lines: bool = False) -> str:
    """Collapse source white space as a browser does; line breaks where the page ends a line.

    With ``item_lines`` (an item's multi-line property), a line that holds a metadata property's text and
    otherwise only labels (「調理時間：70分　分量：2人分」) is no line, nor is a figure's caption among other lines."""
    if item_lines and _MARKS.search(text):
        text = _without_marked_lines(text)
    elif _MARKS.search(text):
        text = _MARKS.sub("", text)
    lines = []
    for raw in text.split(LINE_BREAK):
        pieces = [_SPACES.sub(" ", piece) for piece in raw.split(SOFT_BREAK)]
        line = ""
        for piece in pieces:
            if line and piece and not line.endswith((" ", "\u3000")) and not piece.startswith((" ", "\u3000")):
                line += " "
            line += piece
        line = line.strip(" ")
        if line:
            lines.append(line)
    return "\n".join(lines)


def _without_marked_lines(text: str) -> str:
    """TEXT (collected pieces) without its metadata lines and, when it has other lines, its caption lines."""
    lines = text.split(LINE_BREAK)
    visible = [_SPACES.sub("", _MARKS.sub("", line.replace(SOFT_BREAK, ""))) for line in lines]
    rest = [_SPACES.sub(" ", _MARKED.sub(" ", line.replace(SOFT_BREAK, " "))).strip() for line in lines]
    captions = [bool(v) and CAPTION_START in line and not r for line, v, r in zip(lines, visible, rest)]
    others = any(v and not c for v, c in zip(visible, captions))
    kept = []
    for line, remainder, caption in zip(lines, rest, captions):
        if caption and others:
            continue  # a figure's caption among the property's lines: no text of it
        if METADATA_START in line and all(_is_label(word) for word in remainder.split()):
            continue  # 「調理時間：<time itemprop="totalTime">70分</time>」
        kept.append(_MARKS.sub("", line))
    return LINE_BREAK.join(kept)


_HIRAGANA = re.compile(r"[\u3041-\u309f]")


def _is_label(word: str) -> bool:
    """A word that labels a value (調理時間：, 分量, Yield:) rather than says something: it ends with a colon, or
    it is short, with no hiragana (no verb or particle) and no sentence end."""
    return word.endswith((":", "：")) or (len(word) <= 8 and not _HIRAGANA.search(word) and "。" not in word)


def _one_line(text: str) -> str:
    return " ".join(line.strip() for line in text.splitlines() if line.strip())


def _as_json_ld(item: dict, shaped_once: set[int] | None = None) -> dict:
    """Single values as values, several as lists, nested items likewise (the JSON-LD shapes).  An item that is a
    value in several places (one RDFa subject named again, or inside itself) is shaped in full once, elsewhere as its
    types only: the result is a tree no larger than the page's items."""
    shaped_once = set() if shaped_once is None else shaped_once
    if id(item) in shaped_once:
        return {"@type": item["@type"]}
    shaped_once.add(id(item))
    shaped: dict = {}
    for key, value in item.items():
        if key == "@type":
            shaped[key] = value
            continue
        values = [_as_json_ld(v, shaped_once) if isinstance(v, dict) else v for v in value]
        shaped[key] = values[0] if len(values) == 1 else values
    return shaped


def schema_items(page: str) -> list[tuple[int, dict]]:
    """(line, item) of every microdata or RDFa item of the page, outer items before the items inside them.

    Raises :class:`ItemNestingError` when items or property elements nest over :data:`MAX_ITEM_DEPTH` deep.
    """
    collector = _Collector()
    feed_page(collector, page)
    return [(line, _as_json_ld(item)) for line, item in collector.items]


#: Microformat class names and the schema.org Recipe properties they stand for: microformats2 h-recipe
#: (https://microformats.org/wiki/h-recipe) and the classic hRecipe (https://microformats.org/wiki/hrecipe).
MICROFORMAT_PROPERTIES = {"p-name": "name", "fn": "name", "p-ingredient": "recipeIngredient",
                          "ingredient": "recipeIngredient", "e-instructions": "recipeInstructions",
                          "instructions": "recipeInstructions", "p-summary": "description", "summary": "description"}
_MICROFORMAT_ROOTS = frozenset({"h-recipe", "hrecipe"})
_CLASS_ATTRIBUTE = re.compile(r"""(<[A-Za-z][A-Za-z0-9-]*\b[^<>]*?\sclass\s*=\s*)(["'])([^"'<>]*)\2""", re.IGNORECASE)


def microformats_as_microdata(page: str) -> str | None:
    """PAGE with its microformat recipe marked as the microdata it stands for (the root's element an itemscope
    Recipe, each property class an itemprop: MICROFORMAT_PROPERTIES), so that the microdata reader reads it;
    None when the page has no h-recipe / hrecipe root (tests/fixtures/pages14 microformats-*)."""
    if "recipe" not in page or not any(root in match.group(3).split() for match in _CLASS_ATTRIBUTE.finditer(page)
                                       for root in _MICROFORMAT_ROOTS):
        return None

    def marked(match: re.Match) -> str:
        classes = match.group(3).split()
        added = ""
        if _MICROFORMAT_ROOTS & set(classes):
            added += ' itemscope itemtype="https://schema.org/Recipe"'
        properties = [MICROFORMAT_PROPERTIES[name] for name in classes if name in MICROFORMAT_PROPERTIES]
        if properties:
            added += f' itemprop="{" ".join(dict.fromkeys(properties))}"'
        return match.group(0) + added

    return _CLASS_ATTRIBUTE.sub(marked, page)
