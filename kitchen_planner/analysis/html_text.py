"""An HTML page's visible text as lines, for a page with no structured data (the reader's last resort).

Each block element (``p``, ``li``, ``tr``, ``h2``, ``div`` ...) and ``<br>`` ends a line, as a browser shows the
page, except that a ``<dt>`` term and its ``<dd>`` share one (an ingredient and its amount); the cells of a table row and neighbouring elements on a line are kept apart by a space (``<td>玉ねぎ</td>
<td>1/2個</td>`` is ``玉ねぎ 1/2個``).  Scripts, styles, ruby readings and the page's furniture (``nav``,
``header``, ``footer``, ``aside``, ``form``, buttons) are no text of the recipe.  The recipe's name is the first
``<h1>``, else the ``<title>`` up to its site name (「肉じゃが｜サイト」).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from html.parser import HTMLParser

from kitchen_planner.analysis.html_blocks import feed_page
from kitchen_planner.analysis.html_items import (BLOCK_ELEMENTS, HIDDEN_ELEMENTS, PHRASING_ELEMENTS, SOFT_BREAK,
                                                 VOID_ELEMENTS, implied_end, visible_text)

#: Elements around a page's recipe rather than in it: their text is skipped.
FURNITURE = frozenset({"nav", "header", "footer", "aside", "form", "button", "select", "iframe", "svg", "noscript",
                       "template", "script", "style"})
_HEADINGS = {f"h{level}": level for level in range(1, 7)}
#: A description list's term and its description share a line (<dt>豆腐</dt><dd>1丁</dd>: 豆腐 1丁): a line starts
#: at each term, not at its end or at the description.
_TERM_PAIR = frozenset({"dt", "dd"})


@dataclass(frozen=True)
class VisibleLine:
    """One line of the page as shown: its text, the page line it starts on, and its heading level (0: none)."""

    text: str
    line: int
    heading: int


class _Lines(HTMLParser):
    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.lines: list[VisibleLine] = []
        self.first_h1 = ""
        self.title = ""
        self._pieces: list[str] = []
        self._piece_line = 0
        self._open: list[str] = []
        self._open_counts: dict[str, int] = {}
        self._line_started = False
        self._skipped = 0
        self._hidden = 0
        self._heading = 0
        self._in_title = False
        self._title_pieces: list[str] = []

    def handle_starttag(self, tag, attrs):
        ended = implied_end(self._open, tag)
        if ended is not None:
            self.handle_endtag(self._open[ended])
        if tag == "br" or tag == "hr":
            self._break()
            return
        if tag in VOID_ELEMENTS:
            if tag == "img" and self._heading and not (self._skipped or self._hidden):
                self._image_heading(attrs)
            self._soft(tag)
            return
        if len(self._open) > 4096:
            return  # a page of unclosed elements: deeper ones are text of their parent
        self._open.append(tag)
        self._open_counts[tag] = self._open_counts.get(tag, 0) + 1
        if tag in FURNITURE:
            self._skipped += 1
        if tag in HIDDEN_ELEMENTS:
            self._hidden += 1
        if tag == "title":
            self._in_title = True
        if tag in BLOCK_ELEMENTS and tag != "dd":
            self._break()
            if tag in _HEADINGS and not self._heading:
                self._heading = _HEADINGS[tag]
        else:
            self._soft(tag)

    def handle_endtag(self, tag):
        if not self._open_counts.get(tag):
            return  # an end tag with no open element: ignored, as browsers do
        while self._open:
            open_tag = self._open.pop()
            self._open_counts[open_tag] -= 1
            if open_tag in FURNITURE:
                self._skipped -= 1
            if open_tag in HIDDEN_ELEMENTS:
                self._hidden -= 1
            if open_tag == "title":
                self._in_title = False
            if open_tag in BLOCK_ELEMENTS and open_tag not in _TERM_PAIR:
                self._break()
                if open_tag in _HEADINGS:
                    self._heading = 0
            else:
                self._soft(open_tag)
            if open_tag == tag:
                break

    def handle_data(self, data):
        if self._in_title:
            self._title_pieces.append(data)
        if self._skipped or self._hidden:
            return
        if not self._line_started and data.strip():
            self._piece_line = self.getpos()[0] + data[:len(data) - len(data.lstrip())].count("\n")
            self._line_started = True
        self._pieces.append(data)

    def _image_heading(self, attrs) -> None:
        """A heading drawn as an image: its alt text is the heading's text (<h2><img alt="材料"></h2>;
        tests/fixtures/pages14 visible-image-headings)."""
        alt = next((value for name, value in attrs if name == "alt" and value), "")
        if alt.strip():
            if not self._line_started:
                self._piece_line = self.getpos()[0]
                self._line_started = True
            self._pieces.append(alt)

    def close(self):
        super().close()
        self._break()
        self.title = visible_text("".join(self._title_pieces))

    def _soft(self, tag: str) -> None:
        if tag not in PHRASING_ELEMENTS and not self._skipped:
            self._pieces.append(SOFT_BREAK)

    def _break(self) -> None:
        text = visible_text("".join(self._pieces))
        self._pieces = []
        self._line_started = False
        if not text:
            return
        self.lines.append(VisibleLine(text, self._piece_line, self._heading))
        if self._heading == 1 and not self.first_h1:
            self.first_h1 = text


_SITE_SEPARATOR = re.compile(r"\s*(?:[｜|]|\s[-–—]\s).*$")


def visible_lines(page: str) -> tuple[str, list[VisibleLine]]:
    """(recipe name, lines) of the page's visible text, in reading order."""
    parser = _Lines()
    feed_page(parser, page)
    name = parser.first_h1 or _SITE_SEPARATOR.sub("", parser.title).strip() or parser.title
    return name, parser.lines

