"""Reports a person reads: a terminal table, and a folder of CSV files, a summary and plots.

:func:`format_terminal` returns text (the CLI echoes it); :func:`write_report` writes
``summary.md``, ``summary.html`` (plots embedded, opens from disk), CSV tables and PNG plots:
failure causes beside the paper's Fig. 13, F1 per code type, and per recipe results.
The files are one :class:`~kitchen_planner.files.OutputSet`: checked before the evaluation runs
(:func:`prepare_report`), written to temporaries, and renamed only when all were written, so a failed
or interrupted run leaves the previous report as it was.
"""

from __future__ import annotations

import base64
import html
import io
import math
from pathlib import Path

import pandas as pd
from matplotlib.figure import Figure

from kitchen_planner.errors import ExportError
from kitchen_planner.files import OutputSet
from kitchen_planner.evaluation.scoring import Evaluation
from kitchen_planner.evaluation.gold import display_width

#: Per recipe bars are drawn up to this many recipes; beyond, a histogram.
MAX_RECIPE_BARS = 60
#: Failure rows listed in the terminal (all of them go to failures.csv).
MAX_TERMINAL_FAILURES = 40


# --------------------------------------------------------------------------
# Text


def _cell(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return "-" if math.isnan(value) else f"{value:.4g}"
    return str(value)


def text_table(frame: pd.DataFrame, columns: list[str] | None = None, max_width: int = 70) -> str:
    """A plain-text table that lines up Japanese text (wide characters count two columns)."""
    columns = columns or list(frame.columns)
    rows = [[_cell(value) for value in record] for record in frame[columns].itertuples(index=False)]
    rows = [[value if display_width(value) <= max_width else _clip(value, max_width) for value in row] for row in rows]
    widths = [max([display_width(name), *(display_width(row[k]) for row in rows)]) for k, name in enumerate(columns)]

    def line(values: list[str]) -> str:
        return "  ".join(value + " " * (width - display_width(value)) for value, width in zip(values, widths)).rstrip()

    separator = "  ".join("-" * width for width in widths)
    return "\n".join([line(columns), separator, *(line(row) for row in rows)])


def _clip(text: str, width: int) -> str:
    out = ""
    for character in text:
        if display_width(out + character) > width - 1:
            break
        out += character
    return out + "…"


def format_terminal(evaluation: Evaluation, *, max_failures: int = MAX_TERMINAL_FAILURES) -> str:
    """The report as text: measures beside the paper's, per type scores, causes, then failures."""
    parts = ["Recipe analysis against gold (paper: Inagawa et al. 2021, Sec. Evaluation)", "",
             text_table(evaluation.summary), "", "Per code type", text_table(evaluation.code_types), "",
             "Failure causes (share of task problems; of failed recipes by their main cause; paper's Fig. 13)",
             text_table(evaluation.causes[["cause", "task_problems", "share_of_task_problems_pct", "failed_recipes",
                                           "share_of_failed_recipes_pct", "paper_share_pct"]])]
    failures = evaluation.failures
    if len(failures):
        shown = failures.head(max_failures)
        parts += ["", f"Task problems ({len(failures)}" + (f", first {max_failures}" if len(failures) > max_failures
                                                            else "") + ")",
                  text_table(shown, ["recipe", "step", "status", "gold", "predicted", "cause", "detail"],
                             max_width=48)]
    parts += [f"not analysed: {error}" for error in evaluation.recipes["error"].dropna()]
    parts += list(evaluation.notes)
    return "\n".join(parts)


# --------------------------------------------------------------------------
# Plots (matplotlib's Figure directly: no pyplot state, no display needed)


def plot_causes(evaluation: Evaluation) -> Figure:
    """Failure causes, our shares beside the paper's Fig. 13."""
    causes = evaluation.causes
    figure = Figure(figsize=(8, 4.2), layout="constrained")
    axes = figure.add_subplot()
    positions = range(len(causes))
    width = 0.27
    ours_tasks = causes["share_of_task_problems_pct"].fillna(0)
    ours_recipes = causes["share_of_failed_recipes_pct"].fillna(0)
    paper = causes["paper_share_pct"].fillna(0)
    axes.barh([p - width for p in positions], ours_tasks, height=width, label="ours: task problems")
    axes.barh(list(positions), ours_recipes, height=width, label="ours: failed recipes (main cause)")
    axes.barh([p + width for p in positions], paper, height=width, label="paper (Fig. 13)")
    axes.set_yticks(list(positions), causes["cause"])
    axes.invert_yaxis()
    axes.set_xlabel("share (%)")
    axes.set_title("Failure causes")
    axes.legend(loc="lower right", fontsize="small")
    return figure


def plot_code_type_f1(evaluation: Evaluation) -> Figure:
    """Precision, recall and F1 per code type."""
    table = evaluation.code_types
    figure = Figure(figsize=(7, 3.6), layout="constrained")
    axes = figure.add_subplot()
    positions = range(len(table))
    width = 0.27
    for offset, column in ((-width, "precision"), (0.0, "recall"), (width, "f1")):
        axes.bar([p + offset for p in positions], table[column].fillna(0), width=width, label=column)
    axes.set_xticks(list(positions), table["type"])
    axes.set_ylim(0, 1.05)
    axes.set_ylabel("score")
    axes.set_title("Per code type (missing bars: no such codes)")
    figure.legend(loc="outside upper right", ncols=3, fontsize="small")
    return figure


def plot_recipes(evaluation: Evaluation) -> Figure:
    """Per recipe task recall and precision (a histogram of recall for large corpora)."""
    recipes = evaluation.recipes
    figure = Figure(figsize=(8, 3.8), layout="constrained")
    axes = figure.add_subplot()
    recall = (recipes["matched_tasks"] / recipes["gold_tasks"].where(recipes["gold_tasks"] > 0)).fillna(1.0)
    precision = (recipes["matched_tasks"] / recipes["predicted_tasks"].where(recipes["predicted_tasks"] > 0)).fillna(
        1.0)
    if len(recipes) <= MAX_RECIPE_BARS:
        positions = range(len(recipes))
        colours = ["tab:green" if exact else "tab:orange" for exact in recipes["exact"]]
        axes.bar([p - 0.2 for p in positions], recall, width=0.4, color=colours, label="task recall (green: exact)")
        axes.bar([p + 0.2 for p in positions], precision, width=0.4, color="tab:gray", label="task precision")
        axes.set_xticks(list(positions), recipes["recipe"], rotation=60, ha="right", fontsize="small")
        axes.set_ylim(0, 1.05)
        figure.legend(loc="outside upper right", ncols=2, fontsize="small")
    else:
        axes.hist(recall, bins=20, range=(0, 1))
        axes.set_xlabel("task recall per recipe")
        axes.set_ylabel("recipes")
    figure.suptitle("Per recipe")
    return figure


PLOTS = {"causes.png": plot_causes, "code_type_f1.png": plot_code_type_f1, "recipes.png": plot_recipes}


# --------------------------------------------------------------------------
# Files


CSV_TABLES = ("summary", "recipes", "steps", "failures", "code_types", "causes")


def report_file_names() -> tuple[str, ...]:
    """The files a report folder holds."""
    return (*(f"{name}.csv" for name in CSV_TABLES), *PLOTS, "summary.md", "summary.html")


def prepare_report(directory: str | Path) -> tuple[OutputSet, bool]:
    """Check (and create, if missing) the report folder before any work: its output set, and whether it was made.

    E710 when the folder cannot be made or is a file; E714 when it is not writable.
    """
    directory = Path(directory)
    created = False
    if directory.exists() and not directory.is_dir():
        raise ExportError("the report path is not a folder", path=str(directory), code="E710")
    if not directory.exists():
        try:
            directory.mkdir(parents=True)
        except OSError as error:
            raise ExportError(f"cannot create the report folder: {error.strerror}", path=str(directory),
                              code="E710") from None
        created = True
    return OutputSet(directory / name for name in report_file_names()), created


def figure_png(figure: Figure) -> bytes:
    """A figure as PNG bytes (for files, HTML and notebooks)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=110)
    return buffer.getvalue()


def render_markdown(evaluation: Evaluation, images: dict[str, str] | None = None) -> str:
    """The summary in Markdown; ``images`` maps plot names to the paths to link."""
    def table(frame: pd.DataFrame) -> str:
        header = "| " + " | ".join(frame.columns) + " |"
        rule = "| " + " | ".join("---" for _ in frame.columns) + " |"
        body = ["| " + " | ".join(_cell(value).replace("|", "\\|").replace("\n", " ") for value in record) + " |"
                for record in frame.itertuples(index=False)]
        return "\n".join([header, rule, *body])

    lines = ["# Recipe analysis evaluation", "",
             "Measures beside the paper's own figures (50 recipes, 33 after its prerequisites, 19 correct, 57.6 %;",
             "Fig. 13: unique or ambiguous expressions 40 %, database gaps 33 %, redundant content 13 %,",
             "word segmentation 13 %). Each task problem has a cause diagnosed from the pipeline's own",
             "intermediate results (morphemes, code matches, exclusions) and the vocabulary.",
             "", table(evaluation.summary), "", "## Per code type", "", table(evaluation.code_types), "",
             "## Failure causes", "", table(evaluation.causes), ""]
    for name, link in (images or {}).items():
        lines += [f"![{name}]({link})", ""]
    if len(evaluation.failures):
        lines += ["## Task problems", "", table(evaluation.failures), ""]
    lines += [f"- {note}" for note in evaluation.notes]
    return "\n".join(lines) + "\n"


def render_html(evaluation: Evaluation, pngs: dict[str, bytes]) -> str:
    """The summary as one self-contained HTML page (plots embedded as data URIs)."""
    def table(frame: pd.DataFrame) -> str:
        return frame.to_html(index=False, na_rep="-", float_format=lambda value: f"{value:.4g}", escape=True,
                             border=0, classes="table")

    images = "".join(f'<figure><img alt="{html.escape(name)}" src="data:image/png;base64,'
                     f'{base64.b64encode(data).decode()}"></figure>' for name, data in pngs.items())
    failures = f"<h2>Task problems</h2>{table(evaluation.failures)}" if len(evaluation.failures) else ""
    notes = "".join(f"<li>{html.escape(note)}</li>" for note in evaluation.notes)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Recipe analysis evaluation</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:80em}} table{{border-collapse:collapse;font-size:90%}}
td,th{{border-bottom:1px solid #ccc;padding:.2em .6em;text-align:left}} img{{max-width:100%}}</style></head>
<body><h1>Recipe analysis evaluation</h1>
<p>Measures beside the paper's own figures (50 recipes, 33 after its prerequisites, 19 correct, 57.6 %;
Fig. 13: 40 / 33 / 13 / 13 %).</p>
{table(evaluation.summary)}<h2>Per code type</h2>{table(evaluation.code_types)}
<h2>Failure causes</h2>{table(evaluation.causes)}{images}{failures}<ul>{notes}</ul></body></html>
"""


def write_report(evaluation: Evaluation, directory: str | Path, outputs: OutputSet | None = None) -> tuple[Path, ...]:
    """Write CSV tables, PNG plots, ``summary.md`` and ``summary.html`` into ``directory``; return the paths.

    ``outputs`` is the set :func:`prepare_report` checked before the evaluation (made here when None);
    the files replace the previous ones together, or, on any error, not at all.
    """
    directory = Path(directory)
    created = False
    if outputs is None:
        outputs, created = prepare_report(directory)
    try:
        for name in CSV_TABLES:
            outputs.write_text(directory / f"{name}.csv", getattr(evaluation, name).to_csv(index=False))
        pngs = {}
        for name, plot in PLOTS.items():
            pngs[name] = figure_png(plot(evaluation))
            outputs.write_bytes(directory / name, pngs[name])
        outputs.write_text(directory / "summary.md", render_markdown(evaluation, {name: name for name in PLOTS}))
        outputs.write_text(directory / "summary.html", render_html(evaluation, pngs))
        return outputs.commit()
    except BaseException:
        outputs.discard()
        if created:
            try:
                directory.rmdir()
            except OSError:
                pass
        raise
