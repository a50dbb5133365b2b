"""The command line: thin click commands over functions that return values.

Exit codes: 0 success; 1 bad input or a failed run (a coded message on
stderr, no traceback); 2 wrong usage; 130 interrupted by Ctrl-C (one line,
[E903], and no output file changed).

The console script ``kitchen-planner`` starts in :mod:`kitchen_planner.console`, which runs a plain
``analyze`` without importing click and hands every other command line to :data:`main` here.
"""

from __future__ import annotations

import importlib
from pathlib import Path

import click

from kitchen_planner.console import (EXIT_HELP, EXIT_INTERRUPTED, RECIPE_SUFFIXES, analyze,  # noqa: F401
                                     expand_recipe_paths, leave_now_if_workers_were_stopped, stopped_pools)
from kitchen_planner.errors import InterruptedRun

#: Commands that live beside their stages, imported only when named (or listed by --help): `analyze` on
#: one recipe then loads neither the planning nor the evaluation command modules.
LAZY_COMMANDS: dict[str, tuple[str, str]] = {
    "evaluate": ("kitchen_planner.cli.evaluation", "evaluate_command"),
    "procedure": ("kitchen_planner.cli.planning", "procedure_command"),
    "layout": ("kitchen_planner.cli.planning", "layout_command"),
    "plan": ("kitchen_planner.cli.planning", "plan_command"),
    "view": ("kitchen_planner.cli.planning", "view_command"),
    "vocab": ("kitchen_planner.cli.vocab", "vocab_command"),
}


class _Commands(click.Group):
    """The main group: Ctrl-C in any command is one line on stderr and exit code 130, never a traceback.
    The commands of :data:`LAZY_COMMANDS` are imported when first asked for."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return sorted(set(super().list_commands(ctx)) | set(LAZY_COMMANDS))

    def get_command(self, ctx: click.Context, name: str) -> click.Command | None:
        command = super().get_command(ctx, name)
        if command is None and name in LAZY_COMMANDS:
            module_name, attribute = LAZY_COMMANDS[name]
            command = getattr(importlib.import_module(module_name), attribute)
            self.add_command(command, name)
        return command

    def invoke(self, ctx: click.Context):
        stopped_before = stopped_pools()
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            click.echo(str(InterruptedRun("interrupted (Ctrl-C); no output file was changed")), err=True)
            leave_now_if_workers_were_stopped(stopped_before)
            raise click.exceptions.Exit(EXIT_INTERRUPTED) from None


@click.group(cls=_Commands, epilog=EXIT_HELP)
@click.version_option(package_name="kitchen_planner")
def main() -> None:
    """kitchen_planner: Japanese recipes -> motion codes -> robot motion (Inagawa et al. 2021, with Drake)."""


@main.command("analyze", epilog=EXIT_HELP)
@click.argument("recipes", nargs=-1, required=True, type=click.Path(path_type=str))
@click.option("--format", "output_format", type=click.Choice(["tree", "json"]), default="tree", show_default=True,
              help="tree: the paper's Fig. 8 motion codes; json: the document of docs/analysis-json.md.")
@click.option("--output-dir", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="Write DIR/<file stem>.json for each recipe instead of printing.")
@click.option("--jobs", type=click.IntRange(min=0), default=1, show_default=True,
              help="Worker processes; 0 = every core.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Run on a Dask cluster at ADDRESS (needs the dask extra).")
def analyze_command(recipes: tuple[str, ...], output_format: str, output_dir: Path | None, jobs: int,
                    scheduler: str | None) -> None:
    """Analyse RECIPES (files or directories) into motion codes and tasks.

    With --output-dir the files are written as one set: each recipe's DIR/<stem>.json (a stem met twice
    gets -2, -3, ...) goes to a temporary file, renamed when the batch is done; an interrupted run or a
    failed write changes no file.  A recipe that cannot be read is reported and the others are written.
    """
    analyze(recipes, output_format=output_format, output_dir=output_dir, jobs=jobs, scheduler=scheduler,
            echo=click.echo)


if __name__ == "__main__":  # pragma: no cover
    main()
