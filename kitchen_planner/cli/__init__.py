"""The command line: thin click commands over functions that return values.

Exit codes: 0 success; 1 bad input or a failed run (a coded message on
stderr, no traceback); 2 wrong usage; 130 interrupted by Ctrl-C (one line,
[E903], and no output file changed).
"""

from __future__ import annotations

import importlib
import json
import os
import sys
from pathlib import Path

import click

from kitchen_planner.errors import InterruptedRun, KitchenPlannerError, printable

EXIT_HELP = ("Exit codes: 0 success, 1 bad input or failure (coded message [Exxx] on stderr), 2 usage error, "
             "130 interrupted (Ctrl-C).")
EXIT_INTERRUPTED = 130
RECIPE_SUFFIXES = (".txt", ".json", ".jsonld", ".html", ".htm")


def expand_recipe_paths(arguments: tuple[str, ...]) -> list[Path]:
    """Files as given; a directory stands for its recipe files (sorted, not recursive)."""
    paths: list[Path] = []
    for argument in arguments:
        path = Path(argument)
        if path.is_dir():
            paths.extend(sorted(p for p in path.iterdir() if p.is_file() and p.suffix.lower() in RECIPE_SUFFIXES))
        else:
            paths.append(path)
    return paths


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
        stopped_before = _stopped_pools()
        try:
            return super().invoke(ctx)
        except KeyboardInterrupt:
            click.echo(str(InterruptedRun("interrupted (Ctrl-C); no output file was changed")), err=True)
            _leave_now_if_workers_were_stopped(stopped_before)
            raise click.exceptions.Exit(EXIT_INTERRUPTED) from None


def _stopped_pools() -> int:
    """How many worker pools this process has ended mid-work so far (0 before any batch ran)."""
    batch = sys.modules.get("kitchen_planner.analysis.batch")
    return 0 if batch is None else batch.stopped_pool_count()


def _leave_now_if_workers_were_stopped(stopped_before: int) -> None:
    """After Ctrl-C stopped this command's worker processes mid-result, exit at once: the interpreter would
    wait on their pipe.  Pools stopped by earlier calls in the same process (a library user, a test) do not count."""
    if _stopped_pools() <= stopped_before:
        return
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(EXIT_INTERRUPTED)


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
    from kitchen_planner.analysis.batch import iter_analyses
    from kitchen_planner.analysis.document import analysis_json, analysis_json_text, motion_code_tree
    from kitchen_planner.files import OutputSet, unique_names

    paths = expand_recipe_paths(recipes)
    if not paths:
        _fail("[E901] no recipe files found in " + ", ".join(printable(r) for r in recipes))
    failures = 0
    documents = []
    outputs = None
    created_dir = False
    try:
        targets: list[Path] = []
        if output_dir is not None:  # every output path checked before any work
            created_dir = _make_output_dir(output_dir)
            targets = [output_dir / name for name in unique_names([p.stem for p in paths], ".json")]
            outputs = OutputSet(targets)
            for path, target in zip(paths, targets):
                if target.name != path.stem + ".json":
                    click.echo(f"note: {printable(path)} has the name of an earlier recipe: writing "
                               f"{printable(target)}", err=True)
        results = iter_analyses(paths, jobs=jobs, scheduler=scheduler)
        for result in results:
            if result.error:
                failures += 1
                click.echo(printable(result.error), err=True)
                continue
            analysis = result.analysis
            if outputs is not None:
                outputs.write_text(targets[result.index], analysis_json_text(analysis))
            elif output_format == "json":
                if len(paths) == 1:
                    click.echo(analysis_json_text(analysis), nl=False)
                else:
                    documents.append(analysis_json(analysis))
            else:
                click.echo(motion_code_tree(analysis))
        if outputs is not None:
            for target in outputs.commit():
                click.echo(printable(target))
    except KitchenPlannerError as error:
        _discard(outputs, output_dir if created_dir else None)
        _fail(str(error))
    except BaseException:  # Ctrl-C: nothing half-written, no new empty folder
        _discard(outputs, output_dir if created_dir else None)
        raise
    if documents:
        click.echo(json.dumps(documents, ensure_ascii=False, indent=2, allow_nan=False))
    if failures:
        sys.exit(1)


def _make_output_dir(directory: Path) -> bool:
    """Create the output folder if needed (E714 when it cannot be); whether it was created."""
    if directory.is_dir():
        return False
    try:
        directory.mkdir(parents=True)
    except OSError as error:
        raise KitchenPlannerError(f"cannot create the output folder: {error.strerror or error}",
                                  path=str(directory), code="E714") from None
    return True


def _discard(outputs, created_dir: Path | None) -> None:
    if outputs is not None:
        outputs.discard()
    if created_dir is not None:
        try:
            created_dir.rmdir()  # only if still empty
        except OSError:
            pass


def _fail(message: str) -> None:
    click.echo(message, err=True)
    sys.exit(1)


if __name__ == "__main__":  # pragma: no cover
    main()
