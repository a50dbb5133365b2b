"""Planning commands of the command line: procedure, layout, plan, view (registered in cli/__init__.py).

Thin: each parses options, calls library functions that return values, and
echoes.  Exit codes: 0 success, 1 a coded error (message ``[E6xx] ...`` on
stderr, no traceback), 2 bad usage (click).
"""

from __future__ import annotations

import contextlib
import json
import sys

import click

from kitchen_planner.errors import KitchenPlannerError
from kitchen_planner.planning.clearance import KITCHEN_MARGIN_M

EXIT_HELP = "Exit codes: 0 success, 1 error (a coded message on stderr), 2 bad usage."


@contextlib.contextmanager
def _coded_errors():
    """Turn a KitchenPlannerError into its message on stderr and exit code 1 (Drake's INFO log kept quiet)."""
    import logging

    logging.getLogger("drake").setLevel(logging.WARNING)
    try:
        yield
    except KitchenPlannerError as error:
        click.echo(str(error), err=True)
        sys.exit(1)


class _StageClock:
    """CPU seconds (user + system, this process) per stage of a command, for ``--profile``; off: no output.  A stage
    entered inside another (the export checks inside planning and verification) is counted for itself only, and a
    stage entered again adds to its row."""

    def __init__(self, on: bool):
        self.on = on
        self.rows: list[tuple[str, float, float]] = []  # (stage, CPU s, wall s), in the order first entered
        self._inner: list[list[float]] = []  # per open stage: [CPU s, wall s] of the stages entered inside it

    @contextlib.contextmanager
    def stage(self, label: str):
        import time

        if all(row[0] != label for row in self.rows):
            self.rows.append((label, 0.0, 0.0))
        cpu, wall = time.process_time(), time.perf_counter()
        self._inner.append([0.0, 0.0])
        try:
            yield
        finally:
            cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
            inner_cpu, inner_wall = self._inner.pop()
            if self._inner:
                self._inner[-1][0] += cpu
                self._inner[-1][1] += wall
            k = next(k for k, row in enumerate(self.rows) if row[0] == label)
            _, total_cpu, total_wall = self.rows[k]
            self.rows[k] = (label, total_cpu + cpu - inner_cpu, total_wall + wall - inner_wall)

    def report(self) -> None:
        if not self.on or not self.rows:
            return
        total = sum(cpu for _, cpu, _ in self.rows)
        click.echo("stage                          CPU s   share   wall s", err=True)
        for label, cpu, wall in self.rows:
            click.echo(f"{label:<28} {cpu:>8.2f} {100 * cpu / total if total else 0:>6.0f} % {wall:>8.2f}", err=True)
        click.echo(f"{'total (imports not counted)':<28} {total:>8.2f}", err=True)


def _analyse(recipe: str):
    try:
        from kitchen_planner.analysis.pipeline import analyze_file
    except ImportError as error:  # the analysis stage is not installed
        raise KitchenPlannerError(f"recipe analysis is unavailable: {error}", code="E901") from None
    return analyze_file(recipe)


def _load(recipe: str, layout_path: str | None, kitchen_seed: int = 0):
    """(layout, analysis): a given layout is read first (a bad layout fails before the recipe is analysed);
    without one, the kitchen the recipe needs is composed (and checked by IK and collision)."""
    from kitchen_planner.planning.layout import load_layout

    if layout_path is not None:
        layout = load_layout(layout_path)
        return layout, _analyse(recipe)
    from kitchen_planner.planning.kitchen import compose_kitchen

    analysis = _analyse(recipe)
    kitchen = compose_kitchen(analysis, seed=kitchen_seed)
    _say_left_out(kitchen)
    return kitchen.layout, analysis


def _say_left_out(kitchen) -> tuple[str, ...]:
    """Echo on stderr, and return, the lines saying what the composed kitchen had no room for: a piece left out is
    said, never dropped silently."""
    lines = kitchen.left_out_lines()
    for line in lines:
        click.echo(line, err=True)
    return lines


def _report_lacks(analysis, layout, layout_path: str | None) -> None:
    """For a given layout: each step whose needs it lacks (and a composed kitchen would meet), before planning."""
    if layout_path is None:
        return
    from kitchen_planner.planning.kitchen import layout_needs

    for step, operation, reason in layout_needs(analysis, layout):
        click.echo(f"layout {layout_path} lacks what step {step} ({operation}) needs: {reason}", err=True)


LAYOUT_HELP = "Kitchen layout (*.dmd.yaml); default: the kitchen the recipe needs, composed."
SEED_HELP = "Seed of the composed kitchen's arrangement (without --layout)."
#: Seeds are unsigned 32-bit integers (numpy's generators and the kitchen composer take no more).
SEED_RANGE = click.IntRange(min=0, max=2**32 - 1)


@click.command("procedure", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None, help=LAYOUT_HELP)
@click.option("--format", "output_format", type=click.Choice(["text", "json"]), default="text", show_default=True,
              help="text: the SET / EXECUTE code; json: every task's status (planned, prerequisite, skipped).")
@click.option("--kitchen-seed", type=SEED_RANGE, default=0, show_default=True, help=SEED_HELP)
def procedure_command(recipe: str, layout_path: str | None, output_format: str, kitchen_seed: int) -> None:
    """Print the pseudo-execution code (SET / EXECUTE) of RECIPE, or its executability report (JSON)."""
    with _coded_errors():
        from kitchen_planner.planning.objects import ObjectDatabase
        from kitchen_planner.planning.procedure import build_procedure, executability_report

        layout, analysis = _load(recipe, layout_path, kitchen_seed)
        _report_lacks(analysis, layout, layout_path)
        procedure = build_procedure(analysis, ObjectDatabase.from_layout(layout, analysis))
        if output_format == "json":
            report = executability_report(procedure.statuses, recipe=analysis.recipe.name, layout=layout.path)
            click.echo(json.dumps(report, ensure_ascii=False, indent=2))
        else:
            click.echo(procedure.text(), nl=False)


@click.command("layout", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "output_path", type=click.Path(dir_okay=False), required=True,
              help="Layout file to write (*.dmd.yaml): edit it and pass it back with --layout.")
@click.option("--kitchen-seed", type=SEED_RANGE, default=0, show_default=True, help="Seed of the arrangement.")
def layout_command(recipe: str, output_path: str, kitchen_seed: int) -> None:
    """Compose the kitchen RECIPE needs and write it as Drake model directives."""
    with _coded_errors():
        from kitchen_planner.files import write_text_atomically
        from kitchen_planner.planning.kitchen import compose_kitchen
        from kitchen_planner.planning.objects import ObjectDatabase
        from kitchen_planner.planning.procedure import build_procedure

        analysis = _analyse(recipe)
        kitchen = compose_kitchen(analysis, seed=kitchen_seed)
        procedure = build_procedure(analysis, ObjectDatabase.from_layout(kitchen.layout, analysis))
        header = [f"The kitchen for {analysis.recipe.name}, composed by kitchen-planner layout (seed {kitchen_seed}).",
                  "Edit positions (metres, yaw in degrees) and pass it back with --layout; the contents",
                  "comments say what each ingredient container holds when cooking starts.", ""]
        header += list(procedure.checklist) or ["nothing to prepare before starting"]
        header += _say_left_out(kitchen)
        write_text_atomically(output_path, kitchen.yaml("\n".join(header)))
        click.echo(f"wrote {output_path}: {len(kitchen.pieces)} pieces, "
                   f"{len(kitchen.ingredient_groups)} ingredient containers")


@click.command("plan", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "job_path", type=click.Path(dir_okay=False), required=True,
              help="Job file to write (the paper's Fig. 6 format).")
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None, help=LAYOUT_HELP)
@click.option("--json", "json_path", type=click.Path(dir_okay=False), default=None, help="JSON trajectory.")
@click.option("--html", "html_path", type=click.Path(dir_okay=False), default=None,
              help="Self-contained Meshcat recording.")
@click.option("--pcs", "pcs_path", type=click.Path(dir_okay=False), default=None, help="DENSO PacScript program.")
@click.option("--stream", "stream_path", type=click.Path(dir_okay=False), default=None,
              help="Joint stream sampled every 8 ms (b-CAP slave mode).")
@click.option("--report", "report_path", type=click.Path(dir_okay=False), default=None,
              help="Executability report of the planned result (JSON, as procedure --format json).")
@click.option("--allow-partial/--strict", default=True, show_default=True,
              help="--allow-partial: a task that cannot be planned, or that the verifier refuses, is skipped (its "
                   "coded reason reported) and the rest planned; --strict: the first such task stops the plan.")
@click.option("--seed", type=SEED_RANGE, default=0, show_default=True, help="Seed of the planner's retries.")
@click.option("--kitchen-seed", type=SEED_RANGE, default=0, show_default=True, help=SEED_HELP)
@click.option("--margin-mm", type=click.FloatRange(min=0.0, max=50.0), default=KITCHEN_MARGIN_M * 1000.0,
              show_default=True, help="Clearance (mm) the planner keeps and the verifier demands between the arm, "
              "the gripper, held objects and everything else outside task contacts (docs/clearance.md).")
@click.option("--profile", is_flag=True, default=False,
              help="Print the CPU seconds of each stage (analysis and kitchen, planning, verification, each export) "
                   "on stderr.")
def plan_command(recipe, job_path, layout_path, json_path, html_path, pcs_path, stream_path, report_path,
                 allow_partial, seed, kitchen_seed, margin_mm, profile) -> None:
    """Plan RECIPE in a kitchen, verify the trajectory, and write the job file (and optional exports)."""
    clock = _StageClock(profile)
    with _coded_errors():
        _plan(clock, recipe, job_path, layout_path, json_path, html_path, pcs_path, stream_path, report_path,
              allow_partial, seed, kitchen_seed, margin_mm)
    clock.report()


def _plan(clock, recipe, job_path, layout_path, json_path, html_path, pcs_path, stream_path, report_path,
          allow_partial, seed, kitchen_seed, margin_mm) -> None:
    """The plan command's work, each stage timed by ``clock``."""
    from tqdm import tqdm

    from kitchen_planner.errors import PlanningError
    from kitchen_planner.planning.objects import ObjectDatabase
    from kitchen_planner.planning.planner import plan_verified
    from kitchen_planner.planning.procedure import PLANNED, build_procedure, executability_report
    from kitchen_planner.planning.verify import held_object_tracks
    from kitchen_planner.files import OutputSet
    from kitchen_planner.verification import VerifierSettings

    # every output path is checked before any work (E714/E715); all are written together or none
    outputs = OutputSet([p for p in (job_path, json_path, pcs_path, stream_path, html_path, report_path) if p])
    with clock.stage("analysis and kitchen"):
        layout, analysis = _load(recipe, layout_path, kitchen_seed)
        _report_lacks(analysis, layout, layout_path)
        before = build_procedure(analysis, ObjectDatabase.from_layout(layout, analysis))
    if not any(s.status == PLANNED for s in before.statuses):
        raise PlanningError(_nothing_executable(before.statuses), path=recipe, code="E606")
    with clock.stage("planning and verification"), tqdm(total=1, unit="primitive", file=sys.stderr, leave=False,
                                                        desc="planning") as bar:
        def progress(done: int, total: int, label: str) -> None:
            bar.total = total
            bar.n = done
            bar.set_postfix_str(label[:40])
            bar.refresh()

        texts = _ExportTexts(clock, job_path, pcs_path)
        plan, stats, report = plan_verified(analysis, layout, _planner_options(seed, allow_partial, margin_mm),
                                            settings=VerifierSettings(margin_m=margin_mm / 1000.0), progress=progress,
                                            exports=texts.checks())
    if not any(s.status == PLANNED for s in stats.statuses):
        raise PlanningError(_nothing_executable(stats.statuses), path=recipe, code="E606")
    from kitchen_planner import export

    with outputs:
        outputs.write_text(job_path, texts.job)
        if json_path:
            with clock.stage("trajectory JSON"):
                export.write_trajectory_json(plan, outputs.temporary(json_path))
        if pcs_path:
            outputs.write_text(pcs_path, texts.pacscript, encoding="ascii")
        if stream_path:
            with clock.stage("joint stream"):
                export.write_joint_stream(plan, outputs.temporary(stream_path), period_s=0.008)
        if html_path:
            from kitchen_planner.planning import viewer

            with clock.stage("Meshcat recording"):
                viewer.record_html(layout, plan, outputs.temporary(html_path),
                                   object_tracks=held_object_tracks(plan, layout))
        if report_path:
            document = executability_report(stats.statuses, recipe=analysis.recipe.name, layout=layout.path)
            outputs.write_text(report_path, json.dumps(document, ensure_ascii=False, indent=2) + "\n")
    written = [str(p) for p in outputs.targets]
    duration = plan.segments[-1].times[-1] if plan.segments else 0.0
    for line in before.checklist:
        click.echo(line)
    click.echo(f"planned {len(plan.segments)} primitives, {duration:.1f} s")
    click.echo(report.describe())
    for skipped in plan.skipped:
        click.echo(f"not executable: step {skipped.step} {skipped.operation}: {skipped.reason}")
    click.echo("wrote " + ", ".join(written))


class _ExportTexts:
    """The job file's and PacScript's texts of the plan being verified, built (and verified as written) as
    plan_verified's export checks, so that an exporter's refusal skips the task it names like the verifier's does;
    the texts of the plan finally accepted are the ones written."""

    def __init__(self, clock, job_path, pcs_path):
        self.clock, self.job_path, self.pcs_path = clock, job_path, pcs_path
        self.job = self.pacscript = None

    def checks(self):
        checks = [("job file", self._job_file)]
        if self.pcs_path:
            checks.append(("PacScript program", self._pacscript))
        return tuple(checks)

    def _job_file(self, plan) -> None:
        from kitchen_planner.export import job_file_text

        with self.clock.stage("job file (sparse, verified)"):
            self.job, _ = job_file_text(plan, source=str(self.job_path))

    def _pacscript(self, plan) -> None:
        from kitchen_planner.export import pacscript_text

        with self.clock.stage("PacScript (verified)"):
            self.pacscript, _ = pacscript_text(plan)


def _planner_options(seed: int, allow_partial: bool, margin_mm: float):
    """The planner's options with the kitchen margin set to ``margin_mm`` (mm)."""
    import dataclasses

    from kitchen_planner.planning.planner import PlannerOptions
    from kitchen_planner.planning.trajectory import TrajectoryOptions

    trajectory = TrajectoryOptions()
    clearance = dataclasses.replace(trajectory.clearance, margin_m=margin_mm / 1000.0)
    return PlannerOptions(seed=seed, skip_unplannable=allow_partial,
                          trajectory=dataclasses.replace(trajectory, clearance=clearance))


def _nothing_executable(statuses) -> str:
    from kitchen_planner.planning.procedure import SKIPPED

    skipped = [s for s in statuses if s.status == SKIPPED]
    shown = "; ".join(f"step {s.step} {s.operation}: {s.reason}" for s in skipped[:5])
    more = f" (and {len(skipped) - 5} more)" if len(skipped) > 5 else ""
    return (f"nothing executable remains: no job file written ({len(skipped)} tasks skipped"
            f"{': ' + shown if shown else ''}{more})")


@click.command("view", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None, help=LAYOUT_HELP)
@click.option("--seed", type=SEED_RANGE, default=0, show_default=True, help="Seed of the planner's retries.")
@click.option("--kitchen-seed", type=SEED_RANGE, default=0, show_default=True, help=SEED_HELP)
def view_command(recipe, layout_path, seed, kitchen_seed) -> None:
    """Plan RECIPE and animate it in Meshcat in the browser."""
    with _coded_errors():
        from kitchen_planner.planning import viewer
        from kitchen_planner.errors import PlanningError
        from kitchen_planner.planning.planner import PlannerOptions, plan_verified
        from kitchen_planner.planning.procedure import PLANNED
        from kitchen_planner.planning.verify import held_object_tracks

        layout, analysis = _load(recipe, layout_path, kitchen_seed)
        plan, stats, _ = plan_verified(analysis, layout, PlannerOptions(seed=seed, skip_unplannable=True))
        if not any(s.status == PLANNED for s in stats.statuses):
            raise PlanningError(_nothing_executable(stats.statuses), path=recipe, code="E606")
        for skipped in plan.skipped:
            click.echo(f"not executable: step {skipped.step} {skipped.operation}: {skipped.reason}")
        url = viewer.view(layout, plan, open_browser=True, object_tracks=held_object_tracks(plan, layout))
        click.echo(f"Meshcat: {url} (Ctrl-C to stop)")
