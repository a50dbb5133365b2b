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
``<b>`` are not; ruby readings (``<rt>``), scripts and styles are no text.  Not read: ``itemref`` and RDFa's
``rel``/``rev``/``about`` (the recipe properties are written inline on real pages).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from html.parser import HTMLParser

from kitchen_planner.files import MAX_NESTING_DEPTH

#: Properties whose text keeps its lines (one a step, as the page shows them).
MULTILINE_PROPERTIES = frozenset({"recipeInstructions", "text", "description", "itemListElement", "step"})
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


class _Collector(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.items: list[tuple[int, dict]] = []
        self._tags: list[str] = []  # every open element, for end-tag matching
        self._tag_counts: dict[str, int] = {}
        self._frames: list[tuple[int, _Open]] = []  # (depth in _tags, frame)
        self._pieces: list[str] = []
        self._hidden = 0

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
        properties = tuple(dict.fromkeys(_current_name(_short_name(n)) for n in names.split() if _short_name(n)))
        item = None
        if "itemscope" in attributes or "typeof" in attributes:
            kinds = (attributes.get("itemtype", "") + " " + attributes.get("typeof", "")).split()
            item = {"@type": [_short_name(k) for k in kinds if _short_name(k)]}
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
        if item is not None:
            self.items.append((line, item))
        return _Open(tag, properties, item, fixed, len(self._pieces))

    def _close(self, depth: int) -> None:
        """Close the open element at ``depth`` and every element opened inside it."""
        while len(self._tags) > depth:
            tag = self._tags.pop()
            self._tag_counts[tag] -= 1
            if tag in HIDDEN_ELEMENTS:
                self._hidden -= 1
            if self._frames and self._frames[-1][0] == len(self._tags):
                _, frame = self._frames.pop()
                self._finish(frame, None)

    def _finish(self, frame: _Open, fixed: str | None) -> None:
        if not frame.properties:
            return
        if frame.item is not None:
            value: object = frame.item
        elif fixed is not None or frame.fixed_value is not None:
            value = _one_line(fixed if fixed is not None else frame.fixed_value)
        else:
            text = "".join(self._pieces[frame.text_start:])
            multiline = any(p in MULTILINE_PROPERTIES for p in frame.properties)
            value = visible_text(text) if multiline else _one_line(visible_text(text))
        owner = next((f.item for _, f in reversed(self._frames) if f.item is not None and f is not frame), None)
        if owner is None:
            return  # a property outside any item (RDFa on the page itself): nothing of a recipe
        for name in frame.properties:
            owner.setdefault(name, []).append(value)

    def _edge(self, tag: str) -> None:
        """The start or end of an element: a line break for a block, a soft break for a neighbour element."""
        if tag in BLOCK_ELEMENTS:
            self._pieces.append(LINE_BREAK)
        elif tag not in PHRASING_ELEMENTS and tag not in HIDDEN_ELEMENTS:
            self._pieces.append(SOFT_BREAK)


def _short_name(name: str) -> str:
    """A type or property name without its vocabulary (https://schema.org/Recipe, schema:Recipe -> Recipe)."""
    return re.split(r"[/#:]", name.strip())[-1]


#: schema.org properties superseded by another (https://schema.org/ingredients: "superseded by recipeIngredient"):
#: a page that writes both on one element (itemprop="ingredients recipeIngredient") gives the value once.
SUPERSEDED_PROPERTIES = {"ingredients": "recipeIngredient"}


def _current_name(name: str) -> str:
    return SUPERSEDED_PROPERTIES.get(name, name)


_SPACES = re.compile(r"[ \t\r\n\f\v\u00a0]+")


def visible_text(text: str) -> str:
    """Collapse source white space as a browser does; line breaks where the page ends a line."""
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


def _one_line(text: str) -> str:
    return " ".join(line.strip() for line in text.splitlines() if line.strip())


def _as_json_ld(item: dict) -> dict:
    """Single values as values, several as lists, nested items likewise (the JSON-LD shapes)."""
    shaped: dict = {}
    for key, value in item.items():
        if key == "@type":
            shaped[key] = value
            continue
        values = [_as_json_ld(v) if isinstance(v, dict) else v for v in value]
        shaped[key] = values[0] if len(values) == 1 else values
    return shaped


def schema_items(page: str) -> list[tuple[int, dict]]:
    """(line, item) of every microdata or RDFa item of the page, outer items before the items inside them.

    Raises :class:`ItemNestingError` when items or property elements nest over :data:`MAX_ITEM_DEPTH` deep.
    """
    collector = _Collector()
    collector.feed(page)
    collector.close()
    return [(line, _as_json_ld(item)) for line, item in collector.items]
