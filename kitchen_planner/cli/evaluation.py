"""The ``evaluate`` command: parse options, call :mod:`kitchen_planner.evaluation.scoring`, echo the report.

Registered on the main group by ``kitchen_planner.cli`` (``main.add_command(evaluate_command)``).
Exit codes: 0 done, 1 bad input (a coded message, no traceback).
"""

from __future__ import annotations

import sys
from pathlib import Path

import click

from kitchen_planner.errors import KitchenPlannerError, printable


def _progress(stream, total: int):
    """A tqdm bar on stderr for long corpora (hidden when not a terminal or for a handful of recipes)."""
    if total < 20 or not sys.stderr.isatty():
        return stream
    from tqdm import tqdm

    return tqdm(stream, total=total, unit="recipe", desc="evaluate", file=sys.stderr)


@click.command("evaluate")
@click.argument("recipes_dir", type=click.Path(path_type=Path, file_okay=False))
@click.argument("gold_dir", type=click.Path(path_type=Path, file_okay=False))
@click.option("--report", "report_dir", type=click.Path(path_type=Path, file_okay=False),
              help="Write CSV tables, summary.md, summary.html and plots into this folder.")
@click.option("--jobs", "-j", type=click.IntRange(min=0), default=0, show_default=True,
              help="Worker processes; 0 uses all cores (and one process for small corpora).")
@click.option("--scheduler", metavar="ADDRESS",
              help="Run the batch on a Dask cluster (dask.distributed scheduler address, e.g. tcp://host:8786).")
@click.option("--ignore-shared-missing", is_flag=True,
              help="Skip gold files whose recipe is absent, and succeed with a note when a folder is absent.")
@click.option("--max-failures", type=click.IntRange(min=0), default=40, show_default=True,
              help="Task problems listed in the terminal (all go to failures.csv).")
def evaluate_command(recipes_dir: Path, gold_dir: Path, report_dir: Path | None, jobs: int,
                     scheduler: str | None, ignore_shared_missing: bool, max_failures: int) -> None:
    """Score the analysis of RECIPES_DIR against the gold files in GOLD_DIR (spec section 5)."""
    from kitchen_planner.evaluation.scoring import evaluate_directory
    from kitchen_planner.evaluation.report import format_terminal, prepare_report, write_report

    outputs, created = None, False
    try:
        if report_dir is not None:  # the report's paths are checked before the evaluation runs
            outputs, created = prepare_report(report_dir)
        evaluation = evaluate_directory(recipes_dir, gold_dir, jobs=jobs, scheduler=scheduler,
                                        ignore_missing=ignore_shared_missing, progress=_progress)
        click.echo(format_terminal(evaluation, max_failures=max_failures))
        if outputs is not None:
            written = write_report(evaluation, report_dir, outputs)
            click.echo(f"report: {len(written)} files in {printable(report_dir)}")
    except BaseException as error:  # a coded error or Ctrl-C: the previous report stays as it was
        if outputs is not None:
            outputs.discard()
            if created:
                try:
                    report_dir.rmdir()
                except OSError:
                    pass
        if isinstance(error, KitchenPlannerError):
            click.echo(str(error), err=True)
            sys.exit(1)
        raise
