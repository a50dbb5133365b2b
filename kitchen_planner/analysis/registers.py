"""Registers of writing folded to the standard plain form: dialect endings and particles, humble auxiliaries,
obligations; chatbot markdown emphasis; emphatic doubled sound words (もっちもち).

spec/motion-codes.md section 1 matches a word on its dictionary form, so 入れる, 入れます and 入れてください are one
instruction.  Bloggers write the same instruction in dialect (入れるとよ, 水ば入れて, 混ぜたらええねん), temple
columns in humble speech (加熱いたします, 〜でございます), handouts as an obligation (入れなければならない), and
pasted chatbot answers in markdown (**強火**で): each is written here in the standard form, by the rows
of vocab/variants/registers.tsv (written form, standard form, context, example, source).  A row applies only
where its context holds on UniDic's tokens of the step (a sentence-final particle after a verb, a particle after
a noun, ...), so the same letters elsewhere stay (すれば, 丸ごと, 混ぜるごとに).

:func:`fold_decoration`, :func:`fold_emphatic_doubling` and :func:`fold_registers` are folds of
:func:`kitchen_planner.analysis.variants.normalise_step`.
"""

from __future__ import annotations

import functools
import re
from dataclasses import dataclass

from kitchen_planner.analysis.morphology import tokenize
from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT
from kitchen_planner.vocab_tables import read_table

REGISTER_TABLE = REPOSITORY_ROOT / "vocab" / "variants" / "registers.tsv"
CONTEXTS = ("final", "particle", "humble", "honorific", "predicate", "anywhere", "after-verb", "obligation",
            "te-contraction")
_COLUMNS = ("written", "standard", "context", "register", "example", "source")

#: What may follow a sentence-final particle: the sentence's end mark, a line break, a closing bracket, an emoji,
#: the end.  Not a space: children's recipes put one between phrases (やくと ふたを する).
_SENTENCE_END = "(?=[\\r\\n。．.！!？?♪☆★〜~ー…）)」』]|$|[\U0001F300-\U0001FAFF\u2600-\u27BF])"
#: After a one-kana final particle (と, で, や), which is also a standard particle that a line may break after
#: (これくらいになると⏎): a mark that ends the sentence.
_MARKED_END = "(?=[。．.！!？?♪☆★〜~ー…]|[\U0001F300-\U0001FAFF\u2600-\u27BF])"
#: After a dialect predicate that ends its sentence: at most two final particles, then the end.
_ENDS_SENTENCE = re.compile("[よでねなわぞや]{0,2}" + _SENTENCE_END)
_PREDICATES = ("動詞", "助動詞", "形容詞", "形状詞")
_NEGATIVES = ("ない", "ず", "ぬ", "ん")
_BEFORE_PARTICLE = ("名詞", "代名詞")
_CLOSING_BRACKETS = "】」』）)]"
#: Where ば is never を (a shortcut before tokenising): a conditional after なら (なら ば), 半ば.  The tokens decide
#: the rest (入れれば, 焼けば: ば after a verb; しいたけば, たれば, みそば: after a noun; そば: one word).
_NOT_BEFORE_PARTICLE_BA = set("ら半")
_E_ROW = set("えけげせぜてでねへべぺめれエケゲセゼテデネヘベペメレ")


@dataclass(frozen=True)
class RegisterRow:
    written: str
    standard: str
    context: str
    register: str
    example: str
    source: str
    line: int


@functools.lru_cache(maxsize=1)
def register_rows() -> tuple[RegisterRow, ...]:
    """The rows of vocab/variants/registers.tsv, longest written form first (E226 names a bad row's file and line;
    E202 a malformed table, kitchen_planner/vocab_tables.py)."""
    rows = []
    for table_row in read_table(REGISTER_TABLE, _COLUMNS).rows:
        number = table_row.line
        row = RegisterRow(*table_row.cells, line=number)
        if row.context not in CONTEXTS:
            raise VocabularyError(f"context {row.context!r} is none of {', '.join(CONTEXTS)}",
                                  path=str(REGISTER_TABLE), line=number, code="E226")
        if not row.written or row.written not in row.example or not row.source:
            raise VocabularyError(f"the example must contain {row.written!r} and a source must be given",
                                  path=str(REGISTER_TABLE), line=number, code="E226")
        rows.append(row)
    return tuple(sorted(rows, key=lambda row: len(row.written), reverse=True))


@functools.lru_cache(maxsize=1)
def _patterns() -> tuple[re.Pattern, dict[str, tuple[RegisterRow, ...]]]:
    """One regular expression finding every written form where its context may hold, and the rows by form."""
    by_form: dict[str, list[RegisterRow]] = {}
    alternatives = []
    for row in register_rows():  # longest first, so that ばい is tried before ば
        by_form.setdefault(row.written, []).append(row)
        end = "" if row.context != "final" else _MARKED_END if len(row.written) == 1 else _SENTENCE_END
        alternatives.append(re.escape(row.written) + end)
    parts = list(dict.fromkeys(alternatives))
    return re.compile("|".join(parts)), {form: tuple(rows) for form, rows in by_form.items()}


#: Markdown emphasis around part of a line (**強火**で, __3分__): the marks go, the words stay.  A line that is bold
#: as a whole is a heading, and a bold label before a colon (**ポイント**：) is a title: both keep their marks (the
#: exclusion rules and the heading split read them).
_INLINE_EMPHASIS = re.compile(r"(\*\*|__)(?=\S)([^\n*_]+?)(?<=\S)\1(?![:：])")
_LETTERS = "\u3040-\u30ff\u3400-\u9fff\uff21-\uff3a\uff41-\uff5aA-Za-z"
_WHOLE_LINE_EMPHASIS = re.compile(rf"^[^{_LETTERS}]*(\*\*|__)[^\n]*\1[^{_LETTERS}]*$")


def fold_decoration(text: str) -> str:
    """A step's pasted chatbot decoration written plainly: inline markdown emphasis dropped (a line bold as a
    whole, a heading, is kept).  (Emoji after a sentence's end mark go with that sentence: textnorm.split_sentences;
    a dingbat number ❶ before a step's text is an enumerator: pipeline._ENUMERATOR.)"""
    if "**" in text or "__" in text:
        text = "\n".join(line if _WHOLE_LINE_EMPHASIS.match(line) else _INLINE_EMPHASIS.sub(r"\2", line)
                         for line in text.split("\n"))
    return text


_KANA = "[\u3041-\u3096\u30a1-\u30faー]"
_SMALL = "[ぁぃぅぇぉゃゅょゎァィゥェォャュョヮ]"
#: A doubled sound word said with emphasis, a っ inside it (ふわっふわ for ふわふわ, もっちもち for もちもち, カリッカリ).
_MORA = rf"(?:(?!{_SMALL}|[っッー]){_KANA}{_SMALL}?)"
_EMPHATIC_DOUBLING = re.compile(rf"({_MORA}{_MORA})[っッ]\1|({_MORA})[っッ]({_MORA})\2\3")


def fold_emphatic_doubling(text: str) -> str:
    """Doubled sound words said with emphasis written plainly: ふわっふわ → ふわふわ, もっちもち → もちもち (UniDic
    reads もっち|もち as もち, rice cake, a food; the plain doubling is one adverb)."""
    if "っ" not in text and "ッ" not in text:
        return text
    return _EMPHATIC_DOUBLING.sub(lambda m: m.group(1) * 2 if m.group(1) else (m.group(2) + m.group(3)) * 2, text)


def fold_registers(text: str) -> str:
    """A step's dialect endings and particles, humble auxiliaries and obligations written in the standard form
    (vocab/variants/registers.tsv)."""
    pattern, rows_of = _patterns()
    if not pattern.search(text):
        return text
    position = 0
    tokens = None
    while True:
        match = pattern.search(text, position)
        if match is None:
            return text
        start, end = match.span()
        if match.group() == "ば" and start and text[start - 1] in _NOT_BEFORE_PARTICLE_BA:
            position = end
            continue
        tokens = tokens or tokenize(text)
        replaced = None
        # The rows of the form found, then of the shorter forms written at the same place (いたします: the honorific
        # お切りいたします, else the humble 加熱いたし|ます).
        for form in [match.group()] + [form for form in rows_of if len(form) < len(match.group())
                                       and text.startswith(form, start)]:
            for row in rows_of[form]:
                if row.context == "final" and not re.match(_MARKED_END if len(form) == 1 else _SENTENCE_END,
                                                            text[start + len(form):]):
                    continue
                replaced = _apply(row, text, start, start + len(form), tokens)
                if replaced is not None:
                    break
            if replaced is not None:
                break
        if replaced is None:
            position = end
            continue
        text, position = replaced
        tokens = None


def _apply(row: RegisterRow, text: str, start: int, end: int, tokens) -> tuple[str, int] | None:
    """(the text with ``row`` applied at ``start``:``end``, where to search on) when its context holds, else None."""
    context = row.context
    before = next((token for token in reversed(tokens) if token.end <= start), None)
    if context in ("final", "te-contraction"):
        # The text before the ending, read on its own: UniDic may read the ending into a longer word with the one
        # before it (ふっとくと as ふっ|篤と), which the text before it alone does not.
        line_start = max(text.rfind(mark, 0, start) for mark in "。！？!?\n") + 1
        last = tokenize(text[line_start:start])[-1:] if start > line_start else ()
        if not last:
            return None
        last = last[0]
        if context == "te-contraction":
            if last.pos1 != "動詞" or not last.conj_form.startswith("連用形-撥音便"):
                return None
            return text[:start] + row.standard + text[end:], start + len(row.standard)
        if last.pos1 not in _PREDICATES or last.lemma in _NEGATIVES or \
                not last.conj_form.startswith(("終止形", "連体形")):
            return None  # not after a negation: 蒸さないと。 is "it must be steamed", 蒸さない。 the opposite
        return text[:start] + row.standard + text[end:], start + len(row.standard)
    if context == "obligation":
        # The verb as UniDic reads it before the plain negative ない, which every obligation is built on (置かなあかん
        # is misread 分置|か|なあ|かん; 置かない reads 置か|ない).
        if not any(token.end == end for token in tokens):
            return None  # the obligation runs into a word (物足りないかんじ: 感じ)
        line_start = max(text.rfind(mark, 0, start) for mark in "。！？!?\n") + 1
        negative = tokenize(text[line_start:start] + "ない")
        verb = negative[-2] if len(negative) >= 2 and negative[-1].surface == "ない" else None
        dictionary_form = _dictionary_form(verb) if verb is not None and verb.end == start - line_start else None
        if dictionary_form is None:
            return None
        verb_start = line_start + verb.start
        return text[:verb_start] + dictionary_form + text[end:], verb_start + len(dictionary_form)
    if context == "predicate" and not _ENDS_SENTENCE.match(text, end):
        return None  # (はいかんする: 移管する written in kana)
    if context == "honorific":
        return _without_honorific_o(row, text, start, end)
    first = next((token for token in tokens if token.start == start), None)
    if context == "particle":
        if end >= len(text) or text[end] in "。．.！!？?":
            return None
        plain = first is not None and before is not None and before.end == start and first.end == end and \
            first.pos1 in ("助詞", "接尾辞") and \
            (before.pos1 in _BEFORE_PARTICLE or before.surface[-1:] in _CLOSING_BRACKETS)
        # Else UniDic read the dialect particle into the next word (落とし蓋|ばし as 箸), into the noun before it
        # (み|そば) or that noun as a verb (だしば as 出し|ば); a real conditional ば follows a verb's 仮定形, which ends
        # in an e-row kana (あれば, 入れれば).  _reads_as_particle then checks the text with を.
        covering = next((token for token in tokens if token.start < start < token.end), None)
        misread = (first is None or first.surface == row.written or first.pos1 != "助詞") and \
            (before is None or before.pos1 != "動詞" or before.surface[-1:] not in _E_ROW) and \
            (covering is None or covering.pos1 == "名詞" and covering.end == end)  # み|そば: ば ends the noun read;
        # not 香ばしい, 飛ばす, さいばし (菜箸), where ば is inside the word
        if not plain and not (misread and _reads_as_particle(row, text, start, end)):
            return None
    elif first is None or not any(token.end == end for token in tokens):
        return None  # inside a longer word
    elif context == "humble":
        if first.pos1 != "動詞" or first.lemma != "致す" or before is None or \
                not (before.pos1 == "名詞" or before.surface == "を"):
            return None
    elif context == "after-verb":
        if before is None or before.end != start or before.pos1 != "動詞" or \
                not before.conj_form.startswith(("終止形", "連体形")) or text[end:end + 1] == "に":
            return None
    return text[:start] + row.standard + text[end:], start + len(row.standard)


def _without_honorific_o(row: RegisterRow, text: str, start: int, end: int) -> tuple[str, int] | None:
    """お + a verb's 連用形 + the humble auxiliary (お切りいたします, 火におかけいたし、) written as the verb's polite or
    連用形 (切ります, 火にかけ、): the お glued to the verb hides it from the phrase it begins (火にかける).  Checked
    on UniDic's reading of the verb with ます after it; お湯, お皿 (nouns) are never followed by the auxiliary."""
    if not row.standard and text[end:end + 1] not in ("、", "，", ","):
        return None  # (a te-form after いたし would need the verb's own te-form)
    line_start = max(text.rfind(mark, 0, start) for mark in "。！？!?\n") + 1
    opening = text.rfind("お", line_start, start)
    if opening < 0 or not 1 <= start - opening - 1 <= 6:
        return None
    stem = text[opening + 1:start]
    tokens = tokenize(stem + "ます")
    if len(tokens) != 2 or tokens[1].surface != "ます" or tokens[0].pos1 != "動詞" or tokens[0].end != len(stem):
        return None  # the stem is one verb (切り, かけ, 漬け込み): not おいしく
    written = stem + row.standard
    return text[:opening] + written + text[end:], opening + len(written)


def _reads_as_particle(row: RegisterRow, text: str, start: int, end: int) -> bool:
    """Whether the text with ``row``'s standard particle written at ``start`` reads it as a particle after a noun
    and before a verb that goes on as a verb does: UniDic may read the dialect particle into the next word
    (落とし蓋ばし as 箸), into the noun before it (みそば as み|そば) or that noun as another word (たれば as the
    auxiliary たり), and the standard one then shows it (落とし蓋をして, みそを溶き入れる, たれを作る)."""
    candidate = text[:start] + row.standard + text[end:]
    offset = max(0, start - 20)
    tokens = tokenize(candidate[offset:start + 20])
    at = {token.start + offset: token for token in tokens}
    particle = at.get(start)
    following = at.get(start + len(row.standard))
    noun = next((token for token in tokens if token.end + offset == start), None)
    if particle is None or particle.pos1 != "助詞" or following is None or following.pos1 != "動詞" or \
            noun is None or not (noun.pos1 == "名詞" or noun.surface[-1:] in _CLOSING_BRACKETS):
        return False
    # the verb goes on as a verb does (落とし蓋をし|て, をし|、, を取っ|とく): さいばしで (菜箸) is not さいをし|で,
    # ぶたばらにく (豚ばら肉) not ぶたをら|にく
    after = at.get(following.end)
    return not following.conj_form.startswith(("連用形", "未然形")) or after is None or after.pos1 == "助動詞" or \
        after.pos2 in ("接続助詞", "読点", "句点")


_GODAN_U = dict(zip("かがさたなばまらわ", "くぐすつぬぶむるう"))


def _dictionary_form(token) -> str | None:
    """The dictionary form of a verb or auxiliary written in its 未然形 before ない (切ら → 切る, 混ぜ → 混ぜる,
    加熱し's し → する, 休ませ's せ → せる), from its surface and conjugation type; None for any other token.
    UniDic tags an ichidan stem before ない 連用形 as often as 未然形; both are the stem."""
    surface, conj = token.surface, token.conj_type
    if token.pos1 not in ("動詞", "助動詞") or not token.conj_form.startswith(("未然形", "連用形")):
        return None
    if conj.startswith("サ行変格") and surface[-1:] in "しせさ":
        return surface[:-1] + "する"
    if conj.startswith("カ行変格") and surface.endswith("こ"):
        return surface[:-1] + "くる"
    if conj.startswith(("上一段", "下一段")):
        return surface + "る"
    if conj.startswith("五段") and token.conj_form.startswith("未然形") and surface[-1:] in _GODAN_U:
        return surface[:-1] + _GODAN_U[surface[-1]]
    return None
