"""The frozen values passed between the pipeline's stages: read this first.

Recipe analysis (the paper's Fig. 1, upper half) flows

    Recipe  ->  Morpheme tuples  ->  Code tuples per sentence  ->  Task tuples

and ends in a :class:`RecipeAnalysis`, which is all that motion planning and
evaluation read.  Every value here is immutable: stages return new objects.
Motion planning's own values (:class:`Plan` and the rest) live in :mod:`kitchen_planner.plan_types`
and can be imported from here too.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum

# --------------------------------------------------------------------------
# Recipe data (the paper's Fig. 2, made precise in spec/recipe-format.md)


@dataclass(frozen=True)
class Quantity:
    """A parsed ingredient quantity.

    ``value`` is the amount (the lower bound of a range), ``upper`` the upper
    bound of a range (``None`` when not a range), ``unit`` the unit as written
    after normalisation (g, ml, 大さじ, 小さじ, カップ, 個, ...), and ``vague`` a
    named vague amount (少々, 適量, 適宜, ひとつまみ, お好みで) when there is no
    number.  ``text`` keeps what the recipe said.
    """

    text: str
    value: float | None = None
    upper: float | None = None
    unit: str | None = None
    vague: str | None = None
    note: str | None = None


@dataclass(frozen=True)
class Ingredient:
    """One line of the ingredient list; ``groups`` are the marks/names it answers to."""

    name: str
    quantity: Quantity | None
    groups: tuple[str, ...] = ()
    line: int = 0


@dataclass(frozen=True)
class Step:
    """One step as the recipe numbers it; ``line`` is its first line in the file; ``section`` the heading of the
    group of steps it is in, where the page names one (a schema.org HowToSection: 「下ごしらえ」, nested ones
    joined with " / "), else ""."""

    n: int
    text: str
    line: int = 0
    section: str = ""


@dataclass(frozen=True)
class Recipe:
    name: str
    description: str
    ingredients: tuple[Ingredient, ...]
    steps: tuple[Step, ...]
    source: str = ""  # the file it was read from, for messages


# --------------------------------------------------------------------------
# Morphology


@dataclass(frozen=True)
class Morpheme:
    """One token, copied out of fugashi at once (its nodes go stale).

    ``key`` is what vocabulary matching compares: the UniDic lemma with any
    loanword gloss stripped, or the normalised surface for unknown words.
    ``start``/``end`` are character offsets in the normalised sentence.
    """

    surface: str
    key: str
    lemma: str
    pos1: str
    pos2: str
    pos3: str
    conj_type: str
    conj_form: str
    reading: str
    start: int
    end: int

    def __eq__(self, other):
        """The comparison dataclass writes, field by field, made by the two ``__dict__`` in C (a Morpheme's holds
        exactly its fields, however it was made): ``tokens.index(token)`` compares every token before it."""
        if other.__class__ is self.__class__:
            return self.__dict__ == other.__dict__
        return NotImplemented


# --------------------------------------------------------------------------
# The motion code database (the paper's Table 1 and Table 2)


class CodeType(str, Enum):
    E = "E"  # large cookware and heaters
    U = "U"  # small cookware and containers
    T = "T"  # hand tools
    A = "A"  # seasonings, liquids, oils, stocks
    F = "F"  # ingredients and intermediate products
    V = "V"  # cooking operations
    C = "C"  # heat and state changes
    S = "S"  # additional information


@dataclass(frozen=True)
class VocabEntry:
    """One row of a ``vocab/<TYPE>.tsv`` table.

    ``attributes`` holds the type's own columns as strings (E/U/T: model,
    base_position, heat, grab; V: operation, depends, when, complements;
    C: heat; S: kind, ops).  ``source`` is ``file:line`` for messages.
    """

    type: CodeType
    id: int
    word: str
    variants: tuple[str, ...] = ()
    attributes: tuple[tuple[str, str], ...] = ()
    source: str = ""

    def attribute(self, name: str, default: str = "") -> str:
        for key, value in self.attributes:
            if key == name:
                return value
        return default


# --------------------------------------------------------------------------
# Analysis results


class Role(str, Enum):
    """What a code is to its operation, decided by the particle after it."""

    OBJECT = "object"  # を, or a bare list of foods
    TARGET = "target"  # に / へ: where things go or where it happens
    TOOL = "tool"  # で with a T
    HEAT = "heat"  # C codes
    MODIFIER = "modifier"  # S codes
    PLACE = "place"  # で with an E/U
    OPERATION = "operation"


@dataclass(frozen=True)
class Code:
    """One motion code.

    ``word`` is the canonical form: the vocabulary headword, the listed
    ingredient name a mention resolves to, the heat id for C codes, ``@N``
    for a reference to step N's result.  ``surface`` is the text as written.
    ``id`` is the vocabulary ID (-1 for a recipe's own ingredient that the
    database lacks, and for ``@N``).  ``ref`` is the step number of an ``@N``
    reference attached to a food (``F:@2|キャベツ``), else ``None``.  ``inferred`` marks a noun no
    table holds whose type extraction inferred (analysis/inference.py; its ``id`` is -1).
    """

    type: CodeType
    id: int
    word: str
    surface: str
    role: Role = Role.OBJECT
    ref: int | None = None
    start: int = 0  # character offset in the sentence
    inferred: bool = False  # the type was inferred for a word no table holds


@dataclass(frozen=True)
class Task:
    """One operation with the codes it depends on (spec section 2)."""

    operation: str  # canonical operation id (spec section 3)
    codes: tuple[Code, ...]
    complemented: bool = False  # the paper's V'
    verb: Code | None = None  # the V code that gave it (None when complemented)

    def of_type(self, *types: CodeType) -> tuple[Code, ...]:
        return tuple(c for c in self.codes if c.type in types)


class Exclusion(str, Enum):
    """Why a sentence is left out (spec section 2)."""

    NO_COOKING = "no-cooking"
    CONDITIONAL = "conditional"
    NOT_PROCEDURE = "not-procedure"
    REFERENCE = "reference"
    COMMENT = "comment"


@dataclass(frozen=True)
class CodeMatch:
    """A vocabulary or recipe-list match over morphemes ``[first, last)``.

    Kept so that evaluation can tell a word missing from the database from a
    word that tokenised differently.
    """

    code: Code
    first: int
    last: int
    via: str  # "vocab", "ingredient", "group", "reference", "number", "pattern"


@dataclass(frozen=True)
class SentenceAnalysis:
    text: str
    morphemes: tuple[Morpheme, ...]
    matches: tuple[CodeMatch, ...]
    tasks: tuple[Task, ...]
    excluded: Exclusion | None = None
    flat: tuple[Code, ...] = ()  # the paper's flat form for this sentence
    note: str = ""  # why it was excluded, in words


@dataclass(frozen=True)
class StepAnalysis:
    n: int
    sentences: tuple[SentenceAnalysis, ...]

    @property
    def tasks(self) -> tuple[Task, ...]:
        return tuple(t for s in self.sentences if s.excluded is None for t in s.tasks)

    @property
    def excluded(self) -> Exclusion | None:
        """The step's exclusion: set when no sentence of it was kept and all share one reason (spec section 5:
        ``excluded`` is the reason of the whole step; a sentence left out for another reason is a ``dropped``
        entry, spec section 2 giving each sentence its own reason)."""
        reasons = {s.excluded for s in self.sentences}
        if len(reasons) != 1 or None in reasons:
            return None
        return self.sentences[0].excluded

    @property
    def dropped(self) -> tuple[Exclusion, ...]:
        """Reasons of the sentences left out of a step that is not excluded as a whole (one that kept others, or
        whose sentences were left out for different reasons), in order."""
        if self.excluded is not None:
            return ()
        return tuple(s.excluded for s in self.sentences if s.excluded is not None)


@dataclass(frozen=True)
class RecipeAnalysis:
    recipe: Recipe
    steps: tuple[StepAnalysis, ...]
    elapsed_s: float = field(default=0.0, compare=False)  # wall time of the analysis, s

    @property
    def tasks(self) -> tuple[tuple[int, Task], ...]:
        """Every kept task with its step number, in order."""
        return tuple((s.n, t) for s in self.steps for t in s.tasks)


# --------------------------------------------------------------------------
# Extraction -> sequencing: the sentence stream


class ItemKind(str, Enum):
    """What one element of a sentence is, in the extraction-to-sequencing hand-off."""

    CODE = "code"  # a motion code (E U T A F C S, or a group / step reference)
    OPERATION = "op"  # a verb with V rows (its candidate operations)
    VERB = "verb"  # a verb in no V row
    WORD = "word"  # any other content word
    PARTICLE = "particle"
    PUNCTUATION = "punct"
    AUXILIARY = "aux"


@dataclass(frozen=True)
class Item:
    """One element of a sentence: a code, a verb (V candidates or another verb), or a plain token.

    ``first``/``last`` index the sentence's morphemes ``[first, last)``.
    ``particle`` is the particle right after a code (を, に, で, ...), ``""`` if none.
    """

    kind: ItemKind
    first: int
    last: int
    surface: str
    codes: tuple[Code, ...] = ()
    entries: tuple[VocabEntry, ...] = ()  # V rows for ItemKind.OPERATION
    particle: str = ""
    via: str = ""
    noun_like: bool = False  # a noun (for relative-clause and attributive checks)
    conj_form: str = ""  # the conjugation form of a verb's last token (連用形-一般, 連体形-一般, ...)


@dataclass(frozen=True)
class SentenceCodes:
    text: str  # the normalised sentence
    morphemes: tuple[Morpheme, ...]
    items: tuple[Item, ...]
    matches: tuple[CodeMatch, ...]


# --------------------------------------------------------------------------
# Motion planning (kitchen_planner/plan_types.py)

#: Planning's values, defined in :mod:`kitchen_planner.plan_types` and importable from here as well:
#: analysis never builds them, so ``kitchen-planner analyze`` does not create their classes.
PLANNING_TYPES = ("Pose", "ObjectState", "ResolvedTask", "SkippedTask", "PlanSegment", "FoodTrack", "Plan")


def __getattr__(name: str):
    if name in PLANNING_TYPES:
        from kitchen_planner import plan_types
        return getattr(plan_types, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
