"""`kitchen-planner vocab`: look words up in the motion code database, count it, and list what recipes use
that it lacks."""

from __future__ import annotations

import sys
from collections import Counter

import click

from kitchen_planner.errors import KitchenPlannerError

EXIT_HELP = "Exit codes: 0 success, 1 bad input or failure (coded message [Exxx] on stderr), 2 usage error."

#: The paper's database (Inagawa et al. 2021, Table 1): words per code type.
PAPER_COUNTS = {"E": 12, "U": 3, "T": 28, "A": 2715, "F": 5406, "V": 24, "C": 5, "S": 14}


def _vocabulary():
    from kitchen_planner.analysis.pipeline import load_default_vocabulary

    return load_default_vocabulary()


def _fail(error: KitchenPlannerError) -> None:
    click.echo(str(error), err=True)
    sys.exit(1)


@click.group("vocab", epilog=EXIT_HELP)
def vocab_command() -> None:
    """The motion code database vocab/ (built by tools/build_vocab.py; see vocab/SOURCES.md)."""


@vocab_command.command("lookup", epilog=EXIT_HELP)
@click.argument("word")
def lookup_command(word: str) -> None:
    """Show every entry WORD is a form of: type, ID, headword, variants, source; or how it would be inferred."""
    from kitchen_planner.analysis.inference import infer_noun

    try:
        vocabulary = _vocabulary()
        entries = vocabulary.lookup_word(word)
        if not entries:
            inference = infer_noun(word, vocabulary)
            if inference is None:
                click.echo(f"{word}: in no table, and nothing suggests a type")
            else:
                click.echo(f"{word}: in no table; inferred {inference.code_type.value} ({inference.reason})")
            sys.exit(1)
        for entry in entries:
            origin = entry.attribute("source")
            click.echo(f"{entry.type.value}{entry.id}\t{entry.word}")
            click.echo(f"  variants  {' | '.join(entry.variants) or '-'}")
            for name, value in entry.attributes:
                if value and name != "source":
                    click.echo(f"  {name:<9} {value}")
            click.echo(f"  source    {entry.source}" + (f" ({origin})" if origin else ""))
    except KitchenPlannerError as error:
        _fail(error)


@vocab_command.command("stats", epilog=EXIT_HELP)
def stats_command() -> None:
    """Entries and words (headwords with variants) per code type, beside the paper's 8,207 words."""
    from kitchen_planner.types import CodeType

    try:
        vocabulary = _vocabulary()
    except KitchenPlannerError as error:
        _fail(error)
    click.echo(f"{'type':<6}{'rows':>8}{'words':>9}{'paper':>8}")
    rows_total = words_total = 0
    for code_type in CodeType:
        rows = vocabulary.entries(code_type)
        words = sum(1 + len(e.variants) for e in rows)
        rows_total += len(rows)
        words_total += words
        click.echo(f"{code_type.value:<6}{len(rows):>8}{words:>9}{PAPER_COUNTS[code_type.value]:>8}")
    click.echo(f"{'total':<6}{rows_total:>8}{words_total:>9}{sum(PAPER_COUNTS.values()):>8}")
    click.echo(f"(words: headwords and variants; the paper counts words; database: {vocabulary.directory})")


@vocab_command.command("unknown", epilog=EXIT_HELP)
@click.argument("recipes", nargs=-1, required=True, type=click.Path(path_type=str))
def unknown_command(recipes: tuple[str, ...]) -> None:
    """Nouns of RECIPES (files or directories) that no table holds, with their inferred type, and the
    sentences whose verbs are in no table, with counts."""
    from kitchen_planner.analysis.inference import infer_noun
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.cli import expand_recipe_paths

    paths = expand_recipe_paths(recipes)
    if not paths:
        click.echo("[E901] no recipe files found in " + ", ".join(recipes), err=True)
        sys.exit(1)
    nouns: Counter = Counter()
    verbs: Counter = Counter()
    examples: dict[str, str] = {}
    failures = 0
    try:
        vocabulary = _vocabulary()
    except KitchenPlannerError as error:
        _fail(error)
    for path in paths:
        try:
            analysis = analyze_file(path, vocabulary)
        except KitchenPlannerError as error:
            click.echo(str(error), err=True)
            failures += 1
            continue
        ingredients = _ingredient_types(analysis, vocabulary)
        for step in analysis.steps:
            for sentence in step.sentences:
                for noun in _uncovered_nouns(sentence.morphemes, sentence.matches):
                    inference = infer_noun(noun, vocabulary, ingredients)
                    label = f"{inference.code_type.value} inferred ({inference.reason})" if inference and \
                        inference.inferred else "unknown"
                    nouns[(noun, label)] += 1
                for verb in _unmatched_verbs(sentence):
                    verbs[verb] += 1
                    examples.setdefault(verb, f"{path}: {sentence.text}")
    click.echo(f"nouns in no table ({sum(nouns.values())} uses, {len(nouns)} words):")
    for (noun, label), count in sorted(nouns.items(), key=lambda item: (-item[1], item[0])):
        click.echo(f"{count:>5}  {noun}\t{label}")
    click.echo(f"verbs in no table ({sum(verbs.values())} uses, {len(verbs)} verbs):")
    for verb, count in sorted(verbs.items(), key=lambda item: (-item[1], item[0])):
        click.echo(f"{count:>5}  {verb}\t{examples[verb]}")
    if failures:
        sys.exit(1)


def _ingredient_types(analysis, vocabulary) -> dict:
    from kitchen_planner.analysis.extraction import classify_food, clean_ingredient_name

    types = {}
    for ingredient in analysis.recipe.ingredients:
        name = clean_ingredient_name(ingredient.name)
        if name:
            types[name] = classify_food(name, vocabulary)[0]
    return types


def _uncovered_nouns(morphemes, matches) -> list[str]:
    """Noun runs that no single table word covers: words in no table (ロマネスコ), and compounds read as
    pieces of other words (天ぷら鍋 as F 天ぷら + E 鍋)."""
    spans = {(match.first, match.last) for match in matches}
    covered = {i for first, last in spans for i in range(first, last)}
    runs: list[str] = []
    run: list[int] = []

    def close() -> None:
        if run and (any(i not in covered for i in run) or (len(run) > 1 and (run[0], run[-1] + 1) not in spans
                                                           and _pieces(run, spans) > 1)):
            runs.append("".join(morphemes[i].surface for i in run))
        run.clear()

    for index, morpheme in enumerate(morphemes):
        if _is_thing_noun(morpheme):
            run.append(index)
        else:
            close()
    close()
    return runs


def _pieces(run: list[int], spans: set[tuple[int, int]]) -> int:
    return sum(1 for first, last in spans if first >= run[0] and last <= run[-1] + 1)


def _is_thing_noun(morpheme) -> bool:
    return morpheme.pos1 == "名詞" and morpheme.pos2 in ("普通名詞", "固有名詞") and \
        morpheme.pos3 not in ("サ変可能", "副詞可能", "助数詞可能") and not morpheme.key.startswith("<")


def _unmatched_verbs(sentence) -> list[str]:
    """Dictionary forms of the sentence's verbs when no operation was found in it (excluded or not)."""
    from kitchen_planner.types import CodeType

    if any(m.code.type == CodeType.V for m in sentence.matches):
        return []
    covered = {i for match in sentence.matches for i in range(match.first, match.last)}
    return [m.key or m.surface for index, m in enumerate(sentence.morphemes)
            if m.pos1 == "動詞" and m.pos2 != "非自立可能" and index not in covered]
