"""The console entry ``kitchen-planner``: the command line of :mod:`kitchen_planner.cli`, started light.

A plain ``analyze`` run (recipe paths, ``--format tree|json``, ``--jobs N``) is parsed here and runs
:func:`analyze` without importing click, which costs about as much as the analysis module imports it
would wait for; everything else (other commands, ``--help``, ``--output-dir``, ``--scheduler``, a usage
error, anything this parser is not sure of) goes to the click group, which gives the same result for the
same arguments.  The garbage collector is off while modules, the vocabulary and the first recipe load (the
tens of thousands of objects they make are long-lived: collecting them finds nothing), then the objects
made so far are frozen out of later collections.
"""

from __future__ import annotations

import gc
import json
import os
import sys
from pathlib import Path

from kitchen_planner.errors import InterruptedRun, KitchenPlannerError, printable

EXIT_HELP = ("Exit codes: 0 success, 1 bad input or failure (coded message [Exxx] on stderr), 2 usage error, "
             "130 interrupted (Ctrl-C).")
EXIT_INTERRUPTED = 130
RECIPE_SUFFIXES = (".txt", ".json", ".jsonld", ".html", ".htm")
ANALYZE_FORMATS = ("tree", "json")


def main(argv: list[str] | None = None) -> int:
    """Run the command line on ``argv`` (default ``sys.argv[1:]``); the exit code."""
    arguments = sys.argv[1:] if argv is None else list(argv)
    collecting = gc.isenabled()
    gc.disable()
    try:
        request = plain_analyze_request(arguments)
        if request is None:
            from kitchen_planner.cli import main as click_main

            _resume_collection(collecting)
            return click_main.main(args=arguments)
        return _run_plain_analyze(*request, collecting=collecting)
    finally:
        _resume_collection(collecting)


def plain_analyze_request(arguments: list[str]) -> tuple[tuple[str, ...], str, int] | None:
    """(recipes, format, jobs) when ``arguments`` are ``analyze`` with recipe paths and at most one
    ``--format`` (tree or json) and one ``--jobs`` (digits), as ``--name value`` or ``--name=value``;
    None for anything else (the click group parses it, and reports what is wrong)."""
    if len(arguments) < 2 or arguments[0] != "analyze":
        return None
    options: dict[str, str] = {}
    recipes: list[str] = []
    rest = iter(arguments[1:])
    for argument in rest:
        if not argument.startswith("-"):
            recipes.append(argument)
            continue
        name, equals, value = argument.partition("=")
        if name not in ("--format", "--jobs") or name in options:
            return None  # another option, --help, --, a path starting with -, or a repeated option
        if not equals:
            value = next(rest, None)
            if value is None:
                return None
        options[name] = value
    output_format = options.get("--format", "tree")
    jobs = options.get("--jobs", "1")
    if not recipes or output_format not in ANALYZE_FORMATS or not (jobs.isascii() and jobs.isdigit()):
        return None
    return tuple(recipes), output_format, int(jobs)


def _resume_collection(collecting: bool) -> None:
    """Turn the collector back on (if it was on), leaving the objects made so far out of its passes."""
    if collecting and not gc.isenabled():
        gc.freeze()
        gc.enable()


def _run_plain_analyze(recipes: tuple[str, ...], output_format: str, jobs: int, *, collecting: bool) -> int:
    """:func:`analyze` as the click command runs it: Ctrl-C is one line and exit code 130.  With worker
    processes the collector is back on first (they would inherit it off)."""
    if jobs != 1:
        _resume_collection(collecting)
    stopped_before = stopped_pools()
    try:
        analyze(recipes, output_format=output_format, output_dir=None, jobs=jobs, scheduler=None, echo=echo,
                after_first=lambda: _resume_collection(collecting))
    except SystemExit as leaving:
        return _exit_code(leaving.code)
    except KeyboardInterrupt:
        echo(str(InterruptedRun("interrupted (Ctrl-C); no output file was changed")), err=True)
        leave_now_if_workers_were_stopped(stopped_before)
        return EXIT_INTERRUPTED
    except BrokenPipeError:
        return _broken_pipe()
    return 0


def _exit_code(code) -> int:
    if code is None:
        return 0
    if isinstance(code, int):
        return code
    print(code, file=sys.stderr)
    return 1


def _broken_pipe() -> int:
    """The reader of our output went away (``| head``): exit 1 quietly, as click does."""
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, sys.stdout.fileno())  # the interpreter's final flush would fail again
    return 1


def echo(message: str, *, err: bool = False, nl: bool = True) -> None:
    """Write ``message`` (and a line break) to stdout or stderr and flush, as ``click.echo`` does; text
    with an escape character goes through ``click.echo`` itself (it removes colour codes from non-terminals)."""
    text = message + "\n" if nl else message
    if "\x1b" in text or not _utf8(sys.stderr if err else sys.stdout):
        import click

        click.echo(message, err=err, nl=nl)
        return
    stream = sys.stderr if err else sys.stdout
    stream.write(text)
    stream.flush()


def _utf8(stream) -> bool:
    """Whether ``stream`` writes UTF-8 (click re-wraps an ASCII stream; then click writes)."""
    encoding = (getattr(stream, "encoding", None) or "").lower().replace("-", "").replace("_", "")
    return encoding == "utf8"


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


def analyze(recipes: tuple[str, ...], *, output_format: str, output_dir: Path | None, jobs: int,
            scheduler: str | None, echo=echo, after_first=None) -> None:
    """The ``analyze`` command (its help is the click command's docstring): prints or writes each
    recipe's analysis, reports unreadable recipes on stderr and exits 1 after them (``sys.exit``).
    ``after_first`` is called once, after the first recipe's result."""
    from kitchen_planner.analysis.batch import iter_analyses
    from kitchen_planner.analysis.document import analysis_json, analysis_json_text, motion_code_tree
    from kitchen_planner.files import OutputSet, unique_names

    paths = expand_recipe_paths(recipes)
    if not paths:
        _fail("[E901] no recipe files found in " + ", ".join(printable(r) for r in recipes), echo)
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
                    echo(f"note: {printable(path)} has the name of an earlier recipe: writing "
                         f"{printable(target)}", err=True)
        results = iter_analyses(paths, jobs=jobs, scheduler=scheduler)
        for result in results:
            if after_first is not None:
                after_first()
                after_first = None
            if result.error:
                failures += 1
                echo(printable(result.error), err=True)
                continue
            analysis = result.analysis
            if outputs is not None:
                outputs.write_text(targets[result.index], analysis_json_text(analysis))
            elif output_format == "json":
                if len(paths) == 1:
                    echo(analysis_json_text(analysis), nl=False)
                else:
                    documents.append(analysis_json(analysis))
            else:
                echo(motion_code_tree(analysis))
        if outputs is not None:
            for target in outputs.commit():
                echo(printable(target))
    except KitchenPlannerError as error:
        _discard(outputs, output_dir if created_dir else None)
        _fail(str(error), echo)
    except BaseException:  # Ctrl-C: nothing half-written, no new empty folder
        _discard(outputs, output_dir if created_dir else None)
        raise
    if documents:
        echo(json.dumps(documents, ensure_ascii=False, indent=2, allow_nan=False))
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


def _fail(message: str, echo=echo) -> None:
    echo(message, err=True)
    sys.exit(1)


def stopped_pools() -> int:
    """How many worker pools this process has ended mid-work so far (0 before any batch ran)."""
    batch = sys.modules.get("kitchen_planner.analysis.batch")
    return 0 if batch is None else batch.stopped_pool_count()


def leave_now_if_workers_were_stopped(stopped_before: int) -> None:
    """After Ctrl-C stopped this command's worker processes mid-result, exit at once: the interpreter would
    wait on their pipe.  Pools stopped by earlier calls in the same process (a library user, a test) do not count."""
    batch = sys.modules.get("kitchen_planner.analysis.batch")
    if batch is not None:  # a batch suspended in the consumer when Ctrl-C came: end its workers now
        batch.stop_running_pools()
    if stopped_pools() <= stopped_before:
        return
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError):
            pass
    os._exit(EXIT_INTERRUPTED)
