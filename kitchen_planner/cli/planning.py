"""Planning commands of the command line: procedure, plan, view (registered in cli.py).

Thin: each parses options, calls library functions that return values, and
echoes.  Exit codes: 0 success, 1 a coded error (message ``[E6xx] ...`` on
stderr, no traceback), 2 bad usage (click).
"""

from __future__ import annotations

import contextlib
import logging
import sys

import click

from kitchen_planner.errors import KitchenPlannerError

EXIT_HELP = "Exit codes: 0 success, 1 error (a coded message on stderr), 2 bad usage."


@contextlib.contextmanager
def _coded_errors():
    """Turn a KitchenPlannerError into its message on stderr and exit code 1 (Drake's INFO log kept quiet)."""
    logging.getLogger("drake").setLevel(logging.WARNING)
    try:
        yield
    except KitchenPlannerError as error:
        click.echo(str(error), err=True)
        sys.exit(1)


def _load(recipe: str, layout_path: str | None):
    """Layout first (a bad layout fails before the recipe is analysed), then the analysis."""
    from kitchen_planner.planning.layout import load_layout

    layout = load_layout(layout_path)
    try:
        from kitchen_planner.analysis.pipeline import analyze_file
    except ImportError as error:  # the analysis stage is not installed
        raise KitchenPlannerError(f"recipe analysis is unavailable: {error}", code="E901") from None
    return layout, analyze_file(recipe)


@click.command("procedure", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None,
              help="Kitchen layout (*.dmd.yaml); default: the bundled default layout.")
def procedure_command(recipe: str, layout_path: str | None) -> None:
    """Print the pseudo-execution code (SET / EXECUTE) of RECIPE in a layout."""
    with _coded_errors():
        from kitchen_planner.planning.objects import ObjectDatabase
        from kitchen_planner.planning.procedure import build_procedure

        layout, analysis = _load(recipe, layout_path)
        procedure = build_procedure(analysis, ObjectDatabase.from_layout(layout, analysis))
        click.echo(procedure.text(), nl=False)


@click.command("plan", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "job_path", type=click.Path(dir_okay=False), required=True,
              help="Job file to write (the paper's Fig. 6 format).")
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None,
              help="Kitchen layout (*.dmd.yaml); default: the bundled default layout.")
@click.option("--json", "json_path", type=click.Path(dir_okay=False), default=None, help="JSON trajectory.")
@click.option("--html", "html_path", type=click.Path(dir_okay=False), default=None,
              help="Self-contained Meshcat recording.")
@click.option("--pcs", "pcs_path", type=click.Path(dir_okay=False), default=None, help="DENSO PacScript program.")
@click.option("--stream", "stream_path", type=click.Path(dir_okay=False), default=None,
              help="Joint stream sampled every 8 ms (b-CAP slave mode).")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the planner's retries.")
def plan_command(recipe, job_path, layout_path, json_path, html_path, pcs_path, stream_path, seed) -> None:
    """Plan RECIPE in a layout, verify the trajectory, and write the job file (and optional exports)."""
    with _coded_errors():
        from tqdm import tqdm

        from kitchen_planner.planning.planner import PlannerOptions, plan_recipe
        from kitchen_planner.planning.verify import held_object_tracks, verify_plan

        layout, analysis = _load(recipe, layout_path)
        with tqdm(total=1, unit="primitive", file=sys.stderr, leave=False, desc="planning") as bar:
            def progress(done: int, total: int, label: str) -> None:
                bar.total = total
                bar.n = done
                bar.set_postfix_str(label[:40])
                bar.refresh()

            plan = plan_recipe(analysis, layout, PlannerOptions(seed=seed), progress=progress)
        report = verify_plan(plan, layout)
        from kitchen_planner import export

        export.write_job_file(plan, job_path)
        written = [job_path]
        if json_path:
            export.write_trajectory_json(plan, json_path)
            written.append(json_path)
        if pcs_path:
            export.write_pacscript(plan, pcs_path)
            written.append(pcs_path)
        if stream_path:
            export.write_joint_stream(plan, stream_path, period_s=0.008)
            written.append(stream_path)
        if html_path:
            from kitchen_planner.planning import viewer

            viewer.record_html(layout, plan, html_path, object_tracks=held_object_tracks(plan, layout))
            written.append(html_path)
        duration = plan.segments[-1].times[-1] if plan.segments else 0.0
        click.echo(f"planned {len(plan.segments)} primitives, {duration:.1f} s; verified "
                   f"{report.checked_configurations} configurations (minimum clearance over all of them {report.min_clearance_m * 1000:.2f} mm)")
        for skipped in plan.skipped:
            click.echo(f"not executable: step {skipped.step} {skipped.operation}: {skipped.reason}")
        click.echo("wrote " + ", ".join(written))


@click.command("view", epilog=EXIT_HELP)
@click.argument("recipe", type=click.Path(dir_okay=False))
@click.option("--layout", "layout_path", type=click.Path(dir_okay=False), default=None,
              help="Kitchen layout (*.dmd.yaml); default: the bundled default layout.")
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the planner's retries.")
def view_command(recipe, layout_path, seed) -> None:
    """Plan RECIPE and animate it in Meshcat in the browser."""
    with _coded_errors():
        from kitchen_planner.planning import viewer
        from kitchen_planner.planning.planner import PlannerOptions, plan_recipe
        from kitchen_planner.planning.verify import held_object_tracks, verify_plan

        layout, analysis = _load(recipe, layout_path)
        plan = plan_recipe(analysis, layout, PlannerOptions(seed=seed))
        verify_plan(plan, layout)
        url = viewer.view(layout, plan, open_browser=True, object_tracks=held_object_tracks(plan, layout))
        click.echo(f"Meshcat: {url} (Ctrl-C to stop)")
