"""RecipeAnalysis -> the paper's Fig. 8 tree, and the JSON document (docs/analysis-json.md).

Library code: returns strings and plain data, never prints.
"""

from __future__ import annotations

import json
import math

from kitchen_planner.errors import printable
from kitchen_planner.files import write_text_atomically
from kitchen_planner.types import Code, CodeType, Quantity, RecipeAnalysis, Step, Task

SCHEMA = "kitchen_planner.analysis/1"


def code_json(code: Code) -> dict:
    document = {"type": code.type.value, "id": code.id, "word": code.word, "surface": code.surface,
                "role": code.role.value, "ref": code.ref}
    if code.inferred:  # a noun in no table, classified by its head or the ingredient list
        document["inferred"] = True
    return document


def task_json(task: Task) -> dict:
    return {"operation": task.operation, "complemented": task.complemented,
            "verb": code_json(task.verb) if task.verb is not None else None,
            "codes": [code_json(c) for c in task.codes]}


def _quantity_json(quantity: Quantity | None) -> dict | None:
    if quantity is None:
        return None
    return {"text": quantity.text, "value": _finite(quantity.value), "upper": _finite(quantity.upper),
            "unit": quantity.unit, "vague": quantity.vague, "note": quantity.note}


def _finite(value: float | None) -> float | None:
    """JSON has no Infinity or NaN: a value too large for a float is written null (its text is kept)."""
    return value if value is None or math.isfinite(value) else None


def _recipe_step_json(step: Step) -> dict:
    document = {"n": step.n, "text": step.text, "line": step.line}
    if step.section:  # the page's heading of the step's group (a HowToSection's name)
        document["section"] = step.section
    return document


def analysis_json(analysis: RecipeAnalysis) -> dict:
    """The analysis as plain data, in the documented schema."""
    recipe = analysis.recipe
    steps = []
    motion_codes = []
    for step in analysis.steps:
        sentences = []
        for number, sentence in enumerate(step.sentences):
            sentences.append({"text": sentence.text,
                              "excluded": sentence.excluded.value if sentence.excluded else None,
                              "note": sentence.note})
            parent = None
            for code in sentence.flat:
                entry = {"step": step.n, "sentence": number, **code_json(code), "parent": None}
                if code.type == CodeType.V:
                    parent = len(motion_codes)
                elif code.type in (CodeType.A, CodeType.F, CodeType.S, CodeType.T):
                    entry["parent"] = parent
                if code.type == CodeType.V and code.id < 0:
                    entry["complemented"] = True
                motion_codes.append(entry)
        steps.append({"n": step.n,
                      "excluded": step.excluded.value if step.excluded else None,
                      "dropped": [reason.value for reason in step.dropped],
                      "sentences": sentences,
                      "tasks": [task_json(t) for t in step.tasks]})
    return {
        "schema": SCHEMA,
        "source": printable(recipe.source),  # a file name need not be UTF-8: its bytes are escaped
        "recipe": {
            "name": recipe.name,
            "description": recipe.description,
            "ingredients": [{"name": i.name, "quantity": _quantity_json(i.quantity), "groups": list(i.groups),
                             "line": i.line} for i in recipe.ingredients],
            "steps": [_recipe_step_json(s) for s in recipe.steps],
        },
        "steps": steps,
        "motion_codes": motion_codes,
    }


def analysis_json_text(analysis: RecipeAnalysis) -> str:
    return json.dumps(analysis_json(analysis), ensure_ascii=False, indent=2, allow_nan=False) + "\n"


def _label(code: Code) -> str:
    ident = "" if code.id < 0 else str(code.id)
    word = code.word
    if code.surface and code.surface != code.word:
        word = f"{code.word} ({code.surface})"
    return f"{code.type.value}[{ident}] {word}"


def motion_code_tree(analysis: RecipeAnalysis) -> str:
    """The paper's Fig. 8: per sentence, E/U codes, C codes, then each V with └ its dependents."""
    lines = [f"{analysis.recipe.name}  ({printable(analysis.recipe.source)})", "[Motion Codes]"]
    for step in analysis.steps:
        lines.append(f"step {step.n}")
        for sentence in step.sentences:
            if sentence.excluded is not None:
                lines.append(f"  × {sentence.text}  [{sentence.excluded.value}]")
                continue
            # one pass over the tasks, not one per verb: linear in the sentence however long
            task_by_verb = {id(t.verb): t for t in reversed(sentence.tasks) if t.verb is not None}
            complemented = {}
            for t in reversed(sentence.tasks):
                if t.verb is None:
                    complemented[t.operation] = t
            for code in sentence.flat:
                if code.type == CodeType.V:
                    task = task_by_verb.get(id(code)) or (complemented.get(code.word) if code.id < 0 else None)
                    operation = task.operation if task else code.word
                    if code.id < 0:
                        lines.append(f"  V' {operation}  (complemented)")
                    else:
                        lines.append(f"  {_label(code)} -> {operation}")
                elif code.type in (CodeType.A, CodeType.F, CodeType.S, CodeType.T):
                    lines.append(f"    └ {_label(code)}")
                else:
                    lines.append(f"  {_label(code)}")
    return "\n".join(lines) + "\n"


__all__ = ["analysis_json", "analysis_json_text", "motion_code_tree", "write_text_atomically"]
