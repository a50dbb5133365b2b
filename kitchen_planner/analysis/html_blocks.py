"""The ``application/ld+json`` blocks of an HTML page, for the HTML recipe reader.

A module of its own so that :mod:`html.parser` is imported for HTML input only, not for every recipe.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

#: A marked section other than CDATA (``<![if !IE]>``, ``<![DOCTYPE``): browsers read it as a bogus comment, while
#: Python's parser stops with an AssertionError on it.
_MARKED_SECTION = re.compile(r"<!\[(?!CDATA\[)")


class _ScriptExtractor(HTMLParser):
    """(first line, media type, text) of each ``<script>`` of a page whose type is one of KINDS ("" for a script
    with no type)."""

    def __init__(self, kinds: frozenset[str]) -> None:
        super().__init__(convert_charrefs=True)
        self.kinds = kinds
        self.blocks: list[tuple[int, str, str]] = []
        self._kind: str | None = None
        self._line = 0
        self._buffer: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            kind = _media_type(next((v for k, v in attrs if k == "type"), None))
            if kind in self.kinds:
                self._kind = kind
                self._line = self.getpos()[0]
                self._buffer = []

    def handle_endtag(self, tag):
        if tag == "script" and self._kind is not None:
            self.blocks.append((self._line, self._kind, "".join(self._buffer)))
            self._kind = None

    def handle_data(self, data):
        if self._kind is not None:
            self._buffer.append(data)


def _media_type(value: str | None) -> str:
    """A type attribute's media type without its parameters (``application/ld+json; charset=utf-8``)."""
    return (value or "").split(";")[0].strip().lower()


def feed_page(parser: HTMLParser, page: str) -> None:
    """Give PAGE to PARSER whole and close it, with each non-CDATA marked section read as browsers read it
    (a bogus comment ``<!…>``), the page's lines unchanged."""
    parser.feed(_MARKED_SECTION.sub("<!", page) if "<![" in page else page)
    parser.close()


def ld_json_blocks(text: str) -> list[tuple[int, str]]:
    """(first line, text) of every ``<script type="application/ld+json">`` block of the page, in order."""
    extractor = _ScriptExtractor(frozenset({"application/ld+json"}))
    feed_page(extractor, text)
    return [(line, block) for line, _, block in extractor.blocks]


#: The types a script of code has (HTML: no type, or a JavaScript MIME type).
_SCRIPT_TYPES = frozenset({"", "text/javascript", "application/javascript", "module"})
#: A script that only assigns one object literal to a name (a server-rendered app's state:
#: ``window.__INITIAL_STATE__ = {...};``), the literal its group 1.
_STATE_ASSIGNMENT = re.compile(r"^\s*(?:(?:var|let|const)\s+)?[A-Za-z_$][\w$]*(?:\.[A-Za-z_$][\w$]*|\[\s*[\"'][^\"']+[\"']\s*\])*"
                               r"\s*=\s*(\{.*\})\s*;?\s*$", re.DOTALL)


#: Script types that hold JSON data: JSON itself (a Next.js page's __NEXT_DATA__), and JSON-LD's media type
#: mistyped with its halves swapped or under text/ (tests/fixtures/pages14 ld-script-type-mistyped).
_DATA_TYPES = frozenset({"application/json", "application/json+ld", "text/ld+json", "text/json"})


def data_blocks(text: str) -> list[tuple[int, str]]:
    """(first line, JSON text) of the page's data scripts, in order: scripts of a JSON type (_DATA_TYPES: a
    Next.js page's ``__NEXT_DATA__``, a CMS's embedded data) and scripts of code that only assign one object
    literal to a name (an app's state blob), the literal's text padded so its lines stay those of the page."""
    extractor = _ScriptExtractor(_DATA_TYPES | _SCRIPT_TYPES)
    feed_page(extractor, text)
    blocks = []
    for line, kind, block in extractor.blocks:
        if kind in _DATA_TYPES:
            blocks.append((line, block))
            continue
        assigned = _STATE_ASSIGNMENT.match(block)
        if assigned:
            blocks.append((line, "\n" * block.count("\n", 0, assigned.start(1)) + assigned.group(1)))
    return blocks
