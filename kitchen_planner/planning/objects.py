"""The object database (the paper's Table 3), as immutable snapshots.

Each :class:`ObjectState` records one object of the kitchen: where it is, whether
the robot holds it, what it contains, its heating state and the last operation
done with it.  :class:`ObjectDatabase` holds them and fills in what a recipe
leaves out (spec section 2: "the planner fills them in from the object
database"):

- an add/pour with objects but no target uses the current container (the last
  container something was put into);
- one with a target but no objects takes the ingredients not yet used;
- an intermediate product (生地, a food not in the ingredient list) or ``@N`` is
  the container holding step N's result, or the current mixture;
- heat operations with no E use the heater under the current container, or the
  cookware the operation implies (:data:`IMPLIED_COOKWARE`: 炒める, a frying pan);
- foods a mixing or heating task names that are still in their ingredient
  containers are put in first (「玉ねぎを炒める」: add, then stir);
- flip/transfer with no object act on the food on the heater;
- an operation without a motion (spec section 3: ``none``) that acts only on
  ingredients still in their containers is a prerequisite
  (:class:`PrerequisiteTask`): a person does it before cooking starts, and its
  result is in place when the plan starts; a food part named alone (身, 軸) is
  of the food the step just prepared;
- one that acts on food already cooked or mixed (アクを取る, 煮た肉を切る; with
  no food named: the current container's) cannot be done before starting and
  the robot cannot do it: it is skipped, its reason ending with
  :data:`DURING_COOKING` (a person's task during cooking), never listed as
  mise-en-place;
- an add/pour/sprinkle naming no food takes the ingredients not yet used only when its sentence names them
  together (規定量: vocab/planning/collective_words.tsv), else the mixture just made, else it is refused;
- seasonings sprinkled, with no container named, on the food the step has just prepared are part of its
  preparation (a prerequisite whose result is in that food's container);
- food set aside (取り出す: transfer_senses.tsv ``aside``) leaves the cookware it came from in use; a task
  refused in the cookware it names leaves that cookware in use;
- a step done meanwhile (煮込んでいる間に: parallel_cues.tsv) finds the cookware in use ``busy``: its tasks use
  another instance (a second pot) or are refused with the reason, and the next step works in it again;
- a task that reaches into a covered pot cooking on puts the lid back on after it;
- a task that moves part of a food (卵の2/3, バターの半量: vocab/planning/portions.tsv)
  leaves the rest in its container (``partial``); 残りの X takes the rest, and a
  food a later task calls the rest of was used in parts before, as is a seasoning (A) two tasks put in
  (油をひく twice: the list gives the total);
- a transfer verb that moves food inside its container (広げる, 寄せる: transfer_senses.tsv ``within``) is
  refused with the reason when the food is already there, never served onto the plate;
- a step reference before a container (「1の鍋に」: spec section 3a rule 10) names the container, not a food;
- a task in a closed appliance (オーブン, 電子レンジ, 冷蔵庫: vocab/planning/appliances.tsv) is a person's: the
  robot does not load it (mise-en-place when its food is raw, else during cooking);
- a name listed under two groups (酒 in 【A】 and 【B】) is two ingredients, a code written as a group's mark naming
  its group's line (``酒（B）``); raw foods named together and mixed while a pot cooks are mixed apart from it;
- food is taken out of a pot with the ladle (default_tools.tsv ``from:pot``), not the full pot carried over the
  plate; 「器に盛り、煮汁をかける」 serves the solid pieces and leaves the liquid for the pour (content_parts.tsv);
- a drain pours away the container's liquid (drained_liquids.tsv): the robot's (planning/drain.py: the pot poured out
  into the colander standing in its bowl, the food then in the colander) or a person's during cooking;
- a part of a food listed whole (梅肉 of 梅干し: food_wholes.tsv), named alone, is that ingredient where it is; a food
  named as a step prepared it (溶き卵) is that ingredient too, or the mixture it was beaten into (卵液 with ☆);
- a kind of food (野菜, きのこ: food_categories.tsv) is the listed ingredients of that kind (by the MEXT food group of
  their F rows), where they are;
- a mixture just made in a bowl, put in with no container named (「器に盛り、混ぜ合わせた☆をかける」), goes into the
  container in use before it (``previous_container``: the dish), not refused as already in the bowl;
- a transfer onto a food (「盛ったご飯の上にのせる」) goes to the container holding that food and moves the food on
  the heater;
- an add, pour or sprinkle naming a tool that cannot do it (菜箸 in 「箸がささるようになったら…入れる」), or one with no
  model (竹串 in 「竹串がすっと通るようになったら…加え」), pours the source without the tool (noted), rather than
  being refused.

Every task the resolver fills in is then checked against the tracked state
(:mod:`kitchen_planner.planning.preconditions`): a task whose preconditions do
not hold is refused with the reason, never executed on another container.

Every update returns a new database.  Drake-free: it reads only a
:class:`kitchen_planner.planning.layout.Layout` (duck-typed here) and a
:class:`kitchen_planner.types.RecipeAnalysis`.
"""

from __future__ import annotations

import functools
import math
import pathlib
import re
from dataclasses import dataclass, field, fields, replace
from typing import TYPE_CHECKING, Iterable

from kitchen_planner.analysis.measures import parse_duration_s
from kitchen_planner.analysis.vocabulary import load_tables
from kitchen_planner.errors import VocabularyError
from kitchen_planner.paths import REPOSITORY_ROOT, default_vocab_dir
from kitchen_planner.planning.preconditions import tool_can, unmet
from kitchen_planner.types import CodeType, ObjectState, Pose, RecipeAnalysis, ResolvedTask, Role, Task
from kitchen_planner.vocab_tables import read_table

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.layout import Layout, PlacedObject


#: Operations whose spec motion (section 3) is ``none``: recognised, never executed.
OPERATIONS_WITHOUT_MOTION = frozenset({
    "microwave", "deep_fry", "cut", "trim", "wipe", "spread",
    "shape", "peel", "grate", "wash", "crack", "wrap",
})
#: Operations whose spec motion is none that the robot does with a held tool in a container, as it mixes
#: (vocab/planning/tool_work.tsv, planning/tool_work.py): 練る (knead) turns the tool round, つぶす (crush) presses.
TOOL_WORK_OPERATIONS = frozenset({"knead", "crush"})
#: Operations that put the seasonings they name into the food's container (planning/seasoning.py: season, whose
#: spec motion is none, done by the robot when the task names its seasonings, a person's task otherwise).
SEASONING_OPERATIONS = frozenset({"season"})
#: Operations that move food from sources into a target.
MOVING_OPERATIONS = frozenset({"add", "pour", "sprinkle"})
#: Operations that work a container's contents with a tool.
MIXING_OPERATIONS = frozenset({"mix", "whisk", "stir_fry", "dissolve"}) | TOOL_WORK_OPERATIONS
#: Operations carried out by the heater (change heat and/or wait).
HEATER_OPERATIONS = frozenset({"bake", "boil", "simmer", "parboil", "heat", "heat_off", "steam"})
#: Operations that are only a wait.
WAIT_OPERATIONS = frozenset({"rest", "marinate"})
#: Operations that move the finished food to another container.
TRANSFER_OPERATIONS = frozenset({"transfer", "serve"})
#: Operations that turn the food on the heater.
FLIP_OPERATIONS = frozenset({"flip"})
#: Operations that put a lid on a container or take it off (vocab/planning/cover_senses.tsv says which).
COVER_OPERATIONS = frozenset({"cover"})

#: The end of the reason of a task without a motion whose food is already cooked or mixed: it cannot be done before
#: starting (not a prerequisite), and the robot cannot do it (skipped).
DURING_COOKING = "a person must do it during cooking, not before starting"

#: ``last_operation`` of a container that a prerequisite filled (a person, before cooking).
PREPARED = "prepared"
#: ``last_operation`` of an ingredient's container that cooked food was put back into by a person (drained into a
#: colander, taken into cold water): the food waits there cooked, so a task on it is done during cooking.
WAITING = "drain"

#: The planning tables (vocab/planning/*.tsv): their columns, each row with an example and its source.
PLANNING_TABLES = {
    "implied_cookware.tsv": ("operation", "type", "word", "example", "source"),
    "cover_senses.tsv": ("verb", "sense", "example", "source"),
    "lids.tsv": ("container", "lid", "example", "source"),
    "models.tsv": ("type", "word", "model", "example", "source"),
    "transfer_senses.tsv": ("verb", "sense", "example", "source"),
    "food_bodies.tsv": ("operation", "surface", "batter", "model", "example", "source"),
    "portions.tsv": ("side", "pattern", "portion", "example", "source"),
    "collective_words.tsv": ("pattern", "example", "source"),
    "parallel_cues.tsv": ("pattern", "example", "source"),
    "default_tools.tsv": ("operation", "where", "word", "example", "source"),
    "appliances.tsv": ("word", "example", "source"),
    "drained_liquids.tsv": ("word", "example", "source"),
    "content_parts.tsv": ("word", "part", "example", "source"),
    "food_wholes.tsv": ("word", "whole", "example", "source"),
    "food_categories.tsv": ("word", "groups", "example", "source"),
    "loaded_appliances.tsv": ("word", "model", "operations", "containers", "power", "holds", "set_verbs", "example",
                              "source"),
    "skimming.tsv": ("container", "tool", "discard", "example", "source"),
    "sheets.tsv": ("word", "lines", "example", "source"),
    "draining.tsv": ("container", "where", "colander", "stand", "example", "source"),
    "emptying.tsv": ("model", "way", "example", "source"),
    "tool_work.tsv": ("operation", "work", "count", "example", "source"),
    "folds.tsv": ("verb", "example", "source"),
    "strokes.tsv": ("verb", "example", "source"),
    "shaking.tsv": ("verb", "example", "source"),
}
#: How a tool_work.tsv row's tool works the container: turned round it, or pressed down at points.
TOOL_WORKS = ("circles", "presses")
#: Which part of a cooked dish's contents a word names (content_parts.tsv): the ``solid`` pieces (具材: the foods,
#: F codes) or the ``liquid`` they cooked in (煮汁, スープ: water, stock and seasonings, A codes).
CONTENT_PARTS = ("solid", "liquid")
#: What a cover verb may do with a lid (cover_senses.tsv).
COVER_SENSES = ("on", "off", "none")
#: Where a transfer verb puts food when no destination is named (transfer_senses.tsv): ``into`` the cookware in
#: use, ``out`` onto the plate (served: the plate is where the next task works), ``aside`` onto the plate to wait
#: (取り出す: the cookware it came out of stays the one in use), ``within`` the container the food is in (広げる,
#: 寄せる: food from elsewhere goes into the cookware in use; food already there is moved inside it, which no motion
#: of the library does: refused, the food stays where it is).
TRANSFER_SENSES = ("into", "out", "aside", "within")
#: How much of a food a task moves (portions.tsv): ``part`` leaves the rest in its container, ``rest`` takes what is
#: left; the side of the food word the pattern is read on.
PORTIONS = ("part", "rest")
PORTION_SIDES = ("before", "after")


def planning_table(name: str, vocab_dir: pathlib.Path | None = None) -> tuple[dict[str, str], ...]:
    """The rows of ``vocab/planning/<name>`` as dicts by column (VocabularyError naming file and line: E202 a
    malformed table, vocab_tables.py; E225 a bad cell)."""
    directory = pathlib.Path(vocab_dir) if vocab_dir is not None else default_vocab_dir()
    path = directory / "planning" / name
    if not path.is_file() and vocab_dir is None:
        path = REPOSITORY_ROOT / "vocab" / "planning" / name  # another E..V database without planning tables
    return _read_planning_table(str(path), PLANNING_TABLES[name])


@functools.lru_cache(maxsize=None)
def _read_planning_table(path: str, columns: tuple[str, ...]) -> tuple[dict[str, str], ...]:
    rows: list[dict[str, str]] = []
    for table_row in read_table(path, columns).rows:  # E202: unreadable, header, number of cells
        number, line = table_row.line, table_row.text
        empty = next((index for index, cell in enumerate(table_row.cells) if not cell), None)
        if empty is not None:
            raise VocabularyError(f"column {empty + 1} ({columns[empty]}) is empty; a row needs {len(columns)} "
                                  f"non-empty cells ({', '.join(columns)})", path=path, line=number, code="E225")
        row = dict(zip(columns, table_row.cells))
        if "pattern" in row:
            try:
                re.compile(row["pattern"])
            except re.error as error:
                raise VocabularyError(f"pattern {row['pattern']!r} is not a regular expression: {error}",
                                      path=path, line=number, code="E225") from None
        if "work" in row and (row["work"] not in TOOL_WORKS or not row["count"].isdigit() or int(row["count"]) < 1
                              or row["operation"] not in TOOL_WORK_OPERATIONS):
            raise VocabularyError(f"work must be {' or '.join(TOOL_WORKS)}, count a positive whole number and operation "
                                  f"one of {', '.join(sorted(TOOL_WORK_OPERATIONS))} in {line!r}", path=path,
                                  line=number, code="E225")
        if "way" in row and row["way"] not in ("spout", "slide", "none"):  # emptying.tsv (planning/emptying.py WAYS)
            raise VocabularyError(f"way must be spout, slide or none in {line!r}", path=path, line=number, code="E225")
        if "portion" in row:
            if row["portion"] not in PORTIONS or row["side"] not in PORTION_SIDES:
                raise VocabularyError(f"side must be {' or '.join(PORTION_SIDES)} and portion {' or '.join(PORTIONS)}"
                                      f" in {line!r}", path=path, line=number, code="E225")
        if row.get("where", "any") not in TOOL_PLACES and not row.get("where", "").startswith(TOOL_FROM_PREFIX):
            raise VocabularyError(f"where must be {' or '.join(TOOL_PLACES)} in {line!r}", path=path, line=number,
                                  code="E225")
        if "groups" in row and not re.fullmatch(r"\d\d(\|\d\d)*", row["groups"]):
            raise VocabularyError(f"groups must be MEXT food group numbers (06|02) in {line!r}", path=path, line=number,
                                  code="E225")
        if row.get("part", "solid") not in CONTENT_PARTS:
            raise VocabularyError(f"part must be {' or '.join(CONTENT_PARTS)} in {line!r}", path=path, line=number,
                                  code="E225")
        if row.get("sense", "on") not in COVER_SENSES + TRANSFER_SENSES or \
                row.get("type", "E") not in (("E", "U", "T") if "model" in columns else ("E", "U")):
            raise VocabularyError(f"unknown sense or type in {line!r}", path=path, line=number, code="E225")
        rows.append(row)
    return tuple(rows)


def food_portion(sentence: str, start: int, surface: str) -> str | None:
    """``part`` or ``rest`` when the words beside the food written ``surface`` at offset ``start`` of ``sentence``
    say how much of it is used (卵の2/3, 残りのバター: vocab/planning/portions.tsv; after the word wins), else None."""
    before, after = sentence[:start], sentence[start + len(surface):]
    found = {}
    for row in planning_table("portions.tsv"):
        text = before if row["side"] == "before" else after
        if row["side"] not in found and re.search(row["pattern"], text):
            found[row["side"]] = row["portion"]
    return found.get("after") or found.get("before")


def _indexed_tasks(analysis: RecipeAnalysis):
    """(step, task index in the step, task) of every kept task, as :func:`resolve_recipe` numbers them."""
    for step in analysis.steps:
        for index, task in enumerate(step.tasks):
            yield step.n, index, task


def _kept_sentences(analysis: RecipeAnalysis):
    """(step, task index in the step of the sentence's first task, sentence) of every kept sentence, its tasks
    numbered as :func:`_indexed_tasks` numbers them."""
    for step in analysis.steps:
        index = 0
        for sentence in step.sentences:
            if sentence.excluded is None:
                yield step.n, index, sentence
                index += len(sentence.tasks)


def _covered_later(analysis: RecipeAnalysis) -> tuple[tuple[int, int], ...]:
    """(step, task index) of the tasks a later 蓋をする covers after: one later in their step, or the next step's
    first task when only heater changes and waits naming no food come between (「残りの溶き卵を回し入れ、火を止める。」
    「蓋をして30秒ほど蒸らす」: the lid goes on there, not back on after the pour)."""
    def covers(task) -> bool:
        return task.operation in COVER_OPERATIONS and cover_sense(_verb(task)) == "on"

    steps = list(analysis.steps)
    found = []
    for k, step in enumerate(steps):
        following = steps[k + 1].tasks[:1] if k + 1 < len(steps) else ()
        for index in range(len(step.tasks)):
            rest = step.tasks[index + 1:]
            if any(covers(t) for t in rest) or (
                    following and covers(following[0])
                    and all(t.operation in HEATER_OPERATIONS | WAIT_OPERATIONS and not t.of_type(CodeType.A, CodeType.F)
                            for t in rest)):
                found.append((step.n, index))
    return tuple(found)


def _collective_tasks(analysis: RecipeAnalysis) -> tuple[tuple[int, int], ...]:
    """(step, task index) of the tasks in a sentence that names the ingredients together (規定量, 材料をすべて:
    vocab/planning/collective_words.tsv)."""
    patterns = [re.compile(row["pattern"]) for row in planning_table("collective_words.tsv")]
    found = []
    for n, first, sentence in _kept_sentences(analysis):
        if any(p.search(sentence.text) for p in patterns):
            found.extend((n, first + k) for k in range(len(sentence.tasks)))
    return tuple(found)


def _parallel_steps(analysis: RecipeAnalysis) -> tuple[int, ...]:
    """The steps whose first kept sentence starts with a cue that they are done meanwhile (煮込んでいる間に:
    vocab/planning/parallel_cues.tsv)."""
    patterns = [re.compile(row["pattern"]) for row in planning_table("parallel_cues.tsv")]
    steps = []
    for step in analysis.steps:
        first = next((s for s in step.sentences if s.excluded is None), None)
        if first is not None and any(p.search(first.text) for p in patterns):
            steps.append(step.n)
    return tuple(steps)


#: Operations done in cookware on a heater (炒める is mixing in a heated pan: 「油を敷いて炒める」 oils the pan).
_ON_A_HEATER = HEATER_OPERATIONS | {"stir_fry"}


def _upcoming_heater_operations(analysis: RecipeAnalysis) -> tuple[tuple[tuple[int, int], str], ...]:
    """((step, index), operation) for each task followed later in its sentence by a heater operation naming no
    cookware: the first such operation (「塩を加えた熱湯でゆでる」: the salt goes where the parboiling happens)."""
    found = []
    for n, first, sentence in _kept_sentences(analysis):
        tasks = sentence.tasks
        for k in range(len(tasks)):
            later = next((t.operation for t in tasks[k + 1:] if t.operation in _ON_A_HEATER
                          and implied_cookware(t.operation) is not None and not t.of_type(CodeType.E, CodeType.U)),
                         None)
            if later is not None:
                found.append(((n, first + k), later))
    return tuple(found)


#: Operations that put a seasoning they name into something (a heater operation puts in the oil it heats).
_PUTTING_IN = MOVING_OPERATIONS | SEASONING_OPERATIONS | (HEATER_OPERATIONS - {"heat_off"})


def _seasonings_put_in_twice(analysis: RecipeAnalysis, ingredient_of) -> tuple[str, ...]:
    """The seasonings (A codes: oil, water, salt) that two or more tasks put in (フライパンに油をひき…再び油をひく,
    塩をふる twice): the ingredient list gives their total, so each task takes part of it and the rest stays in its
    container for the next (a food, F, named again is the same food referred to again, not a second portion)."""
    counts: dict[str, int] = {}
    for _, task in analysis.tasks:
        if task.operation not in _PUTTING_IN:
            continue
        named = {ingredient_of(c) for c in task.of_type(CodeType.A)
                 if c.ref is None and not c.word.startswith("@") and c.role != Role.TARGET}
        for name in named:
            counts[name] = counts.get(name, 0) + 1
    return tuple(name for name, n in counts.items() if n >= 2)


def _stirred_then_put_in(analysis: RecipeAnalysis) -> tuple[tuple[int, int], ...]:
    """(step, task index) of each mix followed in its sentence by an add or pour naming no food and no container
    (「水溶き片栗粉をもう一度混ぜてから回し入れる」, 「Aを混ぜてから加える」), or naming only a container after a mix that
    names its foods (「卵をよく溶いて、マグに入れる」): what is mixed is stirred where it is, then put in by that next
    task."""
    found = []
    for n, first, sentence in _kept_sentences(analysis):
        tasks = sentence.tasks
        for k in range(len(tasks) - 1):
            later = tasks[k + 1]
            # 「卵をよく溶いて、半分だけマグに入れる」: a mix naming its foods, then a put-in naming only where
            if tasks[k].operation == "mix" and later.operation in MOVING_OPERATIONS \
                    and not later.of_type(CodeType.A, CodeType.F) \
                    and (not later.of_type(CodeType.E, CodeType.U) or tasks[k].of_type(CodeType.A, CodeType.F)):
                found.append((n, first + k))
    return tuple(found)


def _container_refs(analysis: RecipeAnalysis) -> tuple[tuple[int, int, int], ...]:
    """(step, task index, code offset) of each step reference that names the container after it, not a food
    (「1の鍋に加える」, 「4のフライパンに」: spec section 3a rule 10, a container named with a reference is the
    container's own code plus F:@N): a bare @N code followed by の and an E/U code of the same task."""
    found = []
    for n, first, sentence in _kept_sentences(analysis):
        for k, task in enumerate(sentence.tasks):
            containers = {c.start for c in task.of_type(CodeType.E, CodeType.U)}
            for code in task.of_type(CodeType.F, CodeType.A):
                if not code.word.startswith("@"):
                    continue
                end = code.start + len(code.surface)
                if sentence.text[end:end + 1] == "の" and end + 1 in containers:
                    found.append((n, first + k, code.start))
    return tuple(found)


def _verb(task: Task) -> str | None:
    """The V headword of ``task`` (None when it has no verb)."""
    return task.verb.word if task.verb is not None else None


def _code_portions(analysis: RecipeAnalysis) -> tuple[tuple[tuple[int, int, int, str], str], ...]:
    """((step, task index in the step, code offset, word), portion) for every food code with a portion word."""
    portions = []
    for n, first, sentence in _kept_sentences(analysis):
        for k, task in enumerate(sentence.tasks):
            for code in task.of_type(CodeType.A, CodeType.F):
                portion = food_portion(sentence.text, code.start, code.surface)
                if portion is not None:
                    portions.append(((n, first + k, code.start, code.word), portion))
    return tuple(portions)


def implied_cookware(operation: str) -> tuple[str, str] | None:
    """(code type, headword) of the cookware ``operation`` implies when a recipe names none (「豚肉を炒める」 happens
    in a frying pan; vocab/planning/implied_cookware.tsv), or None."""
    for row in planning_table("implied_cookware.tsv"):
        if row["operation"] == operation:
            return row["type"], row["word"]
    return None


def is_appliance(word: str) -> bool:
    """Whether the E headword ``word`` is a closed appliance the robot does not load (vocab/planning/appliances.tsv:
    オーブン, 電子レンジ, 冷蔵庫): a task in it is a person's, during cooking."""
    return any(row["word"] == word for row in planning_table("appliances.tsv"))


def cover_sense(verb: str | None) -> str:
    """What the cover verb ``verb`` (a V headword) does with a lid: on, off, or none (no lid: film, a weight)."""
    for row in planning_table("cover_senses.tsv"):
        if row["verb"] == verb:
            return row["sense"]
    return "none"


def planned_model(code_type: str, word: str, model: str) -> str:
    """The model URL realising an E/U/T row: its own ``model`` column, else vocab/planning/models.tsv's
    (菜箸: tongs), else ``model`` as it was (``-`` or empty: none)."""
    if model and model != "-":
        return model
    for row in planning_table("models.tsv"):
        if row["type"] == code_type and row["word"] == word:
            return f"package://kitchen_planner/{row['model']}.sdf"
    for row in planning_table("sheets.tsv") if code_type == "U" else ():  # a sheet: the container it lines
        if row["word"] == word:
            return f"package://kitchen_planner/{row['lines']}.sdf"
    return model


def transfer_sense(verb: str | None) -> str | None:
    """Where the transfer verb ``verb`` puts food when no destination is named: into, out, or None (not listed)."""
    for row in planning_table("transfer_senses.tsv"):
        if row["verb"] == verb:
            return row["sense"]
    return None


def lid_models_for(container_model: str) -> tuple[str, ...]:
    """The lid models that fit a container model (vocab/planning/lids.tsv)."""
    return tuple(row["lid"] for row in planning_table("lids.tsv") if row["container"] == container_model)

#: Heat level set when a heater operation names none and the heater is off.
DEFAULT_HEAT = "medium"
#: Heat a heater operation sets when it names none (heat_off turns it off).
DEFAULT_HEAT_BY_OPERATION = {"heat_off": "off"}

#: Where a default tool row applies (default_tools.tsv): anywhere, in cookware on a heater, or (``from:<model>``)
#: taking food out of a container of that model (from a deep pot, food is served with a ladle: a turner's blade
#: does not reach its floor and a full pot is not carried over the plate).
TOOL_PLACES = ("any", "heater")
TOOL_FROM_PREFIX = "from:"


def default_tool_word(operation: str, on_heater: bool = False) -> str | None:
    """The T word of the tool ``operation`` uses when the recipe names none (vocab/planning/default_tools.tsv: flip
    フライ返し; mix 泡立て器, in cookware on a heater フライ返し), or None."""
    rows = planning_table("default_tools.tsv")
    for place in (("heater", "any") if on_heater else ("any",)):
        for row in rows:
            if row["operation"] == operation and row["where"] == place:
                return row["word"]
    return None


def serving_tool_word(operation: str, source_model: str) -> str | None:
    """The T word of the tool ``operation`` takes food out of a container of model ``source_model`` with
    (default_tools.tsv ``from:<model>`` rows: from a pot, the ladle), or None."""
    for row in planning_table("default_tools.tsv"):
        if row["operation"] == operation and row["where"] == f"{TOOL_FROM_PREFIX}{source_model}":
            return row["word"]
    return None


@dataclass(frozen=True)
class PortionedTask(ResolvedTask):
    """An executable task that moves only part of some foods (``parts``): the rest stays in its source."""

    parts: tuple[str, ...] = ()


def parts_of(task: ResolvedTask) -> tuple[str, ...]:
    """The foods ``task`` moves only part of (empty for most tasks)."""
    return getattr(task, "parts", ())


@dataclass(frozen=True)
class LiddedTask(PortionedTask):
    """An executable task that moves lids: ``lid_off`` (lid, container) pairs come off first (the task works in
    a covered container; 蓋を取る), ``lid_on`` pairs go on after it (蓋をする)."""

    lid_off: tuple[tuple[str, str], ...] = ()
    lid_on: tuple[tuple[str, str], ...] = ()


def lid_moves(task: ResolvedTask) -> tuple[tuple[tuple[str, str], ...], tuple[tuple[str, str], ...]]:
    """(lid_off, lid_on) of a task (both empty for a task that moves no lid)."""
    return (getattr(task, "lid_off", ()), getattr(task, "lid_on", ()))


def content_part(word: str) -> str | None:
    """``solid`` or ``liquid`` when the F headword ``word`` names that part of a cooked dish (具材; 煮汁, スープ:
    vocab/planning/content_parts.tsv), else None."""
    return _column_of("content_parts.tsv", word, "part")


def whole_of(word: str) -> str | None:
    """The headword of the food ``word`` (an F headword) is a part of (卵白: 卵, 梅肉: 梅干し:
    vocab/planning/food_wholes.tsv), else None."""
    return _column_of("food_wholes.tsv", word, "whole")


def category_groups(word: str) -> frozenset[str]:
    """The MEXT food groups the F headword ``word`` names as a kind of food (野菜: 06, きのこ: 08:
    vocab/planning/food_categories.tsv), else an empty set."""
    groups = _column_of("food_categories.tsv", word, "groups")
    return frozenset(groups.split("|")) if groups else frozenset()


@functools.lru_cache(maxsize=None)
def _food_groups() -> dict[str, str]:
    """Each F headword and written form -> the MEXT food group of its row (the source column's "MEXT 06153")."""
    groups: dict[str, str] = {}
    for entry in load_tables(None, (CodeType.F,))[CodeType.F]:
        match = re.search(r"MEXT (\d\d)\d{3}", entry.attribute("source") or "")
        if match:
            for form in (entry.word, *entry.variants):
                groups.setdefault(form, match.group(1))
    return groups


def food_group(name: str) -> str | None:
    """The MEXT food group of the ingredient ``name`` (compared also without its bracketed notes), else None."""
    groups = _food_groups()
    return groups.get(name) or groups.get(_without_notes(name))


def _column_of(table: str, word: str, column: str) -> str | None:
    """``column`` of the first row of the planning table ``table`` whose word is ``word``, else None."""
    return next((row[column] for row in planning_table(table) if row["word"] == word), None)


def _liquid_poured_after(analysis: RecipeAnalysis) -> tuple[tuple[int, int], ...]:
    """(step, task index) of each transfer followed later in its step by a pour or add of a word naming the liquid
    (「器に盛り、煮汁をかける」): the serving takes the solid pieces, the liquid is poured over them after."""
    found = []
    for step in analysis.steps:
        tasks = step.tasks
        for k, task in enumerate(tasks):
            if task.operation in TRANSFER_OPERATIONS and any(
                    later.operation in MOVING_OPERATIONS
                    and any(content_part(c.word) == "liquid" for c in later.of_type(CodeType.F))
                    for later in tasks[k + 1:]):
                found.append((step.n, k))
    return tuple(found)


def drained_liquid(food: str) -> bool:
    """Whether ``food`` (an ingredient name or headword) is a liquid that draining pours away (湯を切る, 水気を切る:
    vocab/planning/drained_liquids.tsv), compared without its bracketed notes."""
    return any(row["word"] in (food, _without_notes(food)) for row in planning_table("drained_liquids.tsv"))


@dataclass(frozen=True)
class DrainedTask(ResolvedTask):
    """A drain the robot does not do (planning/drain.py: no colander in its bowl, food not in a pot), done by a person
    during cooking: ``drained`` lists the (container, liquid) pairs it pours away, which the tracked state leaves out
    after it (the pasta goes on, its boiling water does not)."""

    drained: tuple[tuple[str, str], ...] = ()
    out: tuple[tuple[str, str, str], ...] = ()  # (container, food, home): drained into a colander, waiting at home


@dataclass(frozen=True)
class PrerequisiteTask(ResolvedTask):
    """A task without a motion that a person does before cooking starts (the paper's prerequisites).

    It acts only on ingredients still in their containers (``sources``); ``reason`` is its line of the
    mise-en-place checklist.  ``executable`` is False: the robot does not do it.
    """


@dataclass(frozen=True)
class InApplianceTask(ResolvedTask):
    """A person's task in a closed appliance the robot does not load (炊飯器に米を入れ、◎を加えて…炊く): ``appliance`` is
    its word; ``putting_in`` marks the task that put food into it (the appliance in use after it)."""

    appliance: str = ""
    putting_in: bool = False


@dataclass(frozen=True)
class InAppliancePrerequisite(PrerequisiteTask):
    """:class:`InApplianceTask` done before cooking starts (its food raw): a line of the mise-en-place."""

    appliance: str = ""
    putting_in: bool = False


def is_prerequisite(task: ResolvedTask) -> bool:
    """Whether ``task`` is done by a person before cooking starts."""
    return isinstance(task, PrerequisiteTask)


# --------------------------------------------------------------------------
# The vocabulary's E/U/T rows (word -> id, model).  Switches to kitchen_planner.analysis.vocabulary
# when the lead's loader is there.


@dataclass(frozen=True)
class _CookwareRow:
    code_type: str
    id: int
    word: str
    variants: tuple[str, ...]
    model: str | None
    heat: bool
    grab: bool


def _load_cookware_rows(vocab_dir: pathlib.Path | None = None) -> tuple[_CookwareRow, ...]:
    """The E, U and T rows of the motion code database (validated; E2xx errors propagate)."""
    tables = load_tables(vocab_dir, (CodeType.E, CodeType.U, CodeType.T))
    rows: list[_CookwareRow] = []
    for code_type in (CodeType.E, CodeType.U, CodeType.T):
        for entry in tables[code_type]:
            model = planned_model(code_type.value, entry.word, entry.attribute("model").strip())
            rows.append(_CookwareRow(code_type.value, entry.id, entry.word, tuple(entry.variants),
                                     model if model and model != "-" else None,
                                     entry.attribute("heat") == "yes", entry.attribute("grab") == "yes"))
    return tuple(rows)


# --------------------------------------------------------------------------


@dataclass(frozen=True)
class ObjectDatabase:
    """The object database: objects plus the planning state that resolution needs.

    ``current_container`` is the last container something was put into,
    ``step_results`` maps a step number to the container holding its result,
    ``ingredient_codes`` maps each recipe ingredient to its code (``F0``),
    ``missing_ingredients`` lists ingredients the layout has no bowl for,
    ``model_names`` maps each object to its model's stem (``turner``), and
    ``prerequisites`` lists the tasks done by a person before cooking starts
    (step, task index, checklist line), as :meth:`apply` recorded them, and
    ``skipped_steps`` the steps with a task the robot could not do.
    """

    objects: tuple[ObjectState, ...]
    current_container: str | None = None
    previous_container: str | None = None  # the container in use before the current one (the dish a sauce goes on)
    homes: tuple[tuple[str, str], ...] = ()  # (food, the ingredient container it started in)
    drained_out: tuple[int, int, tuple[tuple[str, str], ...]] | None = None  # (step, index, (food, home)) of the last
    # drain into a colander: the food waits at home for the next task (「ザルで湯を切り、フライパンに加える」)
    step_results: tuple[tuple[int, str], ...] = ()
    ingredient_codes: tuple[tuple[str, str], ...] = ()
    missing_ingredients: tuple[str, ...] = ()
    cookware_rows: tuple[_CookwareRow, ...] = field(default=(), repr=False, compare=False)
    model_names: tuple[tuple[str, str], ...] = ()
    prerequisites: tuple[tuple[int, int, str], ...] = ()
    prerequisite_pairs: tuple[tuple[tuple[str, str], ...], ...] = ()
    skipped_steps: tuple[int, ...] = ()
    lids_on: tuple[tuple[str, str], ...] = ()  # (lid, the container it covers)
    code_portions: tuple[tuple[tuple[int, int, int, str], str], ...] = ()  # food codes with a portion word
    in_parts: tuple[str, ...] = ()  # foods used in parts: a task calls the rest of them (残りの X), or a seasoning
    # two tasks put in (油をひく twice: the list's amount is the total)
    partial: tuple[tuple[str, str], ...] = ()  # (food, the container holding the rest of it after a part moved)
    set_aside: tuple[tuple[int, int], ...] = ()  # (step, task index) of the transfers that set food aside (取り出す)
    collective: tuple[tuple[int, int], ...] = ()  # (step, task index) of tasks whose sentence names every ingredient
    unlisted: tuple[str, ...] = ()  # ingredients only the steps name (水, 油), not in the recipe's list
    parallel_steps: tuple[int, ...] = ()  # steps done while the previous cooking goes on (煮込んでいる間に)
    busy: str | None = None  # the cookware cooking on while a parallel step uses other cookware
    lined: tuple[str, ...] = ()  # containers a sheet was laid in (planning/sheets.py): food put nowhere goes there
    upcoming: tuple[tuple[tuple[int, int], str], ...] = ()  # ((step, index), the step's next heater operation)
    covered_later: tuple[tuple[int, int], ...] = ()  # (step, index) of tasks a later 蓋をする of their step follows
    container_refs: tuple[tuple[int, int, int], ...] = ()  # (step, index, offset) of @N codes naming a container (2の鍋)
    stirred_first: tuple[tuple[int, int], ...] = ()  # (step, index) of mixes the next task puts in (混ぜてから回し入れる)
    stirred: tuple[int, int, str] | None = None  # (step, index, container) of the last such mix, in its own container
    liquid_after: tuple[tuple[int, int], ...] = ()  # (step, index) of servings whose liquid is poured after them
    grouped_entries: tuple[tuple[str, str, tuple[str, ...]], ...] = ()  # (kitchen name, listed name, groups) of the
    # lines of a name listed in several groups (listed_entries)
    product_words: tuple[tuple[tuple[int, int], tuple[str, ...]], ...] = ()  # ((step, index), the words naming a
    # food the list does not, 生地 or ハンバーグ, that the task moves)
    products: tuple[tuple[str, str], ...] = ()  # (such a word, the container a task last moved the food it names to)
    named_before: tuple[tuple[tuple[int, int], tuple[str, ...]], ...] = ()  # ((step, index), foods) of transfers
    # naming no food whose sentence named foods in an earlier task (ししとうも…焼いて、焼けたら先に取り出し)
    waiting: tuple[str, ...] = ()  # foods a person put back, cooked, into an ingredient's container (drained, taken
    # into cold water): what is done to them is during cooking (not the raw foods sharing that container)
    person_worked: tuple[int, tuple[tuple[str, str], ...]] | None = None  # (step, (food, container)) of the latest
    # task a person did during cooking on food (ちぎる of the tofu out of the microwave)
    appliance_in_use: tuple[str, bool] | None = None  # (word, cooked) of the closed appliance a person put food
    # into (炊飯器に米を入れる): tasks naming no other container work in it; cooked after a heater task in it
    appliance_foods: tuple[str, ...] = ()  # the foods put into it
    noted_entries: tuple[tuple[str, str, tuple[str, ...]], ...] = ()  # (kitchen name, listed name, groups) of the
    # lines listing again, with a note, a food listed plainly too (水 and 水（片栗粉用）)
    mixed_in: tuple[tuple[int, str], ...] = ()  # (step, container) of the robot's mixes, oldest first: a product word
    # (ドレッシング) names the mixture made earlier in its step after a serving made the plate the step's result

    # ---------------------------------------------------------------- building

    @classmethod
    def from_layout(cls, layout: "Layout", analysis: RecipeAnalysis,
                    vocab_dir: pathlib.Path | None = None) -> "ObjectDatabase":
        """Cookware and tools from the layout; the recipe's ingredients in its ingredient containers.

        The ingredients are the recipe's list plus the seasonings (A codes) its steps name that the
        list leaves out (水, 油).  A container's ``# contents:`` comment says what it holds; without
        them, each ingredient has its own container in recipe order when there are enough, else each
        group of ingredients that leave their containers together (:func:`ingredient_groups`) shares one.
        """
        rows = _load_cookware_rows(vocab_dir)
        ingredient_types = _ingredient_types(analysis)
        objects: list[ObjectState] = []
        ingredient_bowls = [o for o in layout.objects if o.role == "ingredient_bowl"]
        for placed in layout.objects:
            if placed.role in ("robot", "table", "ingredient_bowl"):
                continue
            code = _layout_code(placed, rows)
            objects.append(ObjectState(name=placed.name, code=code, code_type=placed.code_type or "",
                                       vocab_word=placed.vocab_word, pose=tuple(placed.pose), role=placed.role))
        names = kitchen_ingredients(analysis)
        entries = listed_entries(analysis)
        counters = {"A": 0, "F": 0}
        codes: list[tuple[str, str]] = []
        for name in names:
            code_type = ingredient_types.get(name, ingredient_types.get(_without_notes(name), "F"))
            codes.append((name, f"{code_type}{counters[code_type]}"))
            counters[code_type] += 1
        code_of = dict(codes)
        assignment = _assign_ingredients(layout, analysis, names, ingredient_bowls)
        placed_foods = {food for foods in assignment.values() for food in foods}
        for bowl in ingredient_bowls:
            foods = assignment.get(bowl.name, ())
            if not foods:  # an empty ingredient container takes no part in the recipe
                continue
            code = code_of.get(foods[0], "F")
            objects.append(ObjectState(name=bowl.name, code=code, code_type=code[:1], vocab_word=foods[0],
                                       pose=tuple(bowl.pose), role="ingredient_bowl", contents=tuple(foods)))
        missing = tuple(name for name in names if name not in placed_foods)
        model_names = tuple((o.name, o.model_name) for o in layout.objects)
        database = cls(objects=tuple(objects), ingredient_codes=tuple(codes), missing_ingredients=missing,
                       homes=tuple((food, bowl.name) for bowl in ingredient_bowls
                                   for food in assignment.get(bowl.name, ())),
                       cookware_rows=rows, model_names=model_names, code_portions=_code_portions(analysis),
                       set_aside=tuple((n, index) for n, index, task in _indexed_tasks(analysis)
                                       if task.operation == "transfer" and transfer_sense(_verb(task)) == "aside"),
                       collective=_collective_tasks(analysis), parallel_steps=_parallel_steps(analysis),
                       unlisted=tuple(n for n in names if n not in {e for e, _, _ in entries}),
                       grouped_entries=tuple(e for e in entries if sum(1 for o in entries if o[1] == e[1]) > 1),
                       noted_entries=tuple(e for e in entries if e[1] != _without_notes(e[1])
                                           and any(o[1] == _without_notes(e[1]) for o in entries)),
                       liquid_after=_liquid_poured_after(analysis),
                       product_words=_product_words(analysis, tuple(name for name, _, _ in entries)),
                       named_before=_named_before_transfers(analysis),
                       upcoming=_upcoming_heater_operations(analysis), container_refs=_container_refs(analysis),
                       stirred_first=_stirred_then_put_in(analysis),
                       covered_later=_covered_later(analysis))
        in_parts = tuple(dict.fromkeys(database.ingredient_named(word) for (_, _, _, word), portion
                                       in database.code_portions if portion == "rest"))
        in_parts += tuple(name for name in _seasonings_put_in_twice(analysis, database.ingredient_of)
                          if name not in in_parts)
        return replace(database, in_parts=in_parts)._with_supports()

    def _with_supports(self) -> "ObjectDatabase":
        heaters = [o for o in self.objects if o.role == "heater"]
        updated = []
        for obj in self.objects:
            support = None
            if obj.role != "heater" and obj.role in ("cookware",) and obj.code_type == "E":
                support = _nearest_heater(obj, heaters)
            updated.append(replace(obj, support=support))
        return replace(self, objects=tuple(updated))

    # ---------------------------------------------------------------- queries

    def object(self, name: str) -> ObjectState:
        for obj in self.objects:
            if obj.name == name:
                return obj
        raise KeyError(name)

    def find_word(self, code_type: str, word: str) -> ObjectState | None:
        """The object realising a vocabulary word: same headword, else the same model as the word's row."""
        for obj in self.objects:
            if obj.role != "ingredient_bowl" and obj.vocab_word == word:
                return obj
        row = self._row(code_type, word)
        if row is None or row.model is None:
            return None
        for obj in self.objects:
            if obj.role != "ingredient_bowl" and obj.code in self._codes_with_model(row.model):
                return obj
        return None

    def all_realising(self, code_type: str, word: str) -> tuple[ObjectState, ...]:
        """Every object realising a vocabulary word (:meth:`find_word`'s first), in layout order."""
        first = self.find_word(code_type, word)
        if first is None:
            return ()
        row = self._row(code_type, word)
        codes = self._codes_with_model(row.model) if row is not None and row.model else set()
        others = tuple(o for o in self.objects if o.name != first.name and o.role == first.role
                       and (o.vocab_word == first.vocab_word or o.code in codes)
                       and self.model_of(o.name) == self.model_of(first.name))
        return (first,) + others

    def is_a_coded(self, food: str) -> bool:
        """Whether the recipe's ingredient ``food`` is coded A (seasonings, oils, water and stock), not F."""
        return dict(self.ingredient_codes).get(food, "F").startswith("A")

    def holding(self, food: str) -> ObjectState | None:
        """The object whose contents include ``food`` (its ingredient bowl first)."""
        for obj in self.objects:
            if food in obj.contents and obj.role == "ingredient_bowl":
                return obj
        for obj in self.objects:
            if food in obj.contents:
                return obj
        return None

    def heater_for(self, name: str) -> ObjectState | None:
        """The heater that ``name`` stands on, or ``name`` itself when it is a heater."""
        obj = self.object(name)
        if obj.role == "heater":
            return obj
        if obj.support is not None:
            return self.object(obj.support)
        return None

    def latest_mixture(self, exclude: str | None = None) -> str | None:
        """The container other than ``exclude`` that last received a step's result and still holds food (not an
        ingredient container), or None."""
        for _, name in reversed(self.step_results):
            obj = self.object(name)
            if name != exclude and obj.contents and obj.role != "ingredient_bowl":
                return name
        return None

    def remainder_of(self, food: str) -> str | None:
        """The container holding the rest of ``food`` after part of it was moved out (None when none does)."""
        for name, container in reversed(self.partial):
            if name == food and food in self.object(container).contents:
                return container
        return None

    def lid_covering(self, container: str) -> str | None:
        """The lid on ``container`` (None when it is uncovered)."""
        return next((lid for lid, covered in self.lids_on if covered == container), None)

    def lid_for(self, container: str) -> ObjectState | None:
        """A lid of the kitchen that fits ``container`` (by model: vocab/planning/lids.tsv), free or on it."""
        fitting = lid_models_for(self.model_of(container))
        for obj in self.objects:
            if obj.role == "lid" and self.model_of(obj.name) in fitting:
                on = dict(self.lids_on).get(obj.name)
                if on in (None, container):
                    return obj
        return None

    def ingredient_named(self, word: str) -> str:
        """The ingredient a food word names: itself when listed, else the one listed name it is a short form
        of (豚肉 for 豚こま切れ肉, ひき肉 for 豚ひき肉: the listed name ends as it does and starts with it or with its
        first character; 餃子 is not 餃子の皮), else ``word``.  A listed name is compared without its bracketed
        notes (牛すね肉（カレー・シチュー用）: 牛肉; パセリ（みじん切り）: パセリ), and a compound's second part may
        begin voiced (合いびき肉: ひき肉, rendaku)."""
        names = tuple(name for name, _ in self.ingredient_codes)
        if word in names:
            return word
        return _listed_name(word, names) or word

    def ingredient_of(self, code, task_words: Iterable[str] = ()) -> str:
        """The ingredient a food code names: :meth:`ingredient_named`, except that a code written as a group's mark
        (「Bを加える」: surface ``B``) names that group's line of an ingredient listed in several groups (酒 in 【A】
        and 【B】: ``酒（B）``, :func:`listed_entries`), a word listed again with a note (水 and ``水（黒みつ用）``) names
        the noted line when written as that line's group mark or when the task names the food of its note
        (:meth:`noted_line`), and a word listed only as the first part of an の-phrase names that line (ぶり for
        ``ぶりのあら``, the one listed name so written)."""
        name = self.ingredient_named(code.word)
        noted = self.noted_line(name, code.surface, task_words)
        if noted is not None:
            return noted
        names = tuple(n for n, _ in self.ingredient_codes)
        if name not in names and code.surface:
            phrased = [n for n in names for form in dict.fromkeys((code.surface, code.word))
                       if _without_notes(n).startswith(form + "の") and len(_without_notes(n)) > len(form) + 1]
            if len(set(phrased)) == 1:
                name = phrased[0]
        for entry, listed, groups in self.grouped_entries:
            if code.surface in groups and (listed == name or _without_notes(listed) == _without_notes(name)):
                return entry
        return name

    def noted_line(self, name: str, surface: str, task_words: Iterable[str]) -> str | None:
        """The other listed line of the food ``name`` written with a note (水 and ``水（片栗粉用）``, ``水（黒みつ用）``):
        the one line in the group the code's ``surface`` marks (「Aを入れ」 with 【A】 黒砂糖, 水（黒みつ用）), else the
        one line whose note names a food the task also names (``task_words``: 「片栗粉を水で溶く」: 水（片栗粉用）),
        else None (the plain line)."""
        base = _without_notes(name)
        lines = [(entry, groups) for entry, listed, groups in self.noted_entries
                 if entry != name and _without_notes(listed) == base]
        if not lines:
            return None
        in_group = [entry for entry, groups in lines if surface and surface in groups]
        if len(in_group) == 1:
            return in_group[0]
        words = {w for w in task_words if w and w != base}
        for_food = [entry for entry, _ in lines if _note_food(entry) in words]
        return for_food[0] if len(for_food) == 1 else None

    def step_result(self, step: int) -> str | None:
        for n, name in self.step_results:
            if n == step:
                return name
        return None

    def prerequisite_containers(self, step: int) -> frozenset[str]:
        """The containers a person's preparations of step ``step`` left their results in."""
        return frozenset(source for (n, _, _), pairs in zip(self.prerequisites, self.prerequisite_pairs)
                         if n == step for _, source in pairs)

    def step_result_containers(self, step: int) -> tuple[str, ...]:
        """Every container holding a result of step ``step`` (several after a mise-en-place step)."""
        return tuple(name for n, name in self.step_results if n == step)

    def default_tool_for(self, operation: str) -> ObjectState | None:
        """The tool an operation uses when the recipe names none (flip: the turner), if the kitchen has it."""
        word = default_tool_word(operation)
        return self.find_word("T", word) if word else None

    def model_of(self, name: str) -> str:
        """The stem of the model realising object ``name`` (``""`` when unknown)."""
        return dict(self.model_names).get(name, "")

    def code_of(self, name: str) -> str:
        return self.object(name).code

    def held_object(self) -> ObjectState | None:
        for obj in self.objects:
            if obj.held:
                return obj
        return None

    def _row(self, code_type: str, word: str) -> _CookwareRow | None:
        for row in self.cookware_rows:
            if row.code_type == code_type and (row.word == word or word in row.variants):
                return row
        return None

    def _codes_with_model(self, model: str) -> set[str]:
        return {f"{row.code_type}{row.id}" for row in self.cookware_rows if row.model == model}

    # ---------------------------------------------------------------- pure updates

    def _replace_object(self, name: str, **changes) -> "ObjectDatabase":
        found = False
        updated = []
        for obj in self.objects:
            if obj.name == name:
                obj = replace(obj, **changes)
                found = True
            updated.append(obj)
        if not found:
            raise KeyError(name)
        return replace(self, objects=tuple(updated))

    def grab(self, name: str, grasp: str = "grasp") -> "ObjectDatabase":
        """The robot holds ``name`` by its ``grasp`` frame."""
        return self._replace_object(name, held=True, grasp=grasp, last_operation="grab")

    def release(self, name: str, pose: Pose | None = None) -> "ObjectDatabase":
        """The robot puts ``name`` down at ``pose`` (default: where it was)."""
        obj = self.object(name)
        return self._replace_object(name, held=False, grasp=None, last_operation="release",
                                    pose=tuple(pose) if pose is not None else obj.pose)

    def move_contents(self, sources: Iterable[str], target: str, foods: Iterable[str],
                      operation: str, parts: Iterable[str] = ()) -> "ObjectDatabase":
        """Move ``foods`` out of ``sources`` into ``target``; of the foods in ``parts`` only some moves: the rest
        stays in its source (recorded in ``partial``)."""
        foods, parts = tuple(foods), frozenset(parts)
        database = self
        moved: list[str] = []
        for source in sources:
            obj = database.object(source)
            leaving = tuple(f for f in obj.contents if f in foods) or obj.contents
            moved.extend(f for f in leaving if f not in moved)
            staying = tuple(f for f in obj.contents if f not in leaving or f in parts)
            partial = tuple(p for p in database.partial if not (p[1] == source and p[0] in leaving))
            partial += tuple((f, source) for f in leaving if f in parts)
            database = replace(database._replace_object(source, contents=staying, last_operation=operation),
                               partial=partial)
        target_obj = database.object(target)
        contents = target_obj.contents + tuple(f for f in moved if f not in target_obj.contents)
        return database._replace_object(target, contents=contents, last_operation=operation)

    def set_heat(self, heater: str, heat: str) -> "ObjectDatabase":
        return self._replace_object(heater, heat=heat, last_operation="change")

    def mark(self, name: str, operation: str) -> "ObjectDatabase":
        return self._replace_object(name, last_operation=operation)

    def with_current(self, container: str | None, step: int | None = None) -> "ObjectDatabase":
        results = self.step_results
        if step is not None and container is not None:
            results = tuple((n, c) for n, c in results if n != step) + ((step, container),)
        previous = self.previous_container
        if container != self.current_container and self.current_container is not None:
            previous = self.current_container
        return replace(self, current_container=container, step_results=results, previous_container=previous)

    # ---------------------------------------------------------------- resolution

    def resolve(self, step: int, index: int, task: Task) -> ResolvedTask:
        """Name every object ``task`` needs, filling in what the recipe omits."""
        return _Resolver(self.entering(step), step, index, task).resolve()

    def entering(self, step: int) -> "ObjectDatabase":
        """The database as step ``step`` starts: a step done meanwhile (parallel_cues.tsv) leaves the cookware in
        use cooking (``busy``: its tasks use other cookware); the first step after it works in that cookware
        again.  Unchanged within a step."""
        if step in self.parallel_steps:
            current = self.current_container
            if self.busy is None and current is not None and self.object(current).contents \
                    and self.object(current).role != "ingredient_bowl" and self.heater_for(current) is not None:
                return replace(self, busy=current, current_container=None)
            return self
        if self.busy is not None:
            return replace(self, current_container=self.busy, busy=None)
        return self

    def apply(self, resolved: ResolvedTask) -> "ObjectDatabase":
        """The database after ``resolved`` was carried out (contents, heat, last operation, current container)."""
        self = self.entering(resolved.step)._appliance_after(resolved)
        if isinstance(resolved, PrerequisiteTask):
            lined = getattr(resolved, "lined", "")  # a sheet laid (planning/sheets.py): the lined container is in use
            database = self._after_prerequisite(resolved)
            return replace(database, current_container=lined, lined=database.lined + (lined,)) if lined else database
        if not resolved.executable:
            database = self
            if resolved.foods and resolved.sources:
                database = replace(database, person_worked=(resolved.step, tuple(
                    (f, c) for c in resolved.sources for f in resolved.foods if f in self.object(c).contents)))
            if resolved.target is not None and resolved.target != self.current_container:
                database = replace(database, current_container=resolved.target)  # the container it names is in use
            for container, liquid in getattr(resolved, "drained", ()):  # a person drained it: the liquid is gone
                obj = database.object(container)
                database = database._replace_object(container, contents=tuple(f for f in obj.contents if f != liquid))
            for container, food, home in getattr(resolved, "out", ()):  # drained into a colander: it waits at home
                database = database.move_contents((container,), home, (food,), WAITING)
                database = replace(database, waiting=database.waiting + (food,))
            if getattr(resolved, "out", ()):
                database = replace(database, drained_out=(resolved.step, resolved.index,
                                                          tuple((food, home) for _, food, home in resolved.out)))
            if resolved.step in self.skipped_steps:
                return database
            return replace(database, skipped_steps=self.skipped_steps + (resolved.step,))
        op = resolved.operation
        lid_off, lid_on = lid_moves(resolved)
        database = self
        if lid_off or lid_on:
            lids = tuple(pair for pair in self.lids_on if pair not in lid_off) + lid_on
            database = replace(database, lids_on=lids)
            for lid, _ in lid_off + lid_on:
                database = database.mark(lid, op)
        if resolved.heat is not None and resolved.heater is not None:
            database = database.set_heat(resolved.heater, resolved.heat)
        if op == "drain":  # planning/drain.py: the food in the colander, the liquid gone
            from kitchen_planner.planning.drain import applied

            return applied(database, resolved)
        if resolved.sources and (op in MIXING_OPERATIONS or op in HEATER_OPERATIONS):
            database = database.move_contents(resolved.sources, resolved.target, resolved.foods, op, parts_of(resolved))
        if op in MOVING_OPERATIONS or op in TRANSFER_OPERATIONS or op in SEASONING_OPERATIONS:
            database = database.move_contents(resolved.sources, resolved.target, resolved.foods, op, parts_of(resolved))
            words = dict(self.product_words).get((resolved.step, resolved.index), ())
            if words and resolved.target is not None:  # 「ハンバーグを器に盛る」: ハンバーグ now names the food on the plate
                database = replace(database, products=tuple(p for p in database.products if p[0] not in words)
                                   + tuple((word, resolved.target) for word in words))
            if resolved.tool:
                database = database.mark(resolved.tool, op)
            database = database.with_current(resolved.target, resolved.step)
            source = resolved.sources[0] if resolved.sources else None
            if (resolved.step, resolved.index) in self.set_aside and source is not None \
                    and self.object(source).role != "ingredient_bowl":
                # 取り出す: the food waits on the plate (the step's result); the cookware stays the one in use
                database = replace(database, current_container=source)
            return database
        for name in (resolved.tool, resolved.target):
            if name:
                database = database.mark(name, op)
        if op in MIXING_OPERATIONS and resolved.target:
            database = replace(database, mixed_in=database.mixed_in + ((resolved.step, resolved.target),))
        cooking_on = self.current_container is not None and self.heater_for(self.current_container) is not None
        if (resolved.step, resolved.index) in self.stirred_first and resolved.target is not None \
                and (self.object(resolved.target).role == "ingredient_bowl"
                     or (cooking_on and self.heater_for(resolved.target) is None)):
            # stirred in its own container (or a bowl, while the pan cooks: 「合わせ調味料をもう一度混ぜてから回し入れる」)
            # for the next task to put in: the cookware in use stays the one in use
            return replace(database, stirred=(resolved.step, resolved.index, resolved.target))
        if resolved.target:
            return database.with_current(resolved.target, resolved.step)
        return database


    def _appliance_after(self, resolved: ResolvedTask) -> "ObjectDatabase":
        """The closed appliance in use after ``resolved``: a person put food into it (炊飯器に米を入れる), it cooked
        (炊く in it), the food was served out of it (no longer in use), or the robot worked elsewhere (no longer in use)."""
        word = getattr(resolved, "appliance", "")
        if not word:
            if resolved.executable or (self.appliance_in_use is not None and resolved.target is not None):
                return replace(self, appliance_in_use=None, appliance_foods=()) if self.appliance_in_use else self
            return self
        state = self.appliance_in_use if self.appliance_in_use is not None and self.appliance_in_use[0] == word \
            else None
        if getattr(resolved, "putting_in", False):
            state = (word, state[1] if state is not None else False)
        if state is None:
            return self
        if resolved.operation in TRANSFER_OPERATIONS and not getattr(resolved, "putting_in", False) \
                and (state[1] or not is_prerequisite(resolved)):
            return replace(self, appliance_in_use=None, appliance_foods=())  # served or taken out of it
        cooked = state[1] or resolved.operation in HEATER_OPERATIONS or resolved.operation == "microwave"
        foods = self.appliance_foods + tuple(f for f in resolved.foods if f not in self.appliance_foods)
        return replace(self, appliance_in_use=(word, cooked), appliance_foods=foods)

    def _after_prerequisite(self, resolved: "PrerequisiteTask") -> "ObjectDatabase":
        """A person did it before cooking: its foods stay in their containers, which hold the step's result."""
        # the step's earlier preparations stay among its results (「皮をむいて切り、…玉ねぎは…」: each one's
        # container holds part of the step's result); a container that cooked something in it does not
        earlier = self.prerequisite_containers(resolved.step)
        results = tuple((n, c) for n, c in self.step_results if n != resolved.step or c in earlier)
        if resolved.target is not None:
            database = self.move_contents(resolved.sources, resolved.target, resolved.foods, PREPARED)
            results += ((resolved.step, resolved.target),) if (resolved.step, resolved.target) not in results else ()
            pairs = tuple((food, resolved.target) for food in database.object(resolved.target).contents)
        else:
            database = self
            results += tuple((resolved.step, source) for source in resolved.sources
                             if (resolved.step, source) not in results)
            pairs = tuple((food, source) for food in resolved.foods for source in resolved.sources
                          if food in self.object(source).contents)
        return replace(database, step_results=results,
                       prerequisites=self.prerequisites + ((resolved.step, resolved.index, resolved.reason),),
                       prerequisite_pairs=self.prerequisite_pairs + (pairs,))


def _product_words(analysis: RecipeAnalysis, names: tuple[str, ...]) -> tuple[tuple[tuple[int, int], tuple[str, ...]], ...]:
    """((step, index), words) of the tasks moving a food by a word the ingredient list does not name (ハンバーグ, タネ:
    an F code, not a step reference, not a part, kind or whole of a listed food, not the task's target)."""
    found = []
    for n, index, task in _indexed_tasks(analysis):
        if task.operation not in MOVING_OPERATIONS | TRANSFER_OPERATIONS:
            continue
        words = tuple(dict.fromkeys(
            c.word for c in task.of_type(CodeType.F) if c.role != Role.TARGET and c.ref is None
            and not c.word.startswith("@") and c.word not in names and _listed_name(c.word, names) is None
            and whole_of(c.word) is None and content_part(c.word) is None and not category_groups(c.word)))
        if words:
            found.append(((n, index), words))
    return tuple(found)


def _named_before_transfers(analysis: RecipeAnalysis) -> tuple[tuple[tuple[int, int], tuple[str, ...]], ...]:
    """((step, index), words) of each transfer naming no food whose sentence named foods (A/F codes, not targets)
    in the latest task before it (「ししとうもすき間で一緒に焼いて、焼けたら先に取り出し」: the ししとう)."""
    found = []
    for n, first, sentence in _kept_sentences(analysis):
        for k, task in enumerate(sentence.tasks):
            if task.operation not in TRANSFER_OPERATIONS or task.of_type(CodeType.A, CodeType.F):
                continue
            earlier = next((t for t in reversed(sentence.tasks[:k])
                            if [c for c in t.of_type(CodeType.A, CodeType.F) if c.role != Role.TARGET]), None)
            if earlier is not None:
                found.append(((n, first + k), tuple(c.word for c in earlier.of_type(CodeType.A, CodeType.F)
                                                    if c.role != Role.TARGET and not c.word.startswith("@"))))
    return tuple(found)


def listed_entries(analysis: RecipeAnalysis) -> tuple[tuple[str, str, tuple[str, ...]], ...]:
    """(kitchen name, listed name, groups) of each ingredient line, once per name and group: a name listed again
    under another group (酒 in 【A】 and in 【B】) is a second ingredient, named with its group's mark in brackets
    (``酒（B）``), so that each group's container holds its own (the steps name it by the group: 「Bを加える」)."""
    entries: list[tuple[str, str, tuple[str, ...]]] = []
    seen: dict[str, set[tuple[str, ...]]] = {}
    for ingredient in analysis.recipe.ingredients:
        groups = tuple(ingredient.groups)
        if groups in seen.get(ingredient.name, set()):
            continue
        name = ingredient.name
        if ingredient.name in seen:
            name = f"{ingredient.name}（{groups[0] if groups else len(seen[ingredient.name]) + 1}）"
        seen.setdefault(ingredient.name, set()).add(groups)
        entries.append((name, ingredient.name, groups))
    return tuple(entries)


def kitchen_ingredients(analysis: RecipeAnalysis) -> tuple[str, ...]:
    """The recipe's ingredients (list order, once each per group: :func:`listed_entries`), then the A codes its
    steps name that the list lacks."""
    names = [name for name, _, _ in listed_entries(analysis)]
    listed = tuple(names)
    for _, task in analysis.tasks:
        for code in task.of_type(CodeType.A):
            if code.ref is None and not code.word.startswith("@") and code.word not in names \
                    and _listed_name(code.word, listed) is None:
                names.append(code.word)
    return tuple(names)


def _listed_name(word: str, names: tuple[str, ...]) -> str | None:
    """The one listed ingredient name ``word`` is a short form of (:meth:`ObjectDatabase.ingredient_named`)."""
    if len(word) < 2:
        return None
    matches = [n for n in names if _without_notes(n) == word or _short_form_of(word, _without_notes(n))]
    # one listed name, or one name listed under several groups (its first line: 料理酒 and 料理酒（B）)
    return matches[0] if len({_without_notes(n) for n in matches}) == 1 else None


def _assign_ingredients(layout, analysis, names, bowls) -> dict[str, tuple[str, ...]]:
    """Container name -> the ingredients it holds when cooking starts."""
    declared = {b.name: tuple(b.contents) for b in bowls if b.contents}
    if declared:
        return declared
    if len(names) <= len(bowls):
        return {bowl.name: (name,) for bowl, name in zip(bowls, names)}
    from kitchen_planner.planning.kitchen import ingredient_groups

    return {bowl.name: group for bowl, group in zip(bowls, ingredient_groups(analysis))}


def _nearest_heater(obj: ObjectState, heaters: list[ObjectState], radius_m: float = 0.15) -> str | None:
    best, best_distance = None, radius_m
    for heater in heaters:
        distance = math.hypot(obj.pose[0] - heater.pose[0], obj.pose[1] - heater.pose[1])
        if distance <= best_distance and obj.pose[2] >= heater.pose[2] - 1e-6:
            best, best_distance = heater.name, distance
    return best


def _layout_code(placed: "PlacedObject", rows: tuple[_CookwareRow, ...]) -> str:
    if placed.code_type and placed.vocab_word:
        for row in rows:
            if row.code_type == placed.code_type and (row.word == placed.vocab_word or placed.vocab_word in row.variants):
                return f"{row.code_type}{row.id}"
    for row in rows:  # by model file
        if row.model and row.model == placed.model_url:
            return f"{row.code_type}{row.id}"
    return placed.name


def _ingredient_types(analysis: RecipeAnalysis) -> dict[str, str]:
    """Each ingredient's code type (A or F) as the analysis coded it; F when it never appears."""
    types: dict[str, str] = {}
    for _, task in analysis.tasks:
        for code in task.of_type(CodeType.A, CodeType.F):
            types.setdefault(code.word, code.type.value)
    return types


class _Resolver:
    """Resolution of one task against one database snapshot."""

    def __init__(self, database: ObjectDatabase, step: int, index: int, task: Task):
        self.db = database
        self.step = step
        self.index = index
        self.task = task
        self.op = "transfer" if task.operation == "serve" else ("mix" if task.operation == "dissolve" else task.operation)
        self.filled: list[str] = []
        self.portions = {(start, word): portion for (n, i, start, word), portion in database.code_portions
                         if (n, i) == (step, index)}
        self.parts: list[str] = []  # foods of which this task moves only part
        self.substituted: tuple[int, str, str] | None = None  # (filled line, tool word, why) of a replaced tool
        self.busy_reason: str | None = None  # why the cookware the task implies cannot be used (it is busy)

    def fail(self, reason: str) -> ResolvedTask:
        """The task refused with ``reason``; its ``target`` is the cookware it names, if the kitchen has it (the
        sentence's container stays the one in use: 「フライパンにバターを溶かし、マッシュルームを入れ」)."""
        return ResolvedTask(self.step, self.index, self.task.operation, executable=False, reason=reason,
                            target=self.named_cookware(), modifiers=self.modifiers(), filled=tuple(self.filled))

    def named_cookware(self) -> str | None:
        """The cookware, heater or plate the task's first E/U code names, if the kitchen has one (else None)."""
        for code in self.task.of_type(CodeType.E, CodeType.U):
            obj = self.db.find_word(code.type.value, code.word)
            return obj.name if obj is not None and obj.role in ("cookware", "heater", "plate") else None
        return None

    def modifiers(self) -> tuple[str, ...]:
        return tuple(c.word for c in self.task.of_type(CodeType.S))

    def duration(self) -> float | None:
        for code in self.task.of_type(CodeType.S):
            seconds = parse_duration_s(code.word) or parse_duration_s(code.surface)
            if seconds is not None:
                return seconds
        return None

    def heat(self, heater_name: str | None = None) -> str | None:
        """The heat id to set: the C code's, with 熱した/予熱 meaning "on" (default level if the heater is off)."""
        codes = self.task.of_type(CodeType.C)
        if not codes:
            return None
        heat = codes[-1].word
        if heat in ("heated", "preheat"):
            if heater_name is None:
                return None
            current = self.db.object(heater_name).heat
            if current in (None, "off"):
                self.filled.append(f"heat = {DEFAULT_HEAT} ({heat})")
                return DEFAULT_HEAT
            return None
        return heat

    # -- cookware
    def cookware(self, types: tuple[CodeType, ...]) -> tuple[ObjectState | None, str | None]:
        """The first E/U (or T) code's object, or (None, reason) when the layout cannot realise it."""
        for code in self.task.of_type(*types):
            obj = self.db.find_word(code.type.value, code.word)
            if obj is not None:
                return obj, None
            row = self.db._row(code.type.value, code.word)
            if row is None or row.model is None:
                return None, f"{code.word} ({code.type.value}) has no model in vocab/{code.type.value}.tsv: the robot cannot use it"
            return None, f"the layout has no {code.word} ({row.model})"
        return None, None

    def tool(self) -> tuple[ObjectState | None, str | None]:
        """The task's T code's object; a hand tool with no model, or not in the layout, is replaced by the
        layout's tool for the operation (菜箸 mixing: the whisk), noted in ``filled``; (None, reason) when
        neither exists."""
        tool, reason = self.cookware((CodeType.T,))
        if reason is None:
            return tool, None
        code = self.task.of_type(CodeType.T)[0]
        row = self.db._row("T", code.word)
        substitute = self.default_tool()
        why = "no model" if row is None or row.model is None else "not in the kitchen"
        if substitute is None:
            if self.op in MOVING_OPERATIONS:  # the source is poured, which needs no tool (竹串 from a state clause)
                self.filled.append(f"tool {code.word} not used ({why}): the source is poured")
                return None, None
            return None, reason
        # a hand tool with no model, or one the kitchen left out (no room: kitchen.py), is replaced by the
        # kitchen's tool for the operation
        self.filled.append(f"tool = {substitute.name} in place of {code.word} ({why})")
        self.substituted = (len(self.filled) - 1, code.word, why)
        return substitute, None

    def default_tool(self, on_heater: bool = False) -> ObjectState | None:
        """The kitchen's tool for the operation (default_tools.tsv; in cookware on a heater its `heater` row first,
        then, when the kitchen lacks that tool, the operation's `any` row)."""
        word = default_tool_word(self.op, on_heater=True) if on_heater else None
        tool = self.db.find_word("T", word) if word else None
        return tool if tool is not None else self.db.default_tool_for(self.op)

    # -- foods
    def named_parts(self):
        """The task's own target (E/U), tool (T) and (food, source) pairs, or the failed task."""
        target, reason = self.cookware((CodeType.E, CodeType.U))
        if reason:
            return self.fail(reason)
        tool, reason = self.tool()
        if reason:
            return self.fail(reason)
        pairs, reason = self.foods()
        if reason:
            return self.fail(reason)
        return target, tool, pairs

    def foods_put_on(self) -> tuple[list[tuple[str, str]], list[tuple[str, str]], list[str], str | None]:
        """A food the task puts things on (a に complement, 「ご飯に卵をかける」, 「盛ったご飯の上にのせる」): every
        food named with where it is, the foods named to move, the containers (not ingredient bowls) holding a food
        that is not moved, and why the foods could not be found; the resolution log is left as it was."""
        saved = list(self.filled)
        onto, reason = self.foods(media=True)
        moved, _ = self.foods(media=False)
        self.filled[:] = saved
        receiving = [s for pair in onto if pair not in moved for s in (pair[1],)
                     if self.db.object(s).role != "ingredient_bowl"]
        return onto, moved, receiving, reason

    def foods(self, media: bool = True, avoid: str | None = None,
              parts: bool = True) -> tuple[list[tuple[str, str]], str | None]:
        """(food, source object) pairs for the task's A/F codes, or a reason.  ``media=False`` leaves out the
        foods the task happens in (a に complement: 「水にさらす」 soaks something in the water); ``avoid``: an
        intermediate product is not in that container (the task's target) but in the latest other mixture."""
        pairs: list[tuple[str, str]] = []
        ingredient_names = {name for name, _ in self.db.ingredient_codes}
        codes = self.task.of_type(CodeType.A, CodeType.F)
        if not media:
            codes = tuple(c for c in codes if c.role != Role.TARGET)
        if not parts:  # a food part named alone (身, 軸: vocab/phrases/food_parts.tsv) is of the food just prepared
            codes = tuple(c for c in codes if c.word in ingredient_names or c.word not in _food_part_words())
        starts: list[tuple[int, object]] = []  # (first pair, code) of each code, to find the pairs it gave
        codes = tuple(c for c in codes if (self.step, self.index, c.start) not in self.db.container_refs)
        for code in sorted(codes, key=lambda c: c.start):  # text order
            starts.append((len(pairs), code))
            kind = category_groups(code.word) if code.word not in ingredient_names else frozenset()
            members = [(name, holder.name) for name, _ in self.db.ingredient_codes if name not in self.db.unlisted
                       and food_group(name) in kind and (holder := self.portion_holder(code, name)) is not None] \
                if kind else []
            if members:  # 「きのこを全部加える」, 「(1)の野菜を加える」: the listed foods of that kind, where they are
                self.filled.append(f"{code.word} = {', '.join(f for f, _ in members)} (the listed {code.word})")
                pairs.extend(members)
                continue
            if code.ref is not None or code.word.startswith("@"):
                ref = code.ref if code.ref is not None else _ref_number(code.word)
                containers = [c for c in self.db.step_result_containers(ref) if self.db.object(c).contents] \
                    if ref is not None else []
                if len(containers) > 1:  # a mise-en-place step: its foods in their own containers
                    named = self.db.ingredient_named(code.word) \
                        if code.ref is not None and not code.word.startswith("@") else None
                    found = len(pairs)
                    for container in containers:
                        for food in self.db.object(container).contents:
                            if named is None or food == named:
                                pairs.append((food, container))
                    if len(pairs) == found and named is not None and self.db.holding(named) is not None:
                        # 「1の牛肉を入れる」, the beef marinated in the bowl before the step's other preparations: that
                        # food where the tracked state has it
                        holder = self.portion_holder(code, named).name
                        self.filled.append(f"{code.surface or code.word}: {named} is in {holder}")
                        pairs.append((named, holder))
                    continue
                container = containers[0] if containers else None
                named = self.db.ingredient_named(code.word) if not code.word.startswith("@") else None
                if named is not None and named in {n for n, _ in self.db.ingredient_codes} and container is not None \
                        and named in self.db.object(container).contents and self.op in TRANSFER_OPERATIONS \
                        and self.db.object(container).role != "ingredient_bowl" \
                        and self.db.object(container).last_operation != PREPARED:
                    # 「【1】の豚肉を取り出す」 from the pot it boiled in: the pork, not the water (prepared food in its
                    # own container, 1の牛肉 with the salt on it, moves as prepared)
                    pairs.append((named, container))
                    continue
                if named is not None and named in {n for n, _ in self.db.ingredient_codes} and \
                        (container is None or named not in self.db.object(container).contents) and \
                        self.db.holding(named) is not None:
                    # 「7のブロッコリー」 not in what step 7 left in its container: that food, where the tracked
                    # state has it (not everything the step's container holds)
                    holder = self.portion_holder(code, named).name
                    self.filled.append(f"{code.surface or code.word}: {named} is in {holder}")
                    pairs.append((named, holder))
                    continue
                if container is None and ref in self.db.skipped_steps:
                    return pairs, f"{code.surface or code.word}: step {ref}'s result was not made (its tasks were skipped)"
                if container is None or not self.db.object(container).contents:
                    container = self.db.current_container
                    if container is not None:
                        self.filled.append(f"{code.surface or code.word}: step {ref} result taken as the current mixture")
                if container is None:
                    return pairs, f"{code.surface or code.word}: no container holds the result of step {ref}"
                for food in self.db.object(container).contents or (code.word,):
                    pairs.append((food, container))
                continue
            word = self.db.ingredient_of(code, [w for c in self.task.of_type(CodeType.A, CodeType.F) if c is not code
                                                for w in (c.word, c.surface)])
            if word != code.word:
                self.filled.append(f"{code.word} = {word} (the ingredient list's name)")
            if word in self.db.missing_ingredients:
                return pairs, f"{word}: the layout has no ingredient bowl left for it"
            holder = self.portion_holder(code, word)
            if holder is not None:
                pairs.append((word, holder.name))
                continue
            if word in ingredient_names:
                return pairs, f"{word} was used up earlier and is in no container"
            if code.type == CodeType.A:
                return pairs, f"{code.word} is not in the recipe's ingredient list, so no ingredient bowl holds it"
            whole = whole_of(code.word)
            whole_name = self.db.ingredient_named(whole) if whole is not None else None
            whole_holder = self.portion_holder(code, whole_name) if whole_name in ingredient_names else None
            if whole_holder is not None and whole_holder.role != "ingredient_bowl":
                # 「卵液を流し入れる」 with the eggs beaten with ☆ in the bowl: the mixture holding them
                self.filled.append(f"{code.word} = contents of {whole_holder.name} (holds {whole_name})")
                pairs.extend((food, whole_holder.name) for food in whole_holder.contents)
                continue
            if whole_holder is not None and whole_holder.last_operation in MIXING_OPERATIONS:
                # 「片栗粉は水で溶いておく…水溶き片栗粉を加える」: mixed in its own container, that mixture
                self.filled.append(f"{code.word} = contents of {whole_holder.name} ({whole_name}, mixed there)")
                pairs.extend((food, whole_holder.name) for food in whole_holder.contents)
                continue
            if whole_holder is not None:  # 白身を切る with 卵 listed: the eggs, where they are
                self.filled.append(f"{code.word} = part of {whole_name} (in {whole_holder.name})")
                pairs.append((whole_name, whole_holder.name))
                continue
            part = content_part(code.word)
            if part is not None:  # 具材 / 煮汁: that part of the latest dish cooked in cookware
                found = self.dish_part(part)
                if not found:
                    return pairs, f"{code.word}: no cookware holds the {part} part of a dish"
                self.filled.append(f"{code.word} = the {part} part of {found[0][1]}")
                pairs.extend(found)
                continue
            if self.makes(code, codes, ingredient_names):  # 「酢、しょうゆ、ラー油を合わせたたれ」: what the mix makes
                self.filled.append(f"{code.word} = what this {self.op} makes of the foods it names")
                continue
            # an intermediate product (生地): where a task moved the food this word named (ハンバーグ served), else the
            # current mixture (the latest other one when that is the target)
            moved_to = dict(self.db.products).get(code.word)
            if moved_to is not None and moved_to != avoid and self.db.object(moved_to).contents:
                self.filled.append(f"{code.word} = contents of {moved_to} (where it was put)")
                pairs.extend((food, moved_to) for food in self.db.object(moved_to).contents)
                continue
            container = self.db.current_container
            if avoid is not None and container == avoid:
                container = self.db.latest_mixture(exclude=avoid)
            mixed = self.mixed_elsewhere(container)
            if mixed is not None:
                container = mixed
            if container is None or not self.db.object(container).contents:
                return pairs, f"{code.word}: nothing has been prepared yet that it could name"
            self.filled.append(f"{code.word} = contents of {container}")
            for food in self.db.object(container).contents:
                pairs.append((food, container))
        # one entry per food, sources in first-mention order
        self.parts = self.part_foods(starts, pairs)
        unique: list[tuple[str, str]] = []
        for pair in pairs:
            if pair not in unique:
                unique.append(pair)
        return unique, None

    def makes(self, code, codes, ingredient_names) -> bool:
        """Whether the product word ``code`` (a food the list does not name) of a mixing task names what the task
        makes, not a food it takes: it follows the verb it is the head of (連体修飾: 「合わせたたれ」, 「混ぜたソース」)
        and the task names listed foods to mix; a product word before the verb (「生地に牛乳を混ぜる」) is an input."""
        verb = self.task.verb
        return self.op in MIXING_OPERATIONS and verb is not None and code.start > verb.start \
            and any(c is not code and self.db.ingredient_named(c.word) in ingredient_names for c in codes)

    def is_solid(self, food: str) -> bool:
        """Whether ``food`` is one of a dish's solid pieces (an F-coded ingredient; water, stock and seasonings,
        A codes, are its liquid)."""
        return dict(self.db.ingredient_codes).get(food, "F").startswith("F") and not drained_liquid(food)

    def dish_part(self, part: str) -> list[tuple[str, str]]:
        """(food, container) of the ``part`` (solid or liquid) of the latest dish in cookware (not a plate, not an
        ingredient container) that still holds some of it."""
        names = [n for _, n in reversed(self.db.step_results)] + [o.name for o in self.db.objects]
        for name in dict.fromkeys(names):
            obj = self.db.object(name)
            if obj.role != "cookware":
                continue
            foods = [f for f in obj.contents if self.is_solid(f) == (part == "solid")]
            if foods:
                return [(f, name) for f in foods]
        return []

    def mixed_elsewhere(self, current: str | None) -> str | None:
        """For an intermediate product (生地, タネ) while the cookware in use was not mixed in (a pan with oil just
        heated): the latest container food was mixed in (or mixed and left to rest: 「5分ほど置きます」) that still
        holds food, else None (the current one)."""
        if current is None or self.db.object(current).last_operation in MIXING_OPERATIONS:
            return None
        # 「ボウルに●を入れて混ぜ、ドレッシングを作る。器にトマトを盛り、ドレッシングをかける」: the mixture made earlier
        # in this step, though the plate served onto since is the step's result
        step = self.step
        earlier = [name for n, name in reversed(self.db.mixed_in) if n == step]
        for name in (*earlier, *(name for _, name in reversed(self.db.step_results))):
            obj = self.db.object(name)
            if name != current and obj.contents and obj.role != "ingredient_bowl" \
                    and obj.last_operation in MIXING_OPERATIONS | WAIT_OPERATIONS:  # mixed, or left to rest after it
                return name
        return None

    def portion_holder(self, code, word: str) -> ObjectState | None:
        """The container a food code takes ``word`` from: for 残りの X, the container holding the rest of it; for
        a plain mention of a food part of which moved before, the cookware the part went to (where the recipe
        works it), except when the task moves it again (the rest, from its container); else :meth:`holding`."""
        remainder = self.db.remainder_of(word)
        if remainder is not None:
            if self.portions.get((code.start, code.word)) is None and self.op not in MOVING_OPERATIONS:
                cooking = next((o for o in self.db.objects if word in o.contents and o.name != remainder
                                and o.role != "ingredient_bowl"), None)
                if cooking is not None:
                    return cooking
            return self.db.object(remainder)
        return self.db.holding(word)

    def part_foods(self, starts, pairs) -> list[str]:
        """The foods of ``pairs`` that move only in part: those of a code a portion word marks (卵の2/3; every food
        of a marked mixture), and a food some later task calls the rest of, taken from its own ingredient
        container.  ``starts``: (index of the first pair, code) per code, in order."""
        parts: list[str] = []
        ends = [n for n, _ in starts[1:]] + [len(pairs)]
        for (first, code), end in zip(starts, ends):
            portion = self.portions.get((code.start, code.word))
            for food, source in pairs[first:end]:
                if portion == "part" or (portion is None and food in self.db.in_parts
                                         and self.db.object(source).role == "ingredient_bowl"):
                    parts.append(food)
        return list(dict.fromkeys(parts))

    def unused_ingredients(self) -> list[tuple[str, str]]:
        """The listed ingredients still whole in their containers (not the seasonings only the steps name)."""
        pairs = []
        partial = {food for food, _ in self.db.partial}
        for name, _ in self.db.ingredient_codes:
            if name in self.db.unlisted:
                continue
            holder = self.db.holding(name)
            if holder is not None and holder.role == "ingredient_bowl" and name not in partial:
                pairs.append((name, holder.name))
        return pairs

    def food_on_heater(self) -> tuple[str | None, str | None]:
        """(container on a heater holding food, reason)."""
        current = self.db.current_container
        if current is not None and self.db.heater_for(current) is not None and self.db.object(current).contents:
            return current, None
        for obj in self.db.objects:
            if obj.contents and self.db.heater_for(obj.name) is not None and obj.role != "ingredient_bowl" \
                    and obj.name != self.db.busy:  # not the pot simmering on while a step is done meanwhile
                return obj.name, None
        if current is not None and self.db.object(current).contents:
            return current, None
        return None, "no food is on a heater"

    # -- operations
    def resolve(self) -> ResolvedTask:
        from kitchen_planner.planning.lifting import lifting

        resolved = lifting(self.db, self.resolve_operation())  # off a flat plate: lifted with the turner
        if not resolved.executable:
            return resolved
        reason = unmet(self.db, resolved)
        if reason:
            return self.fail(reason)
        parts = tuple(f for f in self.parts if f in resolved.foods)
        if parts and not parts_of(resolved):
            self.filled.extend(f"part of {food} (the rest stays in its container)" for food in parts)
            values = {f.name: getattr(resolved, f.name) for f in fields(resolved)}
            values.update(filled=tuple(self.filled), parts=parts)
            resolved = (type(resolved) if isinstance(resolved, PortionedTask) else PortionedTask)(**values)
        return self.uncovering(resolved)

    def uncovering(self, resolved: ResolvedTask) -> ResolvedTask:
        """``resolved`` taking off first the lids of the covered containers it works in (a heater operation
        or a wait on a covered pot leaves the lid on)."""
        op = resolved.operation
        reached = []
        if op in MOVING_OPERATIONS or op in MIXING_OPERATIONS or op in FLIP_OPERATIONS or op in TRANSFER_OPERATIONS \
                or op in SEASONING_OPERATIONS or ((op in HEATER_OPERATIONS or op in WAIT_OPERATIONS) and resolved.sources):
            reached = [n for n in (*resolved.sources, resolved.target) if n]
        pairs = tuple(dict.fromkeys((lid, n) for n in reached if (lid := self.db.lid_covering(n)) is not None))
        if not pairs:
            return resolved
        self.filled.extend(f"first takes {lid} off {container}" for lid, container in pairs)
        # the covered cooking goes on (蓋をして煮込む…時々混ぜる): a task that works in the pot on a switched-on
        # heater, taking nothing out of it, puts the lid back on after it
        from kitchen_planner.planning.preconditions import HEAT_ON

        later = (resolved.step, resolved.index) in self.db.covered_later  # 「…入れて火を止め、蓋をする」: that task does it
        back_on = tuple((lid, container) for lid, container in pairs
                        if not later and container == resolved.target and container not in resolved.sources
                        and op not in TRANSFER_OPERATIONS and op not in FLIP_OPERATIONS
                        and (heater := self.db.heater_for(container)) is not None
                        and (resolved.heat if resolved.heat is not None else heater.heat) in HEAT_ON)
        self.filled.extend(f"puts {lid} back on {container} (it cooks on covered)" for lid, container in back_on)
        lid_off, lid_on = lid_moves(resolved)
        kind = type(resolved) if isinstance(resolved, LiddedTask) else LiddedTask  # a lifted task stays one
        values = {f.name: getattr(resolved, f.name) for f in fields(resolved)}
        values.update(filled=tuple(self.filled), lid_off=pairs + lid_off, lid_on=lid_on + back_on,
                      parts=parts_of(resolved))
        return kind(**values)

    def resolve_cover(self) -> ResolvedTask:
        """蓋をする: the container's lid goes on; 蓋を取る: it comes off; film, cloth or a weight (no model): as an
        operation without a motion."""
        verb = self.task.verb.word if self.task.verb is not None else None
        sense = cover_sense(verb)
        from kitchen_planner.planning.sheets import covers_with_sheet

        if sense == "none" or covers_with_sheet(self):  # film, cloth, a weight, a sheet of foil: no model
            return self.resolve_prerequisite()
        target, reason = self.cookware((CodeType.E, CodeType.U))
        if reason:
            return self.fail(reason)
        if target is not None:
            container = target.name
        elif sense == "off" and self.db.lids_on:
            current = self.db.current_container
            container = current if current is not None and self.db.lid_covering(current) else self.db.lids_on[-1][1]
            self.filled.append(f"container = {container} (covered)")
        else:
            container, reason = self.food_on_heater()
            if container is None:
                return self.fail(f"nothing to {'cover' if sense == 'on' else 'uncover'}: {reason}")
            self.filled.append(f"container = {container} (holds the food)")
        lid = self.db.lid_for(container)
        if lid is None:
            return self.fail(f"the kitchen has no lid that fits {container}")
        pair = ((lid.name, container),)
        return LiddedTask(self.step, self.index, self.task.operation, foods=self.db.object(container).contents,
                          target=container, tool=lid.name, heater=self._heater_name(container),
                          modifiers=self.modifiers(), filled=tuple(self.filled),
                          lid_on=pair if sense == "on" else (), lid_off=pair if sense == "off" else ())

    def appliance(self) -> str | None:
        """The closed appliance (appliances.tsv) the task's E codes name, or None."""
        for code in self.task.of_type(CodeType.E):
            row = self.db._row("E", code.word)
            if is_appliance(row.word if row is not None else code.word):
                return code.word
        return None

    def no_motion_reason(self) -> str:
        """Why the robot does not do this task itself (the start of a prerequisite's or a skipped task's reason)."""
        if self.op in OPERATIONS_WITHOUT_MOTION:
            return f"{self.task.operation} has no motion in the motion library (spec section 3: none)"
        if self.op in COVER_OPERATIONS:
            verb = self.task.verb.word if self.task.verb is not None else self.task.operation
            return f"{self.task.operation} ({verb}) covers with something the kitchen has no model for"
        return f"{self.task.operation} before cooking starts"

    def resolve_prerequisite(self, no_motion: str | None = None, place: str | None = None,
                             default: list[tuple[str, str]] | None = None) -> ResolvedTask:
        """An operation without a motion (or in an appliance: ``no_motion`` says why): a prerequisite when it acts
        only on foods still in their containers, else a person's task during cooking.  ``default``: the (food,
        container) pairs it acts on when it names no food and the step prepared none (what is in the appliance)."""
        if no_motion is None:
            no_motion = self.no_motion_reason()
        pairs, reason = self.foods(media=self.op not in WAIT_OPERATIONS, parts=False)
        if not reason and not pairs and default and self.op not in MOVING_OPERATIONS | TRANSFER_OPERATIONS:
            pairs = list(default)  # 「普通モードで炊く」 in the rice cooker: everything in it
            self.filled.append(f"foods = those in {place}")
        if not reason and not pairs and self.db.prerequisites and self.db.prerequisites[-1][0] == self.step:
            pairs = self.db.prerequisite_pairs[-1] if self.db.prerequisite_pairs else []
            # 「しらたきは切って、さっと下茹でし、ザルにあげる」: a food the robot has since put into cookware is worked
            # where it is now, not in the ingredient container it was prepared in
            pairs = [(f, s) if food_in(self.db, f, s) else (f, holder.name) for f, s in pairs
                     if food_in(self.db, f, s) or (holder := self.db.holding(f)) is not None]
            if pairs:
                self.filled.append("foods = those of the step's previous preparation")
        if not reason and not pairs and default:
            pairs = list(default)
            self.filled.append(f"foods = those in {place}")
        drained = self.db.drained_out
        if not reason and not pairs and drained is not None and drained[0] == self.step:
            # 「冷水にとって冷まし、水気を絞る」: the food a person took out of the pot earlier in the step, where it waits
            pairs = [(f, home) for f, home in drained[2] if food_in(self.db, f, home)]
            if pairs:
                self.filled.append("foods = " + ", ".join(f for f, _ in pairs) + " (taken out earlier in the step)")
        if not reason and not pairs and (waiting := self.waiting_after_take_out()):
            pairs = waiting  # 「(絞ったら) 4cm長さに切って」 in the next step: nothing cooks, the food waits
            self.filled.append("foods = " + ", ".join(f for f, _ in pairs) + " (taken out before, waiting)")
        if not reason and not pairs and self.db.current_container is not None \
                and self.db.object(self.db.current_container).role != "ingredient_bowl" \
                and self.db.object(self.db.current_container).contents:
            current = self.db.current_container  # 「アクを取る」, 「水気を切る」: the food cooking now
            pairs = [(f, current) for f in self.db.object(current).contents]
            self.filled.append(f"foods = contents of {current} (current container)")
        if reason or not pairs:
            return self.fail(f"{no_motion}; {reason or 'it names no food'}")
        cooking = sorted({s for f, s in pairs if self.db.object(s).role != "ingredient_bowl"
                          or f in self.db.waiting})  # cooked food waiting in an ingredient's container
        if cooking:
            # it cannot be done before starting (its food is cooked or mixed by then): a person does it during
            # cooking, so the robot's plan skips it with this reason rather than listing it as mise-en-place
            failed = self.fail(f"{no_motion}, and it acts on food already in {', '.join(cooking)}: {DURING_COOKING}")
            # what a person worked on (for 「豆腐は手でちぎって同じフライパンに入れ」: the add naming no food takes it)
            failed = replace(failed, sources=tuple(dict.fromkeys(s for _, s in pairs)),
                             foods=tuple(dict.fromkeys(f for f, _ in pairs)))
            vessel = self.named_cookware() if self.op == "drain" else None
            if self.op == "drain" and self.task.of_type(CodeType.E, CodeType.U) and vessel not in cooking \
                    and all(self.db.heater_for(c) is not None for c in cooking):
                # 「下茹でし、ザルにあげる」: the cookware on the heater is emptied into the colander (a dish out of the
                # microwave keeps its food: 「水気を切る」 in it), its liquid goes down the sink and
                # the food waits, drained, in the ingredient container it started in (for 「しらたきを加える」 later)
                homes = dict(self.db.homes)
                solids = [(c, f) for c in cooking for f in self.db.object(c).contents if self.is_solid(f) and f in homes]
                # drained together, they wait together (in the first one's container), as in the colander
                out = tuple((c, f, homes[solids[0][1]]) for c, f in solids)
                gone = tuple((c, f) for c in cooking for f in self.db.object(c).contents
                             if not any(o[:2] == (c, f) for o in out))
                if out:
                    values = {f.name: getattr(failed, f.name) for f in fields(ResolvedTask)}
                    values["reason"] = (f"{no_motion}, and it drains {', '.join(f for _, f, _ in out)} out of "
                                        f"{', '.join(cooking)} (they wait in {', '.join(dict.fromkeys(h for *_, h in out))}"
                                        f"{'; ' + ', '.join(f for _, f in gone) + ' poured away' if gone else ''}): "
                                        f"{DURING_COOKING}")
                    return DrainedTask(**values, drained=gone, out=out)
            drained = tuple((c, f) for c in cooking for f in self.db.object(c).contents if drained_liquid(f)) \
                if self.op == "drain" else ()
            if drained and len(drained) < sum(len(self.db.object(c).contents) for c in cooking):
                # the liquid is poured away, the food stays for the next task (not the pot's water with the pasta)
                values = {f.name: getattr(failed, f.name) for f in fields(ResolvedTask)}
                values["reason"] = (f"{no_motion}, and it acts on food already in {', '.join(cooking)} (it pours away "
                                    f"{', '.join(f for _, f in drained)}, no longer in "
                                    f"{', '.join(dict.fromkeys(c for c, _ in drained))} after it): {DURING_COOKING}")
                return DrainedTask(**values, drained=drained)
            return failed
        sources = tuple(dict.fromkeys(s for _, s in pairs))
        foods = tuple(dict.fromkeys(f for f, _ in pairs))
        target, _ = self.cookware((CodeType.E, CodeType.U))
        if self.op == "drain":  # 「米は研いでザルにあげる」: drained, the food waits in its container, not in the colander
            target = None
        if target is not None and target.role in ("cookware", "plate") and self.db.heater_for(target.name) is None \
                and all(self.db.object(s).role == "ingredient_bowl" for s in sources) \
                and target.last_operation in (None, PREPARED):
            # 「ボウルに卵を割り入れる」: the person leaves the result in that container
            line = f"before starting: {self.task.operation} {', '.join(foods)} into {target.name} ({target.vocab_word})"
            return PrerequisiteTask(self.step, self.index, self.task.operation, sources=sources, foods=foods,
                                    target=target.name, modifiers=self.modifiers(), executable=False, reason=line)
        where = f"in {place} (from {', '.join(sources)})" if place else f"(in {', '.join(sources)})"
        line = f"before starting: {self.task.operation} {', '.join(foods)} {where}"
        return PrerequisiteTask(self.step, self.index, self.task.operation, sources=sources, foods=foods,
                                modifiers=self.modifiers(), executable=False, reason=line)

    #: Operations that work in the closed appliance in use when they name no other container (the rice cooker's
    #: 「◎を加え、水を注ぎ…炊く」); 炒める never happens in one.
    IN_APPLIANCE = (MOVING_OPERATIONS | TRANSFER_OPERATIONS | MIXING_OPERATIONS | HEATER_OPERATIONS
                    | WAIT_OPERATIONS | SEASONING_OPERATIONS) - {"stir_fry"}

    def in_appliance_in_use(self) -> str | None:
        """The closed appliance in use (a person put food into it: ``appliance_in_use``) when this task works in it:
        it names no other container (a transfer: no food, or a food put in the appliance as where it goes,
        「具材を米の上にのせる」), else None."""
        state = self.db.appliance_in_use
        if state is None or self.op not in self.IN_APPLIANCE or self.task.of_type(CodeType.E):
            return None
        if self.op in TRANSFER_OPERATIONS:
            named = [c for c in self.task.of_type(CodeType.A, CodeType.F) if c.role != Role.TARGET]
            onto = {self.db.ingredient_named(c.word) for c in self.task.of_type(CodeType.A, CodeType.F)
                    if c.role == Role.TARGET}
            return state[0] if not named or onto & set(self.db.appliance_foods) else None
        return None if self.task.of_type(CodeType.U) else state[0]

    def in_appliance(self, resolved: ResolvedTask, appliance: str, putting_in: bool) -> ResolvedTask:
        """``resolved`` (a person's task) marked as done in ``appliance``."""
        values = {f.name: getattr(resolved, f.name) for f in fields(ResolvedTask)}
        kind = InAppliancePrerequisite if is_prerequisite(resolved) else InApplianceTask
        return kind(**values, appliance=appliance, putting_in=putting_in)

    def resolve_operation(self) -> ResolvedTask:
        op = self.op
        from kitchen_planner.planning import sheets
        from kitchen_planner.planning.appliances import implied_appliance

        if sheets.is_laying(self):  # 「天板にクッキングシートを敷く」: a person lines it before starting
            return sheets.resolve_laying(self)
        appliance = self.appliance() or implied_appliance(self)
        inherited = self.in_appliance_in_use() if appliance is None else None
        if inherited is not None:  # 「◎を加えて水を注ぐ」 after 「炊飯器に米を入れ」: in the rice cooker too
            why = (f"{self.task.operation} in {inherited} (the appliance in use: food was put in it before), a closed "
                   f"appliance the robot does not load (vocab/planning/appliances.tsv)")
            if self.db.appliance_in_use[1]:  # 「炊けたらバターを入れて混ぜる」, 「器に盛る」 out of it
                return self.in_appliance(self.fail(f"{why}, after it cooked: {DURING_COOKING}"), inherited, False)
            default = [(f, holder.name) for f in self.db.appliance_foods if (holder := self.db.holding(f)) is not None]
            return self.in_appliance(self.resolve_prerequisite(why, place=inherited, default=default), inherited,
                                     False)
        if appliance is not None:
            from kitchen_planner.planning.appliances import resolve_loading

            loaded = resolve_loading(self, appliance)  # the robot loads it (a microwave in the kitchen)
            if loaded is not None:
                return loaded
        if appliance is not None:  # a person loads it: before starting when the food is raw, else during cooking
            why = f"{self.task.operation} in {appliance}, a closed appliance the robot does not load " \
                  f"(vocab/planning/appliances.tsv)"
            if op in ("heat", "heat_off") and not self.task.of_type(CodeType.A, CodeType.F):
                return self.fail(f"{why}; a person sets it: {DURING_COOKING}")  # オーブンを予熱する: the appliance alone
            resolved = self.resolve_prerequisite(why, place=appliance)
            taking_out = op in TRANSFER_OPERATIONS and transfer_sense(_verb(self.task)) in ("aside", "out")
            if taking_out:  # 「天板ごとオーブンから取り出し」: no longer in use after it
                return self.in_appliance(resolved, appliance, putting_in=False) \
                    if self.db.appliance_in_use is not None and self.db.appliance_in_use[0] == appliance else resolved
            if op in MOVING_OPERATIONS | TRANSFER_OPERATIONS and any(
                    c.role == Role.TARGET for c in self.task.of_type(CodeType.E) if c.word == appliance) \
                    or self.db.appliance_in_use is not None and self.db.appliance_in_use[0] == appliance:
                # 「炊飯器に米を入れる」: the appliance in use for the tasks after it (or a task in it again: 炊飯器で炊く)
                return self.in_appliance(resolved, appliance, putting_in=op in MOVING_OPERATIONS | TRANSFER_OPERATIONS)
            return resolved
        if op in SEASONING_OPERATIONS:
            from kitchen_planner.planning.seasoning import resolve_season

            return resolve_season(self)
        if op == "skim":  # planning/skimming.py: the ladle at the pot's surface, emptied into the discard bowl
            from kitchen_planner.planning.skimming import resolve_skim

            return resolve_skim(self)
        if op == "drain":  # planning/drain.py: the pot poured out into the colander standing in its bowl
            from kitchen_planner.planning.drain import resolve_drain

            return resolve_drain(self)
        if op == "wipe":  # planning/wiping.py: folded kitchen paper drawn over the pan's floor
            from kitchen_planner.planning.wiping import resolve_wipe

            return resolve_wipe(self)
        from kitchen_planner.planning import folding

        if op == "wrap" and folding.is_fold(self):  # 卵を巻く in the pan: done with the flip motion
            return folding.resolve_fold(self)
        if op in OPERATIONS_WITHOUT_MOTION:
            return self.resolve_prerequisite()
        if op in MOVING_OPERATIONS:
            return self.resolve_moving()
        if op in TOOL_WORK_OPERATIONS:  # planning/tool_work.py
            person = _Resolver(self.db, self.step, self.index, self.task).resolve_prerequisite()
            if is_prerequisite(person):
                # 「にんにくを潰す」, 「鶏肉に塩を揉み込む」 on food still raw in its container: mise-en-place, a person's
                # before starting as for an operation without motion; the robot works food already in cookware
                return person
        if op in MIXING_OPERATIONS:
            return self.resolve_mixing()
        if op in HEATER_OPERATIONS:
            return self.resolve_heater()
        if op in WAIT_OPERATIONS:
            return self.resolve_wait()
        if op in FLIP_OPERATIONS:
            return self.resolve_flip()
        if op in TRANSFER_OPERATIONS:
            return self.resolve_transfer()
        if op in COVER_OPERATIONS:
            return self.resolve_cover()
        return self.fail(f"unknown operation {self.task.operation!r}")

    def seasoning_prepared(self, pairs) -> ResolvedTask | None:
        """「牛肉は一口大に切り、塩、こしょうをふる」: seasonings sprinkled, with no container named, on the food the
        step has just prepared, still in its ingredient container, are part of its preparation: a prerequisite
        whose result is in that container (an ingredient container accepts no food from the robot)."""
        if not (self.db.prerequisites and self.db.prerequisites[-1][0] == self.step and self.db.prerequisite_pairs):
            return None
        prepared = [(f, s) for f, s in self.db.prerequisite_pairs[-1]
                    if food_in(self.db, f, s) and self.db.object(s).role == "ingredient_bowl"]
        if not prepared or not all(self.db.object(s).role == "ingredient_bowl" for _, s in pairs):
            return None
        container = prepared[0][1]
        moving = [(f, s) for f, s in pairs if s != container]
        prepared_foods = {food for food, _ in prepared}
        kinds = dict(self.db.ingredient_codes)
        if not moving and not self.task.of_type(CodeType.F) \
                and any(kinds.get(food, "F").startswith("F") for food in prepared_foods):
            # seasonings (A) grouped in the prepared food's own container: the food is seasoned there (not a garnish
            # sprinkled on seasonings that were prepared: 「パセリを散らす」 after 「塩、こしょうで味を調える」)
            moving = [(f, s) for f, s in pairs if f not in prepared_foods]
        if not moving:
            return None
        foods = tuple(dict.fromkeys(f for f, _ in moving))
        on = ", ".join(dict.fromkeys(f for f, s in prepared if s == container))
        line = f"before starting: {self.task.operation} {', '.join(foods)} on {on} (in {container})"
        return PrerequisiteTask(self.step, self.index, self.task.operation,
                                sources=tuple(dict.fromkeys(s for _, s in moving)), foods=foods, target=container,
                                modifiers=self.modifiers(), executable=False, reason=line)

    def resolve_moving(self) -> ResolvedTask:
        named = self.named_parts()
        if isinstance(named, ResolvedTask):
            return named
        target, tool, pairs = named
        if target is None and self.task.of_type(CodeType.A, CodeType.F):
            # 「ご飯に卵をかける」: a food the task puts things on (a に complement) names the target, its container
            onto, moved, receiving, reason = self.foods_put_on()
            if not reason and moved and receiving:
                target = self.db.object(receiving[0])
                pairs = moved
                self.filled.append(f"target = {target.name} (holds {', '.join(f for f, s in onto if s == target.name)})")
        if target is None and self.op == "sprinkle" and pairs:
            seasoned = self.seasoning_prepared(pairs)
            if seasoned is not None:
                return seasoned
        if self.db.busy is not None and (target is None or target.name != self.db.busy):
            # a step done meanwhile takes nothing out of the pot cooking on (塩 stirred into the stew stays there)
            kept = [(f, s) for f, s in pairs if s != self.db.busy]
            if pairs and not kept:
                return self.fail(f"{', '.join(f for f, _ in pairs)}: already in {self.db.busy}, which is still cooking")
            if len(kept) < len(pairs):
                self.filled.append(f"not taken from {self.db.busy} (still cooking): "
                                   + ", ".join(f for f, s in pairs if s == self.db.busy))
            pairs = kept
        upcoming = dict(self.db.upcoming).get((self.step, self.index))
        current = self.db.current_container
        if target is None and upcoming is not None and (current is None or self.db.heater_for(current) is None):
            # 「油をしいて焼く」 after mixing in a bowl: the oil goes where the sentence cooks next, not into the bowl
            target = self.implied_by(upcoming, on_heater=True)  # 「塩を加えた熱湯でゆでる」: where it is parboiled
            if target is not None:
                self.filled[-1] += f"; the step {upcoming}s there next"
            elif self.busy_reason:
                return self.fail(self.busy_reason)
        if target is None:
            target_name = self.db.current_container
            if target_name is None:
                default = next((o for o in self.db.objects if o.role == "cookware" and o.code_type == "U"), None)
                if default is None:
                    return self.fail("no target named and no container in the layout")
                target_name = default.name
                self.filled.append(f"target = {target_name} (first container of the layout)")
            else:
                self.filled.append(f"target = {target_name} (current container)")
        else:
            target_name = target.name
        stirred = self.db.stirred
        if not pairs and stirred is not None and stirred[:2] == (self.step, self.index - 1) \
                and self.db.object(stirred[2]).contents and stirred[2] != target_name:
            pairs = [(f, stirred[2]) for f in self.db.object(stirred[2]).contents]  # what was stirred just before
            self.filled.append(f"objects = contents of {stirred[2]} (stirred just before)")
        drained = self.drained_just_before()
        if not pairs and drained:
            pairs = [(f, home) for f, home in drained if food_in(self.db, f, home) and home != target_name]
            if pairs:  # 「ザルで湯を切り、フライパンに加える」: the food just drained
                self.filled.append("objects = " + ", ".join(f for f, _ in pairs) + " (drained just before)")
        if not pairs and self.db.prerequisites and self.db.prerequisites[-1][0] == self.step \
                and self.db.prerequisite_pairs and self.db.prerequisite_pairs[-1]:
            # 「えびは背ワタを取り、ボウルに入れる」: what the step has just prepared
            pairs = [(f, s) for f, s in self.db.prerequisite_pairs[-1] if food_in(self.db, f, s)]
            if pairs:
                self.filled.append("objects = " + ", ".join(f for f, _ in pairs) + " (the step's previous preparation)")
        worked = self.db.person_worked
        if not pairs and worked is not None and worked[0] == self.step:
            # 「豆腐は手で大きめにちぎって同じフライパンに入れ」: the food a person has just worked on in this step
            pairs = [(f, s) for f, s in worked[1] if food_in(self.db, f, s) and s != target_name]
            if pairs:
                self.filled.append("objects = " + ", ".join(f for f, _ in pairs) + " (a person's task of the step "
                                   "worked them)")
        if not pairs and self.op == "add" and (waiting := self.waiting_for_the_pan(None, into=target_name)):
            # 「フライパンにサラダ油を入れて温めて、…入れて焼きます」: into the pan holding only its oil, the food waiting
            pairs = [(f, waiting) for f in self.db.object(waiting).contents]
            self.filled.append(f"objects = contents of {waiting} (the food prepared before; {target_name} holds no "
                               f"solid food)")
        if not pairs:
            # naming no food, a task takes every ingredient not yet used only when its sentence says so (規定量,
            # 材料をすべて: collective_words.tsv); else the food just worked on, the current mixture
            collective = (self.step, self.index) in self.db.collective
            pairs = self.unused_ingredients() if collective else []
            if pairs:
                self.filled.append("objects = " + ", ".join(f for f, _ in pairs) + " (ingredients not yet used)")
            elif self.db.current_container and self.db.current_container != target_name:
                current = self.db.current_container
                pairs = [(f, current) for f in self.db.object(current).contents]
                self.filled.append(f"objects = contents of {current} (current mixture)")
            previous = self.db.previous_container
            if not pairs and target is None and self.op == "pour" and previous is not None \
                    and self.db.object(previous).role == "plate" and self.db.object(previous).contents \
                    and self.db.object(target_name).contents and target_name != previous:
                # 「器に盛り、(3)のあんを温め直してかける」: what the cookware in use holds is poured over the dish
                pairs = [(f, target_name) for f in self.db.object(target_name).contents]
                self.forget_current_guess(target_name)
                self.filled.append(f"objects = contents of {target_name}; target = {previous} (the dish served before)")
                target_name = previous
            if not pairs:
                if collective:
                    return self.fail("nothing to put in: every ingredient is used and no mixture is ready")
                return self.fail(f"{self.task.operation} names no food, and no food was just worked on in another "
                                 f"container than {target_name}")
        named_foods = list(pairs)
        pairs = [(f, s) for f, s in pairs if s != target_name]
        if not pairs and named[2]:
            # 「溶き卵を流し入れる」 into the pan in use: the beaten egg is the other mixture, not the pan's contents
            saved = list(self.filled)
            again, reason = self.foods(avoid=target_name)
            pairs = [(f, s) for f, s in again if s != target_name] if not reason else []
            first_guess = f"= contents of {target_name}"
            self.filled[:] = saved if not pairs else \
                [line for line in self.filled if not line.endswith(first_guess) or line not in saved]
        if not pairs and target is None and named_foods:
            dish = self.dish_before(target_name)
            if dish is not None:  # 「器に盛り、混ぜ合わせた☆をかける」: the dressing just mixed goes onto the dish
                self.forget_current_guess(target_name)
                self.filled.append(f"target = {dish} (in use before {', '.join(dict.fromkeys(f for f, _ in named_foods))}"
                                   f" were mixed in {target_name})")
                pairs, target_name = named_foods, dish
        if not pairs:
            return self.fail(f"the food is already in {target_name}")
        sources = tuple(dict.fromkeys(s for _, s in pairs))
        if tool is not None and not tool_can(self.db, tool.name, self.op):
            # the source is poured, which needs no tool: a T word attached to the task from a state clause
            # (「箸がささる程度になったらこんにゃくを入れ」: spec 3a rule 5) names no tool the robot must use
            self.filled.append(f"tool {_label_of(self.db, tool.name)} not used: it cannot {self.op}, the source is "
                               "poured")
            tool = None
        serving = serving_tool_word(self.op, self.db.model_of(sources[0])) if tool is None and len(sources) == 1 \
            else None
        if serving is not None:  # 「煮汁をかける」 out of the pot: ladled, not the pot carried full over the plate
            tool = self.db.find_word("T", serving)
            if tool is None:
                return self.fail(f"{self.task.operation} out of {_label_of(self.db, sources[0])} is done with "
                                 f"{serving}, and the kitchen has none")
            self.filled.append(f"tool = {tool.name} ({self.task.operation} out of {sources[0]})")
        return ResolvedTask(self.step, self.index, self.task.operation, sources=sources,
                            foods=tuple(f for f, _ in pairs), target=target_name,
                            tool=tool.name if tool else None, heat=self.heat(self._heater_name(target_name)),
                            heater=self._heater_name(target_name), duration_s=self.duration(),
                            modifiers=self.modifiers(), filled=tuple(self.filled))

    def waiting_for_the_pan(self, destination, into: str | None = None) -> str | None:
        """For a transfer naming no food whose verb puts food into the cookware in use (並べる: transfer_senses.tsv
        ``into``), when that is on a heater holding no solid food (only the oil it heats): the latest mixture made
        on no heater that still holds food (the patties shaped in the bowl), else None; not for one naming a heat
        level (「弱火に戻す」 returns the heat, not food).  ``into``: for an add naming no food, the pan it goes into
        (「…油を入れて温めて、…から入れて焼きます」)."""
        current = into if into is not None else self.db.current_container
        if (into is None and transfer_sense(_verb(self.task)) != "into") or current is None \
                or self.db.heater_for(current) is None or self.task.of_type(CodeType.C) \
                or (destination is not None and destination.name != current) \
                or any(self.is_solid(f) for f in self.db.object(current).contents):
            return None
        mixture = self.db.latest_mixture(exclude=current)
        if mixture is None or self.db.heater_for(mixture) is not None:
            return None
        return mixture

    def waiting_after_take_out(self) -> list[tuple[str, str]]:
        """(food, container) of the foods the last drain or take-out left waiting in their containers (drained into a
        colander, taken into cold water), when no cookware on a heater holds food and the container in use holds none
        (the pot was emptied with them) or is an ingredient's container (a dressing mixed in its own), else []."""
        drained = self.db.drained_out
        current = self.db.current_container
        if drained is None or (current is not None and self.db.object(current).contents
                               and self.db.object(current).role != "ingredient_bowl") \
                or any(o.contents and o.role != "ingredient_bowl" and self.db.heater_for(o.name) is not None
                       for o in self.db.objects):
            return []
        return [(f, home) for f, home in drained[2] if food_in(self.db, f, home)]

    def prepared_just_before(self) -> list[tuple[str, str]]:
        """(food, container) of the foods the latest preparation left in their ingredient containers, when it is of
        this step or the robot has put nothing anywhere yet (「鶏むね肉は皮を取り除く。…耐熱皿にのせ」), else []."""
        db = self.db
        if not db.prerequisites or not db.prerequisite_pairs or not db.prerequisite_pairs[-1]:
            return []
        if db.prerequisites[-1][0] != self.step and db.current_container is not None:
            return []
        return [(f, s) for f, s in db.prerequisite_pairs[-1]
                if food_in(db, f, s) and db.object(s).role == "ingredient_bowl"]

    def forget_current_guess(self, target_name: str) -> None:
        """Take back the resolution log's guess that ``target_name``, the container in use, is the target."""
        self.filled[:] = [line for line in self.filled if line != f"target = {target_name} (current container)"]

    def drained_just_before(self) -> tuple[tuple[str, str], ...]:
        """(food, home) of the foods the task just before this one drained into a colander (they wait at home), or
        () when it drained none."""
        drained = self.db.drained_out
        return drained[2] if drained is not None and drained[:2] == (self.step, self.index - 1) else ()

    def dish_before(self, mixture: str) -> str | None:
        """The container in use before ``mixture`` (a bowl on no heater where foods named by a put-in task were just
        mixed, with no container named): the dish or cookware it goes into, when that still holds food and accepts
        more (preconditions.ACCEPTING_ROLES), else None."""
        from kitchen_planner.planning.preconditions import ACCEPTING_ROLES

        previous = self.db.previous_container
        if previous is None or previous == mixture or self.db.heater_for(mixture) is not None \
                or self.db.object(mixture).last_operation not in MIXING_OPERATIONS:
            return None
        obj = self.db.object(previous)
        return previous if obj.contents and obj.role in ACCEPTING_ROLES else None

    def _heater_name(self, name: str | None) -> str | None:
        if name is None:
            return None
        heater = self.db.heater_for(name)
        return heater.name if heater else None

    def implied_cookware(self, on_heater: bool) -> ObjectState | None:
        """The cookware an operation implies when the recipe names none (炒める: a frying pan), if the kitchen has it."""
        return self.implied_by(self.op, on_heater)

    def implied_by(self, operation: str, on_heater: bool) -> ObjectState | None:
        """The cookware ``operation`` implies, the first one of the kitchen not ``busy`` (a second pot while the
        first simmers on), noted in ``filled``."""
        implied = implied_cookware(operation)
        code_type, word = implied if implied is not None else (None, None)
        candidates = self.db.all_realising(code_type, word) if word else ()
        obj = next((o for o in candidates if o.name != self.db.busy), None)
        if obj is None and candidates:
            self.busy_reason = f"{self.db.busy} is still cooking and the kitchen has no other {word} ({operation})"
        if obj is None or (on_heater and self.db.heater_for(obj.name) is None):
            return None
        busy = f"; {self.db.busy} is still cooking" if self.db.busy in {o.name for o in candidates} else ""
        self.filled.append(f"cookware = {obj.name} ({operation} implies {word}{busy})")
        return obj

    def working_container(self, pairs, heated: bool) -> str | None:
        """Where an operation on ``pairs`` happens when no container is named: the container already holding
        them, else the current cookware (on a heater when ``heated``), else the cookware the operation implies."""
        raw = [s for _, s in pairs if self.db.object(s).role == "ingredient_bowl"]
        cooking = [s for _, s in pairs if s not in raw]
        if cooking and (not heated or self.db.heater_for(cooking[0]) is not None):
            self.filled.append(f"container = {cooking[0]} (holds {pairs[0][0]})")
            return cooking[0]
        current = self.db.current_container
        foods = {f for f, _ in pairs}
        if not heated and raw and not cooking and len(foods) >= 2 and self.op in MIXING_OPERATIONS \
                and current is not None and self.db.heater_for(current) is not None \
                and (self.step, self.index) not in dict(self.db.upcoming):
            # 「Bは混ぜ合わせておく」 while the pork boils: raw foods named together are mixed with each other, apart
            # from what cooks (in their shared container, else an empty bowl), never into the pot in use; not when
            # the sentence cooks them next (「1をほぐしながら炒める」: mixed in the pan it stir-fries in)
            if len(set(raw)) == 1:
                self.filled.append(f"container = {raw[0]} (holds {', '.join(sorted(foods))}; {current} is cooking)")
                return raw[0]
            bowl = self.free_bowl()
            if bowl is None:
                self.busy_reason = (f"{', '.join(f for f, _ in pairs)} are in separate containers and the kitchen has "
                                    f"no empty bowl to mix them in ({current} is cooking)")
            return bowl
        if current is not None and self.db.object(current).role != "ingredient_bowl" and \
                (not heated or self.db.heater_for(current) is not None) and self.mixable(current):
            self.filled.append(f"container = {current} (current container)")
            return current
        if not heated and raw and not cooking and self.op in MIXING_OPERATIONS:
            # 「白身を切る」 of eggs still in their ingredient container, 「混ぜ合わせた☆」 after serving: a mixture is
            # made in a bowl (they are put in first), not in the small container the mise-en-place left them in
            bowl = self.free_bowl()
            if bowl is not None:
                return bowl
        if not heated and len(set(raw)) == 1 and not cooking:
            self.filled.append(f"container = {raw[0]} (holds {pairs[0][0]})")
            return raw[0]
        implied = self.implied_cookware(on_heater=heated)
        return implied.name if implied is not None else None

    def mixable(self, name: str) -> bool:
        """Whether a tool can work food in ``name`` (a plate is flat: preconditions.MIXING_ROLES)."""
        from kitchen_planner.planning.preconditions import MIXING_ROLES

        return self.db.object(name).role in MIXING_ROLES

    def latest_mixable(self) -> str | None:
        """The container a tool can work in that last received a step's result and still holds food."""
        for _, name in reversed(self.db.step_results):
            obj = self.db.object(name)
            if obj.contents and obj.role != "ingredient_bowl" and self.mixable(name):
                return name
        return None

    def free_bowl(self) -> str | None:
        """An empty container not on a heater that food can be mixed in (the mixing bowl), noted in ``filled``."""
        for obj in self.db.objects:
            if obj.role == "cookware" and not obj.contents and self.db.heater_for(obj.name) is None \
                    and self.mixable(obj.name) and self.db.lid_covering(obj.name) is None:
                self.filled.append(f"container = {obj.name} (an empty bowl: the foods are in their own containers)")
                return obj.name
        return None

    def incoming(self, pairs, target_name: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
        """(sources, foods) of ``pairs`` still in ingredient containers other than the target: put in first."""
        moving = [(f, s) for f, s in pairs if s != target_name and self.db.object(s).role == "ingredient_bowl"]
        if moving:
            self.filled.append("first puts in " + ", ".join(f for f, _ in moving))
        return tuple(dict.fromkeys(s for _, s in moving)), tuple(f for f, _ in moving)

    def resolve_mixing(self) -> ResolvedTask:
        named = self.named_parts()
        if isinstance(named, ResolvedTask):
            return named
        target, tool, pairs = named
        heated = self.op == "stir_fry"
        shared = {s for _, s in pairs}
        if target is not None and not self.mixable(target.name) and len(shared) == 1 and not target.contents \
                and self.db.object(next(iter(shared))).role == "ingredient_bowl" and len(pairs) >= 2:
            # 「Bは小さめの器に合わせておく」 with 器 read as the plate, which is flat: the foods named together are
            # mixed in the container they share (a vessel of their own), the empty plate left for serving
            target_name = next(iter(shared))
            self.filled.append(f"container = {target_name} (holds {', '.join(f for f, _ in pairs)}; {target.name} "
                               f"is flat: they are mixed in their own container)")
        elif target is not None:
            target_name = target.name
        elif pairs and (self.step, self.index) in self.db.stirred_first and len({s for _, s in pairs}) == 1 \
                and self.db.object(pairs[0][1]).role == "ingredient_bowl":
            target_name = pairs[0][1]  # 「水溶き片栗粉をもう一度混ぜてから回し入れる」: stirred where it is, then poured
            self.filled.append(f"container = {target_name} (stirred in its own container; the next task puts it in)")
        elif pairs:
            target_name = self.working_container(pairs, heated)
            if target_name is None:
                return self.fail(self.busy_reason or f"no container named for {self.task.operation} and none holds "
                                 f"{', '.join(f for f, _ in pairs)}{' on a heater' if heated else ''}")
        elif self.db.current_container and self.mixable(self.db.current_container):
            target_name = self.db.current_container
            self.filled.append(f"container = {target_name} (current container)")
        elif self.db.current_container and self.latest_mixable() is not None:
            target_name = self.latest_mixable()  # the food was served: the mixture still being made
            self.filled.append(f"container = {target_name} (the latest mixture; {self.db.current_container} is flat)")
        else:
            implied = self.implied_cookware(on_heater=heated)
            if implied is None:
                return self.fail("nothing to mix: no container holds food yet")
            target_name = implied.name
        if heated and self.db.heater_for(target_name) is None:
            return self.fail(f"stir_fry needs cookware on a heater; {target_name} is not on one")
        sources, foods = self.incoming(pairs, target_name)
        on_heater = self.db.heater_for(target_name) is not None
        if self.substituted is not None and on_heater:  # 木べらで混ぜる in a pot: the turner stands in, not the whisk
            line, word, why = self.substituted
            heated_tool = self.default_tool(on_heater=True)
            if heated_tool is not None and heated_tool != tool:
                tool = heated_tool
                self.filled[line] = f"tool = {tool.name} in place of {word} ({why})"
        if tool is None:
            tool = self.default_tool(on_heater=on_heater)
            if tool is None:
                return self.fail(f"no tool named and the layout has no {default_tool_word(self.op)}")
            self.filled.append(f"tool = {tool.name}")
        heater_name = self._heater_name(target_name)
        heat = self.heat(heater_name)
        if heated and heat is None and heater_name is not None and self.db.object(heater_name).heat in (None, "off"):
            heat = DEFAULT_HEAT  # 炒める is mixing on a heated pan: as a heater operation, it switches the heater on
            self.filled.append(f"heat = {DEFAULT_HEAT} (heater was off)")
        return ResolvedTask(self.step, self.index, self.task.operation, sources=sources, foods=foods,
                            target=target_name, tool=tool.name, heater=heater_name, heat=heat,
                            duration_s=self.duration(), modifiers=self.modifiers(), filled=tuple(self.filled))

    def resolve_heater(self) -> ResolvedTask:
        target, reason = self.cookware((CodeType.E, CodeType.U))
        if reason:
            return self.fail(reason)
        # 「鍋に油を熱する」 puts the oil in first; heat_off acts on the heater only
        pairs, reason = self.foods() if self.op != "heat_off" else ([], None)
        if reason:
            pairs = []
        if self.op == "parboil" and all(self.db.object(s).role != "ingredient_bowl" for _, s in pairs) \
                and self.db.prerequisites and self.db.prerequisites[-1][0] == self.step:
            # 「ブロッコリーは小房に分け、熱湯でゆでる」: what is boiled is the food the step has just prepared
            prepared = [(f, s) for f, s in self.db.prerequisite_pairs[-1]
                        if food_in(self.db, f, s) and self.db.object(s).role == "ingredient_bowl"]
            if prepared:
                self.filled.append("food = " + ", ".join(f for f, _ in prepared) + " (the step's previous preparation)")
                pairs = list(pairs) + prepared
        if target is not None:
            target_name = target.name
        elif pairs:
            target_name = self.working_container(pairs, heated=True)
            if target_name is None:
                return self.fail(self.busy_reason or
                                 f"no cookware named and none on a heater holds {', '.join(f for f, _ in pairs)}")
        else:
            target_name = self.db.current_container
            if target_name is None:
                implied = self.implied_cookware(on_heater=True)
                if implied is None:
                    return self.fail(self.busy_reason or "no cookware named and nothing is on a heater")
                target_name = implied.name
            else:
                self.filled.append(f"cookware = {target_name} (current container)")
        if self.op == "heat_off" and target is None and self.db.heater_for(target_name) is None:
            switched_on = self.switched_on_cookware()
            if switched_on is not None:  # 「器に盛り、火を止める」: the food was served; the heater left on goes off
                self.filled[-1:] = [f"cookware = {switched_on} (its heater is the one on; {target_name} is on none)"]
                target_name = switched_on
        heater = self.db.heater_for(target_name)
        if heater is None:
            return self.fail(f"{target_name} is not on a heater")
        sources, foods = self.incoming(pairs, target_name)
        heat = self.heat(heater.name)
        if heat is None:
            heat = DEFAULT_HEAT_BY_OPERATION.get(self.op)
        if heat is None and heater.heat in (None, "off"):
            heat = DEFAULT_HEAT
            self.filled.append(f"heat = {DEFAULT_HEAT} (heater was off)")
        return ResolvedTask(self.step, self.index, self.task.operation, sources=sources, foods=foods,
                            target=target_name, heater=heater.name,
                            heat=heat, duration_s=self.duration(), modifiers=self.modifiers(),
                            filled=tuple(self.filled))

    def switched_on_cookware(self) -> str | None:
        """The cookware (or heater) on the one heater that is switched on, the latest used first; None when no
        heater, or more than one, is on (which to switch off is then not known)."""
        from kitchen_planner.planning.preconditions import HEAT_ON

        on = [o.name for o in self.db.objects if o.role == "heater" and o.heat in HEAT_ON]
        if len(on) != 1:
            return None
        for _, name in reversed(self.db.step_results):
            if self.db.heater_for(name) is not None and self.db.heater_for(name).name == on[0]:
                return name
        used = [o.name for o in self.db.objects if o.support == on[0] and o.last_operation is not None]
        return used[0] if len(used) == 1 else on[0]

    def resolve_wait(self) -> ResolvedTask:
        target, reason = self.cookware((CodeType.E, CodeType.U))
        if reason:
            return self.fail(reason)
        if target is None:
            pairs, reason = self.foods()
            raw = bool(pairs) and all(self.db.object(s).role == "ingredient_bowl" for _, s in pairs)
            if raw or (not reason and not pairs and self.db.current_container is None):
                return self.resolve_prerequisite()  # soaking or resting an ingredient is mise-en-place
        target_name = target.name if target else self.db.current_container
        return ResolvedTask(self.step, self.index, self.task.operation, target=target_name,
                            duration_s=self.duration(), modifiers=self.modifiers(), filled=tuple(self.filled))

    def resolve_flip(self) -> ResolvedTask:
        tool, reason = self.tool()
        if reason:
            return self.fail(reason)
        target, reason = self.cookware((CodeType.E, CodeType.U))
        if reason:
            return self.fail(reason)
        target_name = target.name if target else None
        if target_name is None:
            target_name, reason = self.food_on_heater()
            if reason:
                return self.fail(reason)
            self.filled.append(f"food = contents of {target_name} (on the heater)")
        if tool is None:
            tool = self.default_tool()
            if tool is None:
                return self.fail("no turner in the layout")
            self.filled.append(f"tool = {tool.name}")
        foods = self.db.object(target_name).contents
        return ResolvedTask(self.step, self.index, self.task.operation, foods=foods, target=target_name,
                            tool=tool.name, heater=self._heater_name(target_name), modifiers=self.modifiers(),
                            filled=tuple(self.filled))

    def resolve_transfer(self) -> ResolvedTask:
        named = self.named_parts()
        if isinstance(named, ResolvedTask):
            return named
        destination, tool, pairs = named
        if destination is None and any(c.role == Role.TARGET for c in self.task.of_type(CodeType.A, CodeType.F)):
            # 「盛ったご飯の上にのせる」: a food the task puts things on (a に complement) names the destination, the
            # container holding it; what moves is the other food named, else the food on the heater
            onto, moved, receiving, reason = self.foods_put_on()
            if not reason and receiving:
                destination = self.db.object(receiving[0])
                pairs = moved
                self.filled.append(f"destination = {destination.name} (holds "
                                   f"{', '.join(f for f, s in onto if s == destination.name)})")
        if destination is None:
            taken = self.taken_into_liquid()
            if taken is not None:
                return taken
        current = self.db.current_container
        if pairs and transfer_sense(_verb(self.task)) == "into" and current is not None \
                and all(s == current for _, s in pairs) and (destination is None or destination.name == current):
            # 「タネを並べ入れる」 into the pan in use: the patty mixture is the other mixture, not the pan's oil
            saved = list(self.filled)
            again, reason = self.foods(avoid=current)
            if not reason and again and all(s != current for _, s in again):
                pairs = again
                self.filled[:] = [line for line in saved if not line.endswith(f"= contents of {current}")] \
                    + self.filled[len(saved):]
            else:
                self.filled[:] = saved
        if pairs:
            source = pairs[0][1]
            source_obj = self.db.object(source)
            if destination is None and transfer_sense(_verb(self.task)) == "aside" \
                    and source_obj.role not in ("ingredient_bowl", "heater") and self.db.heater_for(source) is None:
                # 「取り出しておいた卵を戻し入れる」: the food was taken out before; it waits in a container on no heater
                return self.fail(f"{', '.join(f for f, s in pairs if s == source)} is out already: it waits in "
                                 f"{source}, on no heater (taken out before), so there is nothing to take it out of")
        elif (drained := self.drained_just_before()) and all(food_in(self.db, f, h) for f, h in drained):
            # 「ザルで湯を切り、ボウルに移す」: the food just drained, waiting in its container
            pairs = list(drained)
            source = pairs[0][1]
            self.filled.append("food = " + ", ".join(f for f, _ in pairs) + " (drained just before)")
        elif prepared := self.prepared_just_before():
            # 「豆腐はキッチンペーパーで包み、耐熱皿にのせ」, 「鶏肉は…切って、そのまま上にのせる」: the food a person has just
            # prepared, not the food on the heater
            pairs = prepared
            source = pairs[0][1]
            self.filled.append("food = " + ", ".join(f for f, _ in pairs) + " (the step's previous preparation)")
        elif (waiting := self.waiting_for_the_pan(destination)) is not None:
            # 「フライパンに油を熱して並べる」: the pan holds only what it was heated with (oil); what goes in is the
            # mixture made before (the patties), not the oil onto the plate
            pairs = [(f, waiting) for f in self.db.object(waiting).contents]
            source = waiting
            self.filled.append(f"food = contents of {waiting} (the mixture made before; "
                               f"{self.db.current_container} holds no solid food)")
        elif (waiting_out := self.waiting_after_take_out()):
            # 「冷水にとって…絞る。…器に盛り」: nothing cooks; the food a person took out is what is served
            pairs = waiting_out
            source = pairs[0][1]
            self.filled.append("food = " + ", ".join(f for f, _ in pairs) + " (taken out before, waiting)")
        else:
            source, reason = self.food_on_heater()
            if reason:
                return self.fail(reason)
            sense = transfer_sense(_verb(self.task))
            if destination is None and sense == "aside" and self.db.heater_for(source) is None:
                # 「(レンジから)取り出して粗熱を取る」: out of an appliance, in its container; no cooking to take it from
                return self.fail(f"{self.task.operation} names no food and no destination, and the food in {source} "
                                 f"is on no heater: it is taken out of an appliance in its container, nothing to move")
            self.filled.append(f"food = contents of {source}")
            pairs = [(f, source) for f in self.db.object(source).contents]
            before = {self.db.ingredient_named(w) for w in dict(self.db.named_before).get((self.step, self.index), ())}
            some = [(f, s) for f, s in pairs if f in before and self.is_solid(f)]  # not the salt sprinkled on it
            if some and len(some) < len(pairs):
                # 「ししとうも一緒に焼いて、焼けたら先に取り出し」: the food its sentence just named, not the whole pan
                pairs = some
                self.filled[-1] = f"food = {', '.join(f for f, _ in some)} (named before in the sentence) from {source}"

        current = self.db.current_container
        sense = transfer_sense(self.task.verb.word if self.task.verb is not None else None)
        if sense == "within" and (destination is None or destination.name == source) \
                and (source == current or destination is not None or self.db.heater_for(source) is not None):
            # 「具を広げる」, 「野菜を端に寄せる」: the food is worked inside the container it is in with the tool, not
            # served (planning/within.py)
            from kitchen_planner.planning.within import resolve_within

            return resolve_within(self, source, pairs)
        # not listed: an ingredient, or a mixture not yet cooked (from no heater) into the cookware in use when
        # that is on a heater (生地をお玉で落とす: into the pan); cooked food onto the plate
        uncooked = self.db.object(source).role != "ingredient_bowl" and self.db.heater_for(source) is None \
            and current is not None and self.db.heater_for(current) is not None
        into = sense in ("into", "within") or (sense is None and (self.db.object(source).role == "ingredient_bowl" or uncooked))
        if sense == "aside":
            self.filled.append("set aside: the cookware stays in use")
        if destination is None and into and current is not None \
                and current != source and self.db.object(current).role != "ingredient_bowl":
            destination = self.db.object(current)  # 肉を並べる, 戻し入れる: into the cookware in use
            self.filled.append(f"destination = {current} (current container)")
        if destination is None and current in self.db.lined and current != source and sense != "aside":
            destination = self.db.object(current)  # 「アルミ箔を広げ…平におく」: onto the sheet laid (planning/sheets.py)
            self.filled.append(f"destination = {current} (the sheet laid in it)")
        if destination is None:
            plate = next((o for o in self.db.objects if o.role == "plate"), None)
            if plate is None:
                return self.fail("no destination named and the layout has no plate")
            destination = plate
            self.filled.append(f"destination = {plate.name}")
        if destination.name == source:
            return self.fail(f"the food is already in {source}")
        if (self.step, self.index) in self.db.liquid_after and self.db.object(source).role == "cookware":
            solids = [(f, s) for f, s in pairs if s != source or self.is_solid(f)]
            if solids and len(solids) < len(pairs):  # 「器に盛り、煮汁をかける」: the pieces now, the liquid after
                self.filled.append(f"the solid pieces only: the liquid stays in {source} to be poured after")
                pairs = solids
        source_obj = self.db.object(source)
        taken = {f for f, s in pairs if s == source}
        # a pan is poured out whole; some of what it holds (鶏肉を取り出す) is lifted out with a tool
        some_of = source_obj.role != "ingredient_bowl" and bool(taken) and taken < set(source_obj.contents)
        needs_turner = source_obj.role == "heater" or not _grabbable(self.db, source_obj) or some_of
        serving = serving_tool_word(self.op, self.db.model_of(source)) if tool is None else None
        if serving is not None:  # 「器に盛る」 from the pot: a ladle, not the whole pot carried over the plate
            tool = self.db.find_word("T", serving)
            if tool is None:
                return self.fail(f"food is served out of {_label_of(self.db, source)} with {serving}, and the "
                                 f"kitchen has none")
            self.filled.append(f"tool = {tool.name} (served out of {source})")
        if tool is None and needs_turner:
            tool = self.default_tool()
            if tool is None:
                return self.fail(f"{source} cannot be lifted and the layout has no turner")
            self.filled.append(f"tool = {tool.name}")
        return ResolvedTask(self.step, self.index, self.task.operation, sources=(source,),
                            foods=tuple(f for f, s in pairs if s == source), target=destination.name,
                            tool=tool.name if tool else None, heater=self._heater_name(source),
                            modifiers=self.modifiers(), filled=tuple(self.filled))


    def taken_into_liquid(self) -> ResolvedTask | None:
        """「茹でて冷水にとる」: a transfer onto a liquid still in its ingredient container (冷水, 氷水: an A-coded food
        the task names as its target) takes the food cooking in cookware on a heater out into that container.  An
        ingredient's container accepts no food from the robot (preconditions.ACCEPTING_ROLES), so a person does it
        during cooking; the tracked state has the solid food waiting in the liquid's container (the next tasks work
        it there) and what it cooked in poured away (as draining into a colander does).  None when the task names no
        such liquid."""
        onto, moved, _, reason = self.foods_put_on()
        liquids = [(f, s) for f, s in onto if (f, s) not in moved and self.db.is_a_coded(f)
                   and self.db.object(s).role == "ingredient_bowl"]
        if reason or len({s for _, s in liquids}) != 1:
            return None
        into = liquids[0][1]
        cooking = [(f, s) for f, s in moved if self.db.object(s).role != "ingredient_bowl"]
        if not cooking and not moved:
            source, _ = self.food_on_heater()
            cooking = [(f, source) for f in self.db.object(source).contents] if source is not None else []
        cooking = [(f, s) for f, s in cooking if self.db.heater_for(s) is not None and self.is_solid(f)]
        if not cooking:
            return None
        out = tuple((s, f, into) for f, s in cooking)
        foods = ", ".join(f for f, _ in cooking)
        # what it cooked in (the salted water) is poured away with it, as a drain into a colander pours it
        gone = tuple((s, f) for s in dict.fromkeys(s for _, s in cooking) for f in self.db.object(s).contents
                     if not self.is_solid(f))
        reason = (f"{self.task.operation} of {foods} out of {', '.join(dict.fromkeys(s for _, s in cooking))} into "
                  f"{liquids[0][0]} (in {into}; {', '.join(f for _, f in gone) or 'nothing'} poured away): an "
                  f"ingredient's container accepts no food from the robot, so a person does it: {DURING_COOKING}")
        return DrainedTask(self.step, self.index, self.task.operation, executable=False, reason=reason,
                           modifiers=self.modifiers(), filled=tuple(self.filled), out=out, drained=gone)


@functools.lru_cache(maxsize=1)
def _food_part_words() -> frozenset[str]:
    """Parts of a food a step names alone (軸, かさ, 身: vocab/phrases/food_parts.tsv)."""
    from kitchen_planner.analysis.phrases import default_phrases

    return frozenset(default_phrases()["food_parts"].patterns("part"))


#: Text in brackets after an ingredient's name: a note on its cut or use (（みじん切り）, (カレー用)), not its name.
_NAME_NOTE = re.compile(r"[（(［\[【][^）)］\]】]*[）)］\]】]")


def _without_notes(name: str) -> str:
    """An ingredient's listed name without its bracketed notes (牛すね肉（カレー・シチュー用）: 牛すね肉)."""
    return _NAME_NOTE.sub("", name).strip() or name


def _note_food(name: str) -> str | None:
    """The food a listed name's note says the line is for (水（片栗粉用）: 片栗粉; 水（黒みつ用）: 黒みつ), else None."""
    match = re.search(r"[（(]([^（()）]+?)用[）)]", name)
    return match.group(1) if match else None


def _voiced(character: str) -> str:
    """The kana with the voicing mark (ひ: び; rendaku in compounds), or the character itself."""
    import unicodedata

    voiced = unicodedata.normalize("NFC", character + "\u3099")
    return voiced if len(voiced) == 1 else character


def _short_form_of(word: str, name: str) -> bool:
    """Whether food word ``word`` is a short form of listed name ``name`` (longer, same last character, and the
    same first character or the name ends with the word, its first kana voiced or not)."""
    if len(name) <= len(word) or not name.endswith(word[-1]):
        return False
    return name[0] == word[0] or name.endswith(word) or name.endswith(_voiced(word[0]) + word[1:])


def _label_of(db: ObjectDatabase, name: str) -> str:
    """``name (word)`` of an object with a vocabulary word, else its name."""
    word = db.object(name).vocab_word
    return f"{name} ({word})" if word and word != name else name


def food_in(db: ObjectDatabase, food: str, container: str) -> bool:
    """Whether ``container`` still holds ``food``."""
    return food in db.object(container).contents


def _grabbable(db: ObjectDatabase, obj: ObjectState) -> bool:
    if obj.role == "ingredient_bowl":
        return True
    for row in db.cookware_rows:
        if f"{row.code_type}{row.id}" == obj.code:
            return row.grab
    return obj.role in ("cookware", "plate", "tool")


def _ref_number(word: str) -> int | None:
    match = re.match(r"@(\d+)", word)
    return int(match.group(1)) if match else None


def resolve_recipe(database: ObjectDatabase, analysis: RecipeAnalysis
                   ) -> tuple[tuple[ResolvedTask, ...], tuple[ObjectDatabase, ...]]:
    """Resolve every task in order; returns the resolved tasks and the database before each one (and the final one)."""
    resolved: list[ResolvedTask] = []
    snapshots: list[ObjectDatabase] = [database]
    for step in analysis.steps:
        for index, task in enumerate(step.tasks):
            item = database.resolve(step.n, index, task)
            resolved.append(item)
            database = database.apply(item)
            snapshots.append(database)
    return tuple(resolved), tuple(snapshots)
