"""What must hold before an operation is carried out, checked against the object database's tracked state.

Each executable operation states its preconditions (issue 10, item 4): flip needs food on a heated
surface and a turner; cover needs a free lid that fits an uncovered container (or, to uncover, the lid on
it); mix needs a container holding food and a mixing tool; pour needs a source
holding food and a target that accepts it; and so on.  :func:`unmet` returns the first one that
does not hold, as a sentence naming the objects, or None.  The resolver (objects.py) calls it on
every task it has filled in, so a task is refused with its reason rather than executed on
whatever container is at hand.  Drake-free.

What a model can do is data about the model (its shape), kept here beside the rules that read it:
:data:`TOOL_USES` (which operations a hand tool's head is made for) and :data:`ACCEPTING_ROLES`
(which kinds of object food may be put into).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from kitchen_planner.types import ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import ObjectDatabase

#: Operations each tool model is made for (models/sdf/<model>.sdf): a turner's flat blade goes under
#: food and stirs a pan; a whisk's wire head beats and mixes; a ladle's cup scoops and pours liquids; tongs
#: (菜箸 too) stir a pan, turn food over and lift it out; a rubber spatula folds and scrapes; a spoon stirs
#: and spoons small amounts.  Kneading (練る, こねる: planning/tool_work.py) works a paste or minced meat with a
#: solid head (a blade, a spatula, a spoon; a whisk beats butter soft, 泡立て器で練る); crushing (つぶす) presses
#: it with a flat back (a turner's blade, a spoon's or a ladle's back); tongs' two thin tips do neither.
TOOL_USES = {
    "turner": frozenset({"flip", "transfer", "serve", "stir_fry", "mix", "dissolve", "knead", "crush"}),
    "whisk": frozenset({"mix", "whisk", "dissolve", "knead"}),
    "ladle": frozenset({"add", "pour", "transfer", "serve", "mix", "dissolve", "stir_fry", "simmer", "skim", "crush"}),
    "tongs": frozenset({"mix", "stir_fry", "transfer", "serve", "flip"}),
    "rubber_spatula": frozenset({"mix", "dissolve", "stir_fry", "transfer", "serve", "knead", "crush"}),
    "spoon": frozenset({"mix", "dissolve", "add", "pour", "sprinkle", "serve", "knead", "crush"}),
    "paper_towel": frozenset({"wipe"}),  # folded kitchen paper: its pad wipes a pan's floor (planning/wiping.py)
}
#: Object roles that accept food put into them (an ingredient container is a source only: it holds one
#: prepared ingredient or group, as the mise-en-place left it).
ACCEPTING_ROLES = frozenset({"cookware", "plate", "heater"})
#: Object roles whose contents a tool can work (mix, whisk, dissolve, knead, crush); a plate is flat.
MIXING_ROLES = frozenset({"cookware", "ingredient_bowl", "heater"})
#: Heat ids that mean a heater is on.
HEAT_ON = frozenset({"high", "medium", "low", "simmer", "heated", "preheat"})


def unmet(database: "ObjectDatabase", task: ResolvedTask) -> str | None:
    """The first precondition of ``task`` that the state in ``database`` does not meet, or None."""
    if getattr(task, "appliance", ""):  # into an appliance the robot loads (planning/appliances.py)
        from kitchen_planner.planning.appliances import loading_unmet

        return loading_unmet(database, task)
    if getattr(task, "folded", False):  # rolled over with the flip (planning/folding.py)
        from kitchen_planner.planning.folding import fold_unmet

        return fold_unmet(database, task)
    if getattr(task, "moved_within", False):  # food worked where it is (planning/within.py)
        from kitchen_planner.planning.within import within_unmet

        return within_unmet(database, task)
    if getattr(task, "wiped", False):  # the paper drawn over a container's floor (planning/wiping.py)
        from kitchen_planner.planning.wiping import wipe_unmet

        return wipe_unmet(database, task)
    if getattr(task, "lifted", False):  # lifted off a flat container with the turner (planning/lifting.py)
        from kitchen_planner.planning.lifting import lifting_unmet

        return lifting_unmet(database, task)
    check = _CHECKS.get(task.operation)
    return check(database, task) if check is not None else None


def tool_can(database: "ObjectDatabase", tool: str, operation: str) -> bool:
    """Whether the tool object ``tool`` (by its model) is made for ``operation``."""
    return operation in TOOL_USES.get(database.model_of(tool), frozenset())


def _label(database: "ObjectDatabase", name: str) -> str:
    obj = database.object(name)
    word = obj.vocab_word if obj.role != "ingredient_bowl" else None
    return f"{name} ({word})" if word and word != name else name


def _heated_surface(database: "ObjectDatabase", name: str) -> str | None:
    """Why ``name`` is not a heated surface (None when it is one)."""
    heater = database.heater_for(name)
    if heater is None:
        return f"{_label(database, name)} is not on a heater"
    if heater.heat not in HEAT_ON:
        return f"{heater.name} under {name} is not switched on"
    return None


def _tool_check(database: "ObjectDatabase", task: ResolvedTask, needed: str,
                operation: str | None = None) -> str | None:
    """Why ``task`` has no tool made for ``operation`` (the task's own unless given), or None."""
    operation = operation or task.operation
    if task.tool is None:
        return f"{task.operation} needs {needed} and none is given"
    if not tool_can(database, task.tool, operation):
        return f"{_label(database, task.tool)} is not {needed}: it cannot {operation}"
    return None


def _holds_food(database: "ObjectDatabase", name: str | None, operation: str,
                incoming: tuple[str, ...] = ()) -> str | None:
    """Why ``name`` holds no food (None when it does, or when ``incoming`` sources put some in first)."""
    if name is None:
        return f"{operation} needs a container and none is known"
    if not database.object(name).contents and not any(database.object(s).contents for s in incoming):
        return f"{_label(database, name)} holds no food to {operation}"
    return None


def flip_unmet(database, task, operation: str | None = None) -> str | None:
    """Food on a heated surface and a tool made for ``operation`` (the task's own; a fold is checked as the flip it
    is done with: planning/folding.py)."""
    operation = operation or task.operation
    return (_holds_food(database, task.target, operation) or _heated_surface(database, task.target)
            or _tool_check(database, task, "a turner", operation))


def _flip(database, task):
    return flip_unmet(database, task)


def _mix(database, task):
    reason = _holds_food(database, task.target, task.operation, task.sources)
    if reason:
        return reason
    if database.object(task.target).role not in MIXING_ROLES:
        return f"{_label(database, task.target)} is not a container food can be mixed in"
    return _tool_check(database, task, "a mixing tool")


def _stir_fry(database, task):
    return (_holds_food(database, task.target, "stir_fry", task.sources) or _heated_on(database, task)
            or _tool_check(database, task, "a tool that stirs a pan"))


def _accepts(database, task) -> str | None:
    if task.target is None:
        return f"{task.operation} needs a target and none is known"
    target = database.object(task.target)
    if target.role not in ACCEPTING_ROLES:
        holding = ", ".join(target.contents)
        what = f"the ingredient container of {holding}" if target.role == "ingredient_bowl" and holding \
            else f"{_label(database, task.target)}"
        return f"{what} does not accept other food ({task.operation} {', '.join(task.foods)})"
    return None


def _moving(database, task):
    if not task.sources:
        return f"{task.operation} needs a source holding food"
    for source in task.sources:
        if not database.object(source).contents:
            return f"{_label(database, source)} is empty: nothing to {task.operation}"
    if task.tool is None:  # each source is picked and emptied over the target (vocab/planning/emptying.tsv)
        from kitchen_planner.planning.emptying import emptying_way, why_not_poured

        for source in task.sources:
            model = database.model_of(source)
            if model and emptying_way(model) is None:
                return f"{_label(database, source)} cannot be poured out: {why_not_poured(model)}"
    reason = _accepts(database, task)
    if reason:
        return reason
    if task.tool is not None and not tool_can(database, task.tool, task.operation):
        return f"{_label(database, task.tool)} cannot {task.operation}"
    return None


def _season(database, task):
    """Named seasonings (A-coded ingredients, each from a container of its own) into a container already holding
    the food they season (planning/seasoning.py)."""
    reason = _holds_food(database, task.target, "season")
    if reason:
        return reason
    unseasoning = [food for food in task.foods if not database.is_a_coded(food)]
    if unseasoning:
        return f"{', '.join(unseasoning)} {'is' if len(unseasoning) == 1 else 'are'} not a seasoning (A) to season with"
    return _moving(database, task)


def _skim(database, task):
    """A container on a heater that is on, holding food with the liquid it cooks in (an A-coded ingredient), not
    covered; a tool that scoops; a discard bowl for the scum (planning/skimming.py)."""
    reason = _holds_food(database, task.target, "skim") or _heated_on(database, task)
    if reason:
        return reason
    if not any(database.is_a_coded(food) for food in database.object(task.target).contents):
        return f"{_label(database, task.target)} holds no liquid to skim (only {', '.join(database.object(task.target).contents)})"
    if database.lid_covering(task.target) is not None:
        return f"{_label(database, task.target)} is covered: its surface cannot be skimmed"
    discard = getattr(task, "discard", None)
    if discard is None or discard not in {o.name for o in database.objects}:
        return "skim needs a bowl for the scum and none is given"
    return _tool_check(database, task, "a ladle")


def _drain(database, task):
    """The pot holds solid food to drain (the liquid alone is not drained into a colander), the colander accepts it,
    a bowl stands under it for the liquid (planning/drain.py)."""
    if not task.sources:
        return "drain needs the container the food cooked in and none is given"
    pot = database.object(task.sources[0])
    if not task.foods:
        what = f"only {', '.join(pot.contents)}" if pot.contents else "it is empty"
        return f"{_label(database, pot.name)} holds no solid food to drain ({what})"
    discard = getattr(task, "discard", None)
    if discard is None or discard not in {o.name for o in database.objects}:
        return "drain needs a bowl under the colander and none is given"
    return _accepts(database, task)


def _transfer(database, task):
    reason = _moving(database, task)
    if reason:
        return reason
    if task.target in task.sources:
        return f"the food is already in {task.target}"
    return None


def _heated_on(database, task) -> str | None:
    """A heated surface, or one this task switches on."""
    if task.heat in HEAT_ON and database.heater_for(task.target) is not None:
        return None
    return _heated_surface(database, task.target)


#: Heater operations that cook food, so need some in the cookware (heat and heat_off may act on an empty pan:
#: フライパンを熱する).
COOKING_OPERATIONS = frozenset({"bake", "boil", "simmer", "parboil", "steam"})


def _heater(database, task):
    if task.heater is None:
        return f"{task.operation} needs a heater and none is known"
    if task.sources and database.object(task.target).role not in ACCEPTING_ROLES:
        return f"{_label(database, task.target)} does not accept other food ({task.operation} {', '.join(task.foods)})"
    if task.operation in COOKING_OPERATIONS and task.target is not None:
        return _holds_food(database, task.target, task.operation, task.sources)
    return None


def _cover(database, task):
    """Lid on: the lid is free and the container uncovered; lid off: the lid is on that container."""
    for lid, container in getattr(task, "lid_on", ()):
        on = dict(database.lids_on).get(lid)
        if on is not None:
            return f"{lid} is already on {on}"
        if database.lid_covering(container) is not None:
            return f"{_label(database, container)} is already covered"
    for lid, container in getattr(task, "lid_off", ()):
        if dict(database.lids_on).get(lid) != container:
            return f"{_label(database, container)} is not covered: no lid to take off"
    if not getattr(task, "lid_on", ()) and not getattr(task, "lid_off", ()):
        return f"{task.operation} needs a lid and none is given"
    return None


_CHECKS = {
    "cover": _cover,
    "flip": _flip,
    "mix": _mix, "whisk": _mix, "dissolve": _mix, "knead": _mix, "crush": _mix,
    "stir_fry": _stir_fry,
    "add": _moving, "pour": _moving, "sprinkle": _moving, "season": _season,
    "transfer": _transfer, "serve": _transfer,
    "skim": _skim,
    "drain": _drain,
    "bake": _heater, "boil": _heater, "simmer": _heater, "parboil": _heater, "steam": _heater,
    "heat": _heater, "heat_off": _heater,
}
