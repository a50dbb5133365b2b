"""The command line: thin click commands over functions that return values.

Exit codes: 0 success; 1 bad input or a failed run (a coded message on
stderr, no traceback); 2 wrong usage.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import click

from kitchen_planner.errors import KitchenPlannerError

EXIT_HELP = "Exit codes: 0 success, 1 bad input or failure (coded message [Exxx] on stderr), 2 usage error."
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


@click.group(epilog=EXIT_HELP)
@click.version_option(package_name="kitchen_planner")
def main() -> None:
    """kitchen_planner: Japanese recipes -> motion codes -> robot motion (Inagawa et al. 2021, with Drake)."""


@main.command("analyze", epilog=EXIT_HELP)
@click.argument("recipes", nargs=-1, required=True, type=click.Path(path_type=str))
@click.option("--format", "output_format", type=click.Choice(["tree", "json"]), default="tree", show_default=True,
              help="tree: the paper's Fig. 8 motion codes; json: the document of docs/analysis-json.md.")
@click.option("--output-dir", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="Write DIR/<file stem>.json for each recipe instead of printing.")
@click.option("--jobs", type=int, default=1, show_default=True, help="Worker processes; 0 = every core.")
@click.option("--scheduler", default=None, metavar="ADDRESS",
              help="Run on a Dask cluster at ADDRESS (needs the dask extra).")
def analyze_command(recipes: tuple[str, ...], output_format: str, output_dir: Path | None, jobs: int,
                    scheduler: str | None) -> None:
    """Analyse RECIPES (files or directories) into motion codes and tasks."""
    from kitchen_planner.analysis.batch import iter_analyses
    from kitchen_planner.analysis.document import analysis_json, analysis_json_text, motion_code_tree, write_text_atomically

    paths = expand_recipe_paths(recipes)
    if not paths:
        _fail("[E901] no recipe files found in " + ", ".join(recipes))
    failures = 0
    documents = []
    try:
        results = iter_analyses(paths, jobs=jobs, scheduler=scheduler)
        for result in results:
            if result.error:
                failures += 1
                click.echo(result.error, err=True)
                continue
            analysis = result.analysis
            if output_dir is not None:
                target = output_dir / (Path(result.path).stem + ".json")
                write_text_atomically(target, analysis_json_text(analysis))
                click.echo(str(target))
            elif output_format == "json":
                if len(paths) == 1:
                    click.echo(analysis_json_text(analysis), nl=False)
                else:
                    documents.append(analysis_json(analysis))
            else:
                click.echo(motion_code_tree(analysis))
    except KitchenPlannerError as error:
        _fail(str(error))
    if documents:
        click.echo(json.dumps(documents, ensure_ascii=False, indent=2))
    if failures:
        sys.exit(1)


def _fail(message: str) -> None:
    click.echo(message, err=True)
    sys.exit(1)


def _register_optional_commands() -> None:
    """The evaluation and planning stages' commands live beside their stages."""
    from kitchen_planner.cli.evaluation import evaluate_command
    from kitchen_planner.cli.planning import plan_command, procedure_command, view_command

    for command in (evaluate_command, procedure_command, plan_command, view_command):
        main.add_command(command)


_register_optional_commands()


if __name__ == "__main__":  # pragma: no cover
    main()
