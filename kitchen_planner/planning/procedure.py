"""Tasks + object database -> the paper's pseudo-execution code (SET target, EXECUTE operation).

The paper's "Planning robot motion" section: ``SET Arg`` sets the arm's target
points to an ingredient or cookware, ``EXECUTE Arg`` runs a cooking operation
of the motion library.  Tasks without a motion that act on ingredients still in
their containers are the paper's prerequisites: a person does them before
cooking starts (the mise-en-place checklist).  Tasks whose operation has no
motion otherwise, or whose preconditions the kitchen cannot meet, are listed as
skipped with the reason.  :func:`executability_report` gives every task's
status as the JSON of ``kitchen-planner procedure --format json``.  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.planning.objects import ObjectDatabase, is_prerequisite, lid_moves, resolve_recipe
from kitchen_planner.planning.skimming import task_uses
from kitchen_planner.types import RecipeAnalysis, ResolvedTask, SkippedTask

#: The statuses of a task in the executability report.
PLANNED, PREREQUISITE, SKIPPED = "planned", "prerequisite", "skipped"


@dataclass(frozen=True)
class TaskStatus:
    """One task's executability: ``status`` is planned, prerequisite or skipped; ``reason`` says why
    (the checklist line of a prerequisite, what is missing for a skipped task)."""

    step: int
    task: int
    operation: str
    status: str
    reason: str = ""


@dataclass(frozen=True)
class ProcedureLine:
    """One line of pseudo-execution code.

    ``kind`` is ``"SET"`` (``argument`` is the object's word, ``detail`` its
    layout name) or ``"EXECUTE"`` (``argument`` is the operation id,
    ``detail`` what it acts on).
    """

    step: int
    task: int
    kind: str
    argument: str
    detail: str = ""

    def __str__(self) -> str:
        if self.kind == "SET":
            return f"SET {self.argument} ({self.detail})" if self.detail else f"SET {self.argument}"
        return f"EXECUTE {self.argument} {self.detail}".rstrip()


@dataclass(frozen=True)
class Procedure:
    """The whole recipe's procedure: lines in execution order, skipped tasks, resolved tasks."""

    recipe: str
    lines: tuple[ProcedureLine, ...]
    skipped: tuple[SkippedTask, ...]
    resolved: tuple[ResolvedTask, ...]
    statuses: tuple[TaskStatus, ...] = ()

    @property
    def checklist(self) -> tuple[str, ...]:
        """The mise-en-place: what a person does before cooking starts, in recipe order."""
        return tuple(s.reason for s in self.statuses if s.status == PREREQUISITE)

    def text(self) -> str:
        """The procedure as printed by ``kitchen-planner procedure``: the checklist, a step header, then one line each."""
        out: list[str] = [f"# {line}" for line in self.checklist]
        current_step = None
        skipped_by_step = {}
        for item in self.skipped:
            skipped_by_step.setdefault(item.step, []).append(item)
        steps = sorted({line.step for line in self.lines} | set(skipped_by_step))
        for step in steps:
            if step != current_step:
                out.append(f"# step {step}")
                current_step = step
            for line in self.lines:
                if line.step == step:
                    out.append(str(line))
            for item in skipped_by_step.get(step, []):
                out.append(f"SKIP {item.operation}: {item.reason}")
        return "\n".join(out) + "\n"


def _word(database: ObjectDatabase, name: str) -> str:
    obj = database.object(name)
    return obj.vocab_word or obj.name


def task_lines(database: ObjectDatabase, resolved: ResolvedTask) -> tuple[ProcedureLine, ...]:
    """SET/EXECUTE lines for one executable resolved task (``database`` is the state before it)."""
    step, index, op = resolved.step, resolved.index, resolved.operation
    lines: list[ProcedureLine] = []

    def set_line(name: str | None) -> None:
        if name:
            lines.append(ProcedureLine(step, index, "SET", _word(database, name), name))

    def execute(detail: str) -> None:
        lines.append(ProcedureLine(step, index, "EXECUTE", op, detail))

    extras = []
    if resolved.heat is not None and resolved.heater:
        extras.append(f"heater={resolved.heat}")
    if resolved.duration_s is not None:
        extras.append(f"{resolved.duration_s:g} s")
    extras.extend(m for m in resolved.modifiers if not m[:1].isdigit())
    suffix = f" ({', '.join(extras)})" if extras else ""
    target_word = _word(database, resolved.target) if resolved.target else ""
    foods = ", ".join(resolved.foods)

    lid_off, lid_on = lid_moves(resolved)
    for lid, container in lid_off:  # a covered container is opened first
        set_line(lid)
        lines.append(ProcedureLine(step, index, "EXECUTE", "cover", f"lid off {_word(database, container)}"))
    if op == "cover":
        for lid, container in lid_on:
            set_line(lid)
            set_line(container)
            execute(f"lid on {_word(database, container)}")
        return tuple(lines)
    if resolved.heat is not None and resolved.heater and resolved.sources:
        set_line(resolved.heater)
    set_line(resolved.tool)
    for source in resolved.sources:
        set_line(source)
    uses = task_uses(resolved)  # what it uses beyond them (a skim's discard bowl, the bowl under a drain's colander)
    if op == "flip":
        set_line(resolved.target)
        execute(f"food on {target_word}{suffix}")
    elif resolved.sources:
        if resolved.target not in resolved.sources:  # a colander shaken dry is its own target (planning/shaking.py)
            set_line(resolved.target)
        for name in uses:
            set_line(name)
        execute(f"{foods} -> {target_word}{suffix}".strip())
    elif resolved.heater and not resolved.tool:
        set_line(resolved.heater)
        execute(f"{target_word}{suffix}".strip())
    else:
        set_line(resolved.target)
        for name in uses:
            set_line(name)
        execute(f"{target_word}{suffix}".strip())
    for lid, container in lid_on:  # a covered container that cooks on is closed again
        set_line(lid)
        lines.append(ProcedureLine(step, index, "EXECUTE", "cover", f"lid on {_word(database, container)}"))
    return tuple(lines)


def build_procedure(analysis: RecipeAnalysis, database: ObjectDatabase) -> Procedure:
    """Resolve every task against the object database and write the procedure."""
    resolved, snapshots = resolve_recipe(database, analysis)
    lines: list[ProcedureLine] = []
    skipped: list[SkippedTask] = []
    for item, before in zip(resolved, snapshots):
        if is_prerequisite(item):
            continue
        if not item.executable:
            skipped.append(SkippedTask(item.step, item.index, item.operation, item.reason))
            continue
        lines.extend(task_lines(before, item))
    return Procedure(recipe=analysis.recipe.name, lines=tuple(lines), skipped=tuple(skipped), resolved=resolved,
                     statuses=task_statuses(resolved))


def task_statuses(resolved: tuple[ResolvedTask, ...], skipped: tuple[SkippedTask, ...] = ()) -> tuple[TaskStatus, ...]:
    """Each task's status; ``skipped`` adds tasks that were executable but could not be planned (step, task)."""
    failed = {(s.step, s.task): s.reason for s in skipped}
    statuses = []
    for item in resolved:
        if is_prerequisite(item):
            statuses.append(TaskStatus(item.step, item.index, item.operation, PREREQUISITE, item.reason))
        elif not item.executable:
            statuses.append(TaskStatus(item.step, item.index, item.operation, SKIPPED, item.reason))
        elif (item.step, item.index) in failed:
            statuses.append(TaskStatus(item.step, item.index, item.operation, SKIPPED, failed[(item.step, item.index)]))
        else:
            statuses.append(TaskStatus(item.step, item.index, item.operation, PLANNED, ""))
    return tuple(statuses)


def executability_report(statuses: tuple[TaskStatus, ...], **extra) -> dict:
    """``{"tasks": [{"step", "task", "operation", "status", "reason"}], "summary": {planned, prerequisite, skipped}}``.

    ``extra`` adds top-level entries (the recipe, the layout).  ``summary`` also gives ``planned_share``:
    planned tasks over the tasks that are not prerequisites (None when there are none).
    """
    summary = {name: sum(1 for s in statuses if s.status == name) for name in (PLANNED, PREREQUISITE, SKIPPED)}
    robot_tasks = summary[PLANNED] + summary[SKIPPED]
    summary["planned_share"] = round(summary[PLANNED] / robot_tasks, 4) if robot_tasks else None
    tasks = [{"step": s.step, "task": s.task + 1, "operation": s.operation, "status": s.status, "reason": s.reason}
             for s in statuses]
    return {**extra, "tasks": tasks, "summary": summary}
