"""Tasks + object database -> the paper's pseudo-execution code (SET target, EXECUTE operation).

The paper's "Planning robot motion" section: ``SET Arg`` sets the arm's target
points to an ingredient or cookware, ``EXECUTE Arg`` runs a cooking operation
of the motion library.  Tasks whose operation has no motion (spec section 3:
``none``), or that the layout cannot realise, are listed as skipped with the
reason.  Drake-free.
"""

from __future__ import annotations

from dataclasses import dataclass

from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe
from kitchen_planner.types import RecipeAnalysis, ResolvedTask, SkippedTask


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

    def text(self) -> str:
        """The procedure as printed by ``kitchen-planner procedure``: a step header, then one line each."""
        out: list[str] = []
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

    if resolved.heat is not None and resolved.heater and resolved.sources:
        set_line(resolved.heater)
    set_line(resolved.tool)
    for source in resolved.sources:
        set_line(source)
    if op == "flip":
        set_line(resolved.target)
        execute(f"food on {target_word}{suffix}")
    elif resolved.sources:
        set_line(resolved.target)
        execute(f"{foods} -> {target_word}{suffix}".strip())
    elif resolved.heater and not resolved.tool:
        set_line(resolved.heater)
        execute(f"{target_word}{suffix}".strip())
    else:
        set_line(resolved.target)
        execute(f"{target_word}{suffix}".strip())
    return tuple(lines)


def build_procedure(analysis: RecipeAnalysis, database: ObjectDatabase) -> Procedure:
    """Resolve every task against the object database and write the procedure."""
    resolved, snapshots = resolve_recipe(database, analysis)
    lines: list[ProcedureLine] = []
    skipped: list[SkippedTask] = []
    for item, before in zip(resolved, snapshots):
        if not item.executable:
            skipped.append(SkippedTask(item.step, item.index, item.operation, item.reason))
            continue
        lines.extend(task_lines(before, item))
    return Procedure(recipe=analysis.recipe.name, lines=tuple(lines), skipped=tuple(skipped), resolved=resolved)
