"""Write a meaning-preserving variant of a recipe corpus, for metamorphic testing of the analysis.

spec/motion-codes.md section 1: a word is matched on its dictionary form (入れ/入れて/入れます are one word),
the script variants 玉ねぎ/たまねぎ/タマネギ/玉葱 are one word, and quantities in a step are not codes.  So a
corpus rewritten in another script, numeral system or politeness level should give the same tasks; this tool
writes such a copy with the same gold, and the evaluation of the copy against the original's score measures
how robust the analysis is.

Only step texts are rewritten (the ingredient list keeps its quantities and names).  The gold is copied; where
a gold code's word appears rewritten in the text (たまねぎ for 玉ねぎ, 十五分 for 15分), the rewritten form is
added as a ``|`` alternative, since a code's surface is the text as written.  Every choice is a function of
the seed and the text it rewrites, so a run is reproducible.

Transformations (``--transform``, one per run):

* ``hiragana``: words with kanji written in hiragana by their UniDic reading (玉ねぎ→たまねぎ, 炒める→いためる,
  鍋→なべ; フライパン stays); counters after a number (15分) keep their kanji.
* ``wakachi``: ``hiragana`` with a space between phrases (なべに あぶらを いれて), as children's recipes write.
* ``furigana``: a noun with kanji followed by its reading in brackets (包丁（ほうちょう）).
* ``kanji-numerals``: step numbers in kanji, positional (三〇〇) or with 十/百 (三百) by the seed; g and ml as
  グラム and ミリリットル.
* ``fullwidth``: step digits full-width (２分, 大さじ１).
* ``plain`` / ``polite`` / ``request``: sentence-final verbs in dictionary form (入れる), polite form (入れます)
  or as a request (入れてください).
* ``old-spelling``: 〜ておく as 〜て置く and kanji in their pre-1946 forms (燒く for 焼く) where UniDic reads the
  old form as the same lemma.
* ``line-breaks``: a sentence broken across lines after a 、.
* ``kansai``: a 関西弁 blogger's endings: sentence-final verbs as 〜といてな / 〜するで / 〜したらええねん /
  〜せなあかん (by the seed), ワ行 te-forms as 使うて, similes 〜ように kept.
* ``hakata``: a 博多弁 blogger's: を after a noun as ば, sentence-final verbs as 〜するとよ / 〜するばい / 〜しとくと /
  〜するったい, similes 〜するように as 〜するごと.
* ``humble``: a temple column's register: 〜します of a verbal noun as 〜いたします, other sentence-final verbs
  as 〜てまいります or お〜いたします, です as でございます.
* ``markdown``: a chatbot's decoration pasted inside a step: the first noun before a particle of each sentence
  in **bold**, an emoji after each sentence's end.
* ``obligation``: sentence-final verbs as an obligation (〜なければなりません / 〜ないといけません).
* ``drawn-out``: kana adverbs closed by っと drawn out as bloggers write them (さっと → さ〜っと, ぎゅっと → ぎゅーっと).
* ``emphatic``: doubled sound words said with emphasis (ふわふわ → ふわっふわ, もちもち → もっちもち).

Usage: python3 tools/perturb_corpus.py OUT CORPUS... --transform NAME [--seed N]  (``none`` copies as is)
"""

from __future__ import annotations

import argparse
import hashlib
import json
import re
import shutil
import sys
from pathlib import Path

import fugashi
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from kitchen_planner.analysis.reader import read_recipe  # noqa: E402
from kitchen_planner.analysis.textnorm import katakana_to_hiragana  # noqa: E402
from kitchen_planner.vocab_tables import read_table  # noqa: E402

TRANSFORMS = ("hiragana", "wakachi", "furigana", "kanji-numerals", "fullwidth", "plain", "polite", "request",
              "old-spelling", "line-breaks", "kansai", "hakata", "humble", "markdown", "obligation", "drawn-out",
              "emphatic")

_TAGGER = fugashi.Tagger()
_KANJI = re.compile("[\u3400-\u4dbf\u4e00-\u9fff\u3005]")
_OLD_FORMS_FILE = ROOT / "vocab" / "variants" / "old_kanji.tsv"


def _choice(seed: int, text: str, options: int) -> int:
    """A deterministic choice among ``options`` for ``text`` under ``seed``."""
    digest = hashlib.sha256(f"{seed}:{text}".encode()).digest()
    return digest[0] % options


class _Token:
    """The fields of one fugashi node this tool needs (nodes go stale after the next parse)."""

    def __init__(self, node):
        feature = node.feature
        self.surface = node.surface
        self.pos1 = feature.pos1 or ""
        self.pos2 = feature.pos2 or ""
        self.ctype = feature.cType or ""
        self.cform = feature.cForm or ""
        self.lemma = feature.lemma or ""
        self.base = getattr(feature, "orthBase", None) or ""
        self.kana = getattr(feature, "kana", None) or ""
        self.space = node.white_space


def _tokens(text: str) -> list[_Token]:
    return [_Token(node) for node in _TAGGER(text)]


def _join(tokens: list[_Token], surfaces: list[str]) -> str:
    return "".join(token.space + surface for token, surface in zip(tokens, surfaces))


# --------------------------------------------------------------------------
# (a) readings


def _is_counter(tokens: list[_Token], index: int) -> bool:
    """A counter or unit right after a number (15分, 2本): kept as written."""
    return index > 0 and tokens[index - 1].pos2 == "数詞" and tokens[index].pos1 in ("名詞", "接尾辞")


def _reading(token: _Token) -> str:
    return katakana_to_hiragana(token.kana) if token.kana and token.kana != "*" else token.surface


def hiragana(text: str, spaces: bool = False) -> str:
    """Kanji words in hiragana by their reading; with ``spaces``, a space before each phrase."""
    tokens = _tokens(text)
    out = []
    for index, token in enumerate(tokens):
        surface = token.surface
        if _KANJI.search(surface) and token.pos2 != "数詞" and not _is_counter(tokens, index):
            surface = _reading(token)
        if spaces and out and _starts_phrase(tokens, index):
            surface = " " + surface
        out.append(surface)
    return _join(tokens, out)


_CONTENT = ("名詞", "動詞", "形容詞", "副詞", "形状詞", "代名詞", "連体詞", "接頭辞", "感動詞")


def _starts_phrase(tokens: list[_Token], index: int) -> bool:
    previous, token = tokens[index - 1], tokens[index]
    return token.pos1 in _CONTENT and previous.pos1 in ("助詞", "助動詞") and previous.surface not in ("の",)


def furigana(text: str) -> str:
    """A noun with kanji followed by its hiragana reading in full-width brackets."""
    tokens = _tokens(text)
    out = []
    for index, token in enumerate(tokens):
        surface = token.surface
        if (_KANJI.search(surface) and token.pos1 == "名詞" and token.pos2 != "数詞"
                and not _is_counter(tokens, index) and token.kana and token.kana != "*"):
            surface = f"{surface}（{_reading(token)}）"
        out.append(surface)
    return _join(tokens, out)


# --------------------------------------------------------------------------
# (b) numbers

_DIGITS = "〇一二三四五六七八九"
#: A quantity's number: after a spoon or cup, or before a unit or counter (step references such as 「1と2を」 stay).
_NUMBER = re.compile(r"(?:(?<=さじ)|(?<=カップ)|(?<![\d./]))(\d+)(?![\d./])"
                     r"(?=(?:[分秒時間度個本枚回切片粒杯合cmgmlkgL℃〜~％%]|cc)|(?<=さじ\d)|(?<=カップ\d)|(?<=さじ\d\d))")
_UNITS = {"g": "グラム", "ml": "ミリリットル", "mL": "ミリリットル", "kg": "キログラム", "cm": "センチ",
          "mm": "ミリ"}
_UNIT_AFTER = re.compile(r"(?<=[\d〇一二三四五六七八九十百千])(kg|g|ml|mL|cm|mm)(?![A-Za-z])")


def kanji_number(value: int, positional: bool) -> str:
    """An integer in kanji: positional (三〇〇) or with 十/百/千 (三百)."""
    if positional or value >= 10000:
        return "".join(_DIGITS[int(digit)] for digit in str(value))
    if value == 0:
        return "〇"
    out = ""
    for unit_value, unit in ((1000, "千"), (100, "百"), (10, "十")):
        digit, value = divmod(value, unit_value)
        if digit:
            out += ("" if digit == 1 else _DIGITS[digit]) + unit
    return out + (_DIGITS[value] if value else "")


def kanji_numerals(text: str, seed: int) -> str:
    """Whole numbers of quantities (not fractions, decimals or step references) in kanji; metric units in katakana."""
    text = _NUMBER.sub(lambda m: kanji_number(int(m.group(1)), _choice(seed, m.group(1), 2) == 0), text)
    return _UNIT_AFTER.sub(lambda m: _UNITS[m.group(1)], text)


def fullwidth(text: str) -> str:
    return text.translate({ord(str(digit)): 0xFF10 + digit for digit in range(10)})


# --------------------------------------------------------------------------
# (c) politeness

_GODAN_I = dict(zip("くぐすつぬぶむるう", "きぎしちにびみりい"))
_GODAN_TE = {"く": "いて", "ぐ": "いで", "す": "して", "つ": "って", "る": "って", "う": "って",
             "ぬ": "んで", "ぶ": "んで", "む": "んで"}


def _stem_forms(base: str, ctype: str) -> tuple[str, str] | None:
    """(連用形, te-form) of a verb from its dictionary form and conjugation type, or None."""
    if not base:
        return None
    if ctype.startswith("サ行変格"):
        if base.endswith("する"):
            return base[:-2] + "し", base[:-2] + "して"
        if base.endswith("ずる"):
            return base[:-2] + "じ", base[:-2] + "じて"
        return None
    if ctype.startswith(("上一段", "下一段")) and base.endswith("る"):
        return base[:-1], base[:-1] + "て"
    if ctype.startswith("五段") and base[-1] in _GODAN_I:
        stem = base[:-1]
        te = stem + ("って" if base in ("行く", "いく") else _GODAN_TE[base[-1]])
        return stem + _GODAN_I[base[-1]], te
    if ctype.startswith("カ行変格") and base.endswith("る"):
        return base[:-1], base[:-1] + "て"
    return None


_FINAL = ("。", "！", "!", "")


def politeness(text: str, form: str) -> str:
    """Sentence-final verbs (before 。 or the end) as ``plain``, ``polite`` or ``request``."""
    tokens = _tokens(text)
    out = [token.surface for token in tokens]
    for index, token in enumerate(tokens):
        if token.pos1 != "動詞":
            continue
        after = [t.surface for t in tokens[index + 1:index + 3]]
        nxt = after[0] if after else ""
        polite = nxt == "ます" and (after[1] if len(after) > 1 else "") in _FINAL
        plain = token.cform.startswith("終止形") and nxt in _FINAL
        if not (polite or plain):
            continue
        forms = _stem_forms(token.base, token.ctype)
        if forms is None:
            continue
        continuative, te = forms
        new = {"plain": token.base, "polite": continuative + "ます", "request": te + "ください"}[form]
        out[index] = new
        if polite:
            out[index + 1] = ""
    return _join(tokens, out)


# --------------------------------------------------------------------------
# (d) old spellings


def _old_forms() -> dict[str, str]:
    return {row.cells[0]: row.cells[1] for row in read_table(_OLD_FORMS_FILE, ("new", "old")).rows}


def old_spelling(text: str) -> str:
    """〜ておく/〜でおく as 〜て置く, and kanji in their old forms where UniDic keeps the lemma."""
    table = _old_forms()
    tokens = _tokens(text)
    out = []
    for index, token in enumerate(tokens):
        surface = token.surface
        if (token.pos1 == "動詞" and token.lemma == "置く" and surface.startswith("お") and index
                and tokens[index - 1].surface in ("て", "で")):
            surface = "置" + surface[1:]
        elif _KANJI.search(surface):
            old = "".join(table.get(ch, ch) for ch in surface)
            if old != surface:
                parsed = _tokens(old)
                if len(parsed) == 1 and parsed[0].lemma == token.lemma:
                    surface = old
        out.append(surface)
    return _join(tokens, out)


# --------------------------------------------------------------------------
# (e) line breaks


def line_breaks(text: str, seed: int) -> str:
    """Each sentence with a 、 broken after one of them (chosen by the seed) onto a new line."""
    pieces = re.split(r"(?<=[。！？])", text)
    out = []
    for piece in pieces:
        commas = [m.end() for m in re.finditer("、", piece) if m.end() < len(piece.rstrip("。！？ \n"))]
        if commas:
            cut = commas[_choice(seed, piece, len(commas))]
            piece = piece[:cut] + "\n" + piece[cut:]
        out.append(piece)
    return "".join(out)


# --------------------------------------------------------------------------
# (f) registers: dialect, humble speech, obligation, markdown decoration

_GODAN_A = dict(zip("くぐすつぬぶむるう", "かがさたなばまらわ"))


def _negative_stem(base: str, ctype: str) -> str | None:
    """The 未然形 before ない (切ら, 混ぜ, 加熱し) of a verb from its dictionary form, or None."""
    if not base:
        return None
    if ctype.startswith("サ行変格") and base.endswith("する"):
        return base[:-2] + "し"
    if ctype.startswith(("上一段", "下一段")) and base.endswith("る"):
        return base[:-1]
    if ctype.startswith("五段") and base[-1] in _GODAN_A:
        return base[:-1] + _GODAN_A[base[-1]]
    return None


def _final_verbs(tokens: list[_Token]):
    """(index, tokens to blank after it) of each sentence-final verb, plain or polite (as :func:`politeness`)."""
    for index, token in enumerate(tokens):
        if token.pos1 != "動詞":
            continue
        after = [t.surface for t in tokens[index + 1:index + 3]]
        nxt = after[0] if after else ""
        if nxt == "ます" and (after[1] if len(after) > 1 else "") in _FINAL:
            yield index, 1
        elif token.cform.startswith("終止形") and nxt in _FINAL:
            yield index, 0


def _te_ending(te: str, dialect_te: str, dialect_de: str) -> str:
    """A te-form's て/で replaced by the contracted ending (切って → 切っと…, 煮込んで → 煮込んど…)."""
    return te[:-1] + (dialect_de if te.endswith("で") else dialect_te)


def registers(text: str, name: str, seed: int) -> str:
    """Sentence-final verbs (and a few words inside) rewritten in register ``name``: ``kansai``, ``hakata``,
    ``humble`` or ``obligation``."""
    tokens = _tokens(text)
    out = [token.surface for token in tokens]
    for index, blank in _final_verbs(tokens):
        token = tokens[index]
        forms = _stem_forms(token.base, token.ctype)
        if forms is None:
            continue
        continuative, te = forms
        base = token.base
        pick = _choice(seed, text + str(index), 4)
        if name == "kansai":
            options = (_te_ending(te, "といてな", "どいてな"), base + "で", te[:-1] + ("だらええねん" if te.endswith("で") else "たらええねん"),
                       (_negative_stem(base, token.ctype) or continuative) + "なあかん")
        elif name == "hakata":
            options = (base + "とよ", base + "ばい", _te_ending(te, "とくと", "どくと"), base + "ったい")
        elif name == "humble":
            sahen = token.ctype.startswith("サ行変格") and index and tokens[index - 1].pos1 == "名詞"
            honorific = "お" + continuative + "いたします" if len(continuative) > 1 else te + "まいります"
            options = ((base[:-2] + "いたします") if sahen else te + "まいります",) * 2 + (
                (base[:-2] + "いたします") if sahen else honorific,) * 2
        elif name == "obligation":
            stem = _negative_stem(base, token.ctype)
            if stem is None:
                continue
            options = (stem + "なければなりません", stem + "ないといけません") * 2
        else:
            raise ValueError(name)
        out[index] = options[pick]
        for later in range(index + 1, index + 1 + blank):
            out[later] = ""
    for index, token in enumerate(tokens):
        previous = tokens[index - 1] if index else None
        if name == "hakata" and token.surface == "を" and token.pos1 == "助詞" and previous and previous.pos1 == "名詞":
            out[index] = "ば"
        elif (name == "hakata" and token.surface == "よう" and previous and previous.pos1 == "動詞"
              and previous.cform.startswith(("終止形", "連体形")) and index + 1 < len(tokens)
              and tokens[index + 1].surface == "に"):
            out[index], out[index + 1] = "ごと", ""
        elif (name == "kansai" and token.pos1 == "動詞" and token.ctype.startswith("五段-ワア") and index + 1 < len(tokens)
              and tokens[index + 1].surface in ("て", "た") and token.surface.endswith("っ")):
            out[index] = token.surface[:-1] + "う"
        elif (name == "humble" and token.surface == "です" and previous and previous.pos1 in ("名詞", "助詞")
              and index + 1 < len(tokens) and tokens[index + 1].surface in _FINAL):
            out[index] = "でございます"
    return _join(tokens, out)


_DRAWN_OUT = re.compile("^([\u3041-\u3096\u30a1-\u30fa]+)([っッ]と?)$")


def drawn_out(text: str, seed: int) -> str:
    """Kana adverbs closed by っと drawn out by 〜 or ー before the っと (chosen by the seed): さっと → さ〜っと,
    カリッと → カリーッと (UniDic reads them whole or as さっ + と)."""
    tokens = _tokens(text)
    out = []
    for index, token in enumerate(tokens):
        match = _DRAWN_OUT.match(token.surface) if token.pos1 == "副詞" else None
        closed = match and (match.group(2).endswith("と") or
                            index + 1 < len(tokens) and tokens[index + 1].surface == "と")
        if closed and len(match.group(1)) <= 4:
            out.append(match.group(1) + "〜ー"[_choice(seed, token.surface, 2)] + match.group(2))
        else:
            out.append(token.surface)
    return _join(tokens, out)


_DOUBLED = re.compile("^([\u3041-\u3096\u30a1-\u30fa]{2})\\1$")


def emphatic(text: str, seed: int) -> str:
    """Doubled sound words (four kana, the half said twice) said with emphasis: ふわふわ → ふわっふわ or (by the seed)
    もちもち → もっちもち."""
    tokens = _tokens(text)
    out = []
    for token in tokens:
        match = _DOUBLED.match(token.surface)
        if match and not any(ch in "っッーんンゃゅょャュョ" for ch in match.group(1)):
            half = match.group(1)
            small_tsu = "ッ" if "\u30a1" <= half[0] <= "\u30fa" else "っ"
            out.append(half + small_tsu + half if _choice(seed, half, 2) else half[0] + small_tsu + half[1] + half)
        else:
            out.append(token.surface)
    return _join(tokens, out)


_EMOJI = ("✨", "👍", "😋", "🔥", "‼️", "🍳")


def markdown(text: str, seed: int) -> str:
    """A chatbot's decoration inside a step: the first noun before a particle of each sentence in **bold**, an
    emoji after each sentence's end mark (chosen by the seed).  The step's number is left to the reader."""
    out = []
    for sentence in re.split(r"(?<=[。！？])", text):
        if not sentence:
            continue
        tokens = _tokens(sentence)
        surfaces = [token.surface for token in tokens]
        for index, token in enumerate(tokens[:-1]):
            if token.pos1 == "名詞" and token.pos2 != "数詞" and tokens[index + 1].pos1 == "助詞" and \
                    not (index and tokens[index - 1].pos2 == "数詞"):
                surfaces[index] = f"**{token.surface}**"
                break
        sentence = _join(tokens, surfaces)
        if sentence.endswith(("。", "！", "？")):
            sentence += _EMOJI[_choice(seed, sentence, len(_EMOJI))]
        out.append(sentence)
    return "".join(out)


# --------------------------------------------------------------------------
# Driving


def transform_text(text: str, name: str, seed: int) -> str:
    """One step text (a line at a time: line breaks are kept) under transformation ``name``."""
    if name == "line-breaks":
        return line_breaks(text, seed)
    lines = text.split("\n")
    return "\n".join(_transform_line(line, name, seed) if line.strip() else line for line in lines)


def _transform_line(line: str, name: str, seed: int) -> str:
    if name == "hiragana":
        return hiragana(line)
    if name == "wakachi":
        return hiragana(line, spaces=True)
    if name == "furigana":
        return furigana(line)
    if name == "kanji-numerals":
        return kanji_numerals(line, seed)
    if name == "fullwidth":
        return fullwidth(line)
    if name in ("plain", "polite", "request"):
        return politeness(line, name)
    if name == "old-spelling":
        return old_spelling(line)
    if name in ("kansai", "hakata", "humble", "obligation"):
        return registers(line, name, seed)
    if name == "markdown":
        return markdown(line, seed)
    if name == "drawn-out":
        return drawn_out(line, seed)
    if name == "emphatic":
        return emphatic(line, seed)
    raise ValueError(name)


def _gold_alternative(word: str, name: str, seed: int) -> str | None:
    """The rewritten form of a gold word, when the transformation changes a word written on its own."""
    if word.startswith("@") or name in ("line-breaks", "plain", "polite", "request", "furigana", "kansai", "hakata",
                                         "humble", "markdown", "obligation"):
        return None
    rewritten = _transform_line(word, "hiragana" if name == "wakachi" else name, seed).strip()
    return rewritten if rewritten and rewritten != word else None


def _adjust_code(code: str, name: str, seed: int) -> str:
    code_type, _, words = code.partition(":")
    if not words or code_type == "C":
        return code
    alternatives = words.split("|")
    extra = [alt for alt in (_gold_alternative(word, name, seed) for word in alternatives)
             if alt and alt not in alternatives]
    return code if not extra else f"{code_type}:{'|'.join(alternatives + list(dict.fromkeys(extra)))}"


def adjust_gold(text: str, name: str, seed: int) -> str:
    """The gold file text with rewritten forms added to its quoted codes (comments and layout kept)."""
    def quoted(match: re.Match) -> str:
        return '"' + _adjust_code(match.group(1), name, seed) + '"'
    return re.sub(r'"([EUTAFVCS]:[^"]*)"', quoted, text)


def _replace_in_json(value, steps: list[str], name: str, seed: int):
    if isinstance(value, str):
        for step in steps:
            if step and step in value:
                value = value.replace(step, transform_text(step, name, seed))
        return value
    if isinstance(value, list):
        return [_replace_in_json(item, steps, name, seed) for item in value]
    if isinstance(value, dict):
        return {key: _replace_in_json(item, steps, name, seed) for key, item in value.items()}
    return value


def perturb_file(path: Path, name: str, seed: int) -> tuple[str, int, int]:
    """The rewritten file text, the number of steps and how many of them could be rewritten."""
    recipe = read_recipe(path)
    text = path.read_text(encoding="utf-8")
    steps = [step.text for step in recipe.steps]
    done = 0
    if path.suffix == ".json":
        data = json.loads(text)
        dumped = json.dumps(data, ensure_ascii=False)
        new = _replace_in_json(data, [line for step in steps for line in step.split("\n")], name, seed)
        done = len(steps) if json.dumps(new, ensure_ascii=False) != dumped else 0
        return json.dumps(new, ensure_ascii=False, indent=1), len(steps), done
    lines = text.split("\n")
    for step in steps:
        step_done = False
        for part in step.split("\n"):
            for index, line in enumerate(lines):
                if part and part in line:
                    new_part = transform_text(part, name, seed)
                    if path.suffix in (".html", ".htm"):  # a JSON-LD string escapes its line break
                        in_json = f'"{part}' in line or f'{part}"' in line
                        new_part = new_part.replace("\n", "\\n" if in_json else "<br>\n")
                    lines[index] = line.replace(part, new_part, 1)
                    step_done = True
                    break
        done += step_done
    return "\n".join(lines), len(steps), done


def _gold_dir(corpus: Path) -> Path:
    """A corpus's gold folder: CORPUS/gold, else the parent's (webstyle/dev uses webstyle/gold)."""
    return corpus / "gold" if (corpus / "gold").is_dir() else corpus.parent / "gold"


def perturb_corpus(corpus: Path, out: Path, name: str, seed: int, prefix: str = "") -> tuple[int, int]:
    """Write the rewritten corpus to ``out`` (file names after ``prefix``) and its gold to ``out/gold``;
    returns (steps, steps found in the file and rewritten)."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "gold").mkdir(exist_ok=True)
    total = done = 0
    for gold_file in sorted(_gold_dir(corpus).glob("*.yaml")):
        gold_text = gold_file.read_text(encoding="utf-8")
        data = yaml.safe_load(gold_text)
        recipe = corpus / data["recipe"]
        if not recipe.is_file():  # webstyle/gold serves dev and frozen: this file is the other half's
            continue
        if name == "none":
            new_text, steps, rewritten = recipe.read_text(encoding="utf-8"), len(read_recipe(recipe).steps), 0
        else:
            new_text, steps, rewritten = perturb_file(recipe, name, seed)
            gold_text = adjust_gold(gold_text, name, seed)
        (out / (prefix + recipe.name)).write_text(new_text, encoding="utf-8")
        gold_text = re.sub(r"(?m)^(recipe:\s*)(\S.*)$", lambda m: m.group(1) + prefix + m.group(2).strip(), gold_text)
        gold_text = re.sub(r"(?m)^(id:\s*)(\S.*)$", lambda m: m.group(1) + prefix + m.group(2).strip(), gold_text)
        (out / "gold" / (prefix + gold_file.name)).write_text(gold_text, encoding="utf-8")
        total += steps
        done += rewritten
    return total, done


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", type=Path, help="the folder written (replaced if it exists)")
    parser.add_argument("corpora", type=Path, nargs="+",
                        help="corpus folders (gold in CORPUS/gold or its parent's gold); with several, file names "
                             "get the corpus's name as a prefix")
    parser.add_argument("--transform", choices=("none",) + TRANSFORMS, required=True)
    parser.add_argument("--seed", type=int, default=11)
    args = parser.parse_args(argv)
    if args.out.exists():
        shutil.rmtree(args.out)
    total = done = 0
    for corpus in args.corpora:
        prefix = "" if len(args.corpora) == 1 else corpus.resolve().parent.name + "-" + corpus.name + "-"
        steps, rewritten = perturb_corpus(corpus, args.out, args.transform, args.seed, prefix)
        total += steps
        done += rewritten
    print(f"{args.transform}: {done}/{total} steps found and rewritten -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
