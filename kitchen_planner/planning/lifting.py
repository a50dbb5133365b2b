"""Food lifted off a flat container with the turner's blade (spec section 3 transfer: food scooped with a tool).

A flat container (the plate: vocab/planning/emptying.tsv way ``none``) is never poured out.  Solid pieces the robot
put on it (「豚肉をいったん取り出す」: lifted or served onto it) are lifted back off it with a tool made for moving
food, the turner (the recipe's tool, else default_tools.tsv ``from:plate``), and slid off over the target as the
pancake is served (motion_library._transfer_motion): 「なすを戻し入れる」, 「牛肉を戻し入れ」.  An add, transfer or
serve out of such a container becomes a :class:`LiftedTask`; :func:`lifting_unmet` refuses it, with the reason, when
what it moves is only liquids or seasonings (A codes: a blade does not lift them), or was not put there as pieces by a
transfer (eggs a person cracked into the 器 and beat there: 「溶き卵を回し入れる」 stays refused).  Drake-free.
"""

from __future__ import annotations

from dataclasses import fields
from dataclasses import dataclass
from typing import TYPE_CHECKING

from kitchen_planner.planning.emptying import emptying_way
from kitchen_planner.planning.motion_library import SCOOPING_MODELS  # a cup head ladles, it does not lift
from kitchen_planner.planning.objects import LiddedTask, TRANSFER_OPERATIONS
from kitchen_planner.planning.preconditions import tool_can
from kitchen_planner.types import ResolvedTask

if TYPE_CHECKING:  # pragma: no cover
    from kitchen_planner.planning.objects import ObjectDatabase

#: Operations that take food out of a container and may lift it off a flat one (not pour: a poured food is a
#: liquid; not sprinkle: a seasoning is shaken out of its own container).
LIFTED_OPERATIONS = frozenset({"add"}) | TRANSFER_OPERATIONS
#: Last operations of a flat container after which what it holds are pieces the robot put there: lifted or served
#: onto it, then perhaps seasoned there (「取り出して塩をふる」).
PIECES_AFTER = TRANSFER_OPERATIONS | frozenset({"sprinkle", "season"})
#: Roles of the flat containers food is lifted off: the plate it was set aside or served on (a cooking surface's
#: food, the pancake on the hot plate, is lifted by the transfer it always was).
LIFTED_ROLES = frozenset({"plate"})
#: The motion a lifting tool must be made for (preconditions.TOOL_USES): the turner's transfer.
LIFTING_USE = "transfer"


@dataclass(frozen=True)
class LiftedTask(LiddedTask):
    """An add or transfer whose food is lifted off the flat ``sources[0]`` with ``tool`` and slid off over
    ``target``."""

    lifted: bool = True


def is_lifted(task: ResolvedTask) -> bool:
    """Whether ``task`` lifts food off a flat container (the motion library then uses the turner's transfer)."""
    return bool(getattr(task, "lifted", False))


def lifting(database: "ObjectDatabase", resolved: ResolvedTask) -> ResolvedTask:
    """``resolved`` as a :class:`LiftedTask` when it takes food out of one plate (:data:`LIFTED_ROLES`) the robot does
    not pour from with a tool that does not scoop (or none); else unchanged."""
    if not resolved.executable or resolved.operation not in LIFTED_OPERATIONS or len(resolved.sources) != 1 \
            or is_lifted(resolved):
        return resolved
    source = resolved.sources[0]
    model = database.model_of(source)
    if database.object(source).role not in LIFTED_ROLES or not model or emptying_way(model) is not None:
        return resolved
    if resolved.tool is not None and database.model_of(resolved.tool) in SCOOPING_MODELS:
        return resolved
    values = {f.name: getattr(resolved, f.name) for f in fields(resolved) if f.name != "lifted"}
    return LiftedTask(**values)


def lifting_unmet(database: "ObjectDatabase", task: ResolvedTask) -> str | None:
    """Why the food of ``task`` cannot be lifted off its flat source (None when it can): a tool made for moving food,
    solid pieces (some food not coded A: the oil or
    salt on them rides along) that a transfer put there, a target that accepts food."""
    from kitchen_planner.planning.preconditions import _accepts, _label

    source = task.sources[0]
    obj = database.object(source)
    if not obj.contents:
        return f"{_label(database, source)} is empty: nothing to {task.operation}"
    if task.tool is None:
        return f"{_label(database, source)} is flat and not poured out: lifting food off it needs a turner, and " \
               f"the kitchen has none"
    if not tool_can(database, task.tool, LIFTING_USE):
        return f"{_label(database, task.tool)} cannot lift food off {_label(database, source)}"
    if all(database.is_a_coded(food) for food in task.foods):  # the oil or salt on fried pieces rides with them
        return f"{', '.join(task.foods)} on {_label(database, source)} cannot be lifted with a blade (a liquid or " \
               f"seasoning), and the flat container is not poured out"
    if obj.last_operation not in PIECES_AFTER:
        return f"what {_label(database, source)} holds was not put there as pieces (last: " \
               f"{obj.last_operation or 'nothing'}): a blade does not lift it, and the flat container is not poured out"
    if task.target in task.sources:
        return f"the food is already in {task.target}"
    return _accepts(database, task)
