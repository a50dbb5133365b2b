"""The ``application/ld+json`` blocks of an HTML page, for the HTML recipe reader.

A module of its own so that :mod:`html.parser` is imported for HTML input only, not for every recipe.
"""

from __future__ import annotations

import re
from html.parser import HTMLParser

#: A marked section other than CDATA (``<![if !IE]>``, ``<![DOCTYPE``): browsers read it as a bogus comment, while
#: Python's parser stops with an AssertionError on it.
_MARKED_SECTION = re.compile(r"<!\[(?!CDATA\[)")


class _LdJsonExtractor(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.blocks: list[tuple[int, str]] = []
        self._inside = False
        self._line = 0
        self._buffer: list[str] = []

    def handle_starttag(self, tag, attrs):
        if tag == "script" and any(k == "type" and _media_type(v) == "application/ld+json" for k, v in attrs):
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
    extractor = _LdJsonExtractor()
    feed_page(extractor, text)
    return extractor.blocks
