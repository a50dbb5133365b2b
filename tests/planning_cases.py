"""Hand-made analyses for the planning tests (independent of the recipe analysis)."""

from __future__ import annotations

from kitchen_planner.types import (Code, CodeType, Ingredient, Recipe, RecipeAnalysis, Role,
                                   SentenceAnalysis, Step, StepAnalysis, Task)

_ROLE_OF = {"A": Role.OBJECT, "F": Role.OBJECT, "E": Role.TARGET, "U": Role.TARGET, "T": Role.TOOL,
            "C": Role.HEAT, "S": Role.MODIFIER}


def code(text: str, start: int = 0) -> Code:
    """``"U:ボウル"`` -> a Code; ``"F:@2"`` and ``"F:@2|キャベツ"`` carry the reference."""
    kind, word = text.split(":", 1)
    ref = None
    if word.startswith("@"):
        number, _, food = word[1:].partition("|")
        ref = int(number)
        word = food or f"@{number}"
    return Code(type=CodeType(kind), id=-1, word=word, surface=word, role=_ROLE_OF[kind], ref=ref, start=start)


def analysis(name: str, ingredients: list[str], steps: list[list[list[str]]]) -> RecipeAnalysis:
    """steps: for each step, a list of tasks ``[operation, "TYPE:word", ...]``, codes in text order."""
    step_values = []
    for n, tasks in enumerate(steps, start=1):
        task_values = tuple(Task(operation=t[0], codes=tuple(code(c, 2 * k) for k, c in enumerate(t[1:]))) for t in tasks)
        sentence = SentenceAnalysis(text=f"step {n}", morphemes=(), matches=(), tasks=task_values)
        step_values.append(StepAnalysis(n=n, sentences=(sentence,)))
    recipe = Recipe(name=name, description="", ingredients=tuple(Ingredient(i, None) for i in ingredients),
                    steps=tuple(Step(n, f"step {n}") for n in range(1, len(steps) + 1)))
    return RecipeAnalysis(recipe=recipe, steps=tuple(step_values))


def pancake_analysis() -> RecipeAnalysis:
    """The paper's pancake recipe as the gold file lists its tasks (codes in text order: HMと水をボールに)."""
    return analysis("ホットケーキ", ["ホットケーキミックス", "水"], [
        [["add", "F:ホットケーキミックス", "A:水", "U:ボウル"], ["mix", "S:よく", "T:泡立て器"]],
        [["pour", "E:ホットプレート", "C:heated", "T:お玉", "F:生地"]],
        [["bake", "S:3分"], ["flip"]],
        [["bake", "C:low", "S:2分"], ["transfer", "U:皿"]],
    ])


_PLANS: dict = {}


def planned(layout_name: str = "default", seed: int = 0):
    """(plan, stats, layout) of the pancake recipe, planned once per test session and layout."""
    key = (layout_name, seed)
    if key not in _PLANS:
        import logging

        from kitchen_planner.planning.layout import default_layout_path, load_layout
        from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats

        logging.getLogger("drake").setLevel(logging.WARNING)
        path = default_layout_path().parent / f"{layout_name}.dmd.yaml"
        layout = load_layout(path)
        plan, stats = plan_recipe_with_stats(pancake_analysis(), layout, PlannerOptions(seed=seed))
        _PLANS[key] = (plan, stats, layout)
    return _PLANS[key]


def composed_kitchen_resolution(recipe: RecipeAnalysis):
    """(kitchen, resolved tasks, database snapshots) of ``recipe`` in the kitchen composed for it (placement only)."""
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.objects import ObjectDatabase, resolve_recipe

    kitchen = compose_kitchen(recipe, validate=False)
    resolved, snapshots = resolve_recipe(ObjectDatabase.from_layout(kitchen.layout, recipe), recipe)
    return kitchen, resolved, snapshots


def planned_and_verified(recipe: RecipeAnalysis):
    """The plan of ``recipe`` in the kitchen composed for it, every task planned (none skipped), accepted by the
    independent verifier (raises E731-E739 on any violation)."""
    import logging

    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    logging.getLogger("drake").setLevel(logging.WARNING)
    kitchen = compose_kitchen(recipe)
    plan, _ = plan_recipe_with_stats(recipe, kitchen.layout, PlannerOptions())
    assert plan.skipped == ()
    verify_plan(plan, kitchen.layout)
    return plan


def replay_cached_plan(monkeypatch, reference, stats, verify=None):
    """Make planner._RecipeRun hand back the pancake's cached plan (no planning) and, when given, make the verifier
    ``verify``: for tests of what plan_verified does with a refusal under --strict."""
    from kitchen_planner.planning import planner as planner_module
    from kitchen_planner.planning import verify as verify_module

    monkeypatch.setattr(planner_module._RecipeRun, "__init__", lambda self, *args: None)
    monkeypatch.setattr(planner_module._RecipeRun, "plan_from", lambda self, position: None)
    monkeypatch.setattr(planner_module._RecipeRun, "finish", lambda self: (reference, stats))
    if verify is not None:
        monkeypatch.setattr(verify_module, "verify_plan", verify)
