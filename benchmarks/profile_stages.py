"""Where the time goes, by stage: cProfile of analysis (the slowest dev recipes) and of the plan command.

    cd /work/main && python3 benchmarks/profile_stages.py analysis [--recipes 4] [--repeat 15]
    cd /work/main && python3 benchmarks/profile_stages.py plan [-- kitchen-planner plan arguments]
    cd /work/main && python3 benchmarks/profile_stages.py plan-stages [--save /tmp/pancake.pkl]
    cd /work/main && python3 benchmarks/profile_stages.py verify-stages /tmp/pancake.pkl [--repeat 3]
    cd /work/main && python3 benchmarks/profile_stages.py verify-instructions /tmp/pancake.pkl

``analysis`` times every recipe of tests/data/webstyle/dev/ once, then profiles ``analyze_file`` on the
``--recipes`` slowest (per recipe), ``--repeat`` times each after a warm-up.  ``plan`` profiles
``kitchen-planner plan examples/pancake.txt -o /tmp/p.job --html /tmp/p.html`` (the README's main command) in this
process (main process only).
Both print the share of each stage (cumulative time of the functions that make it up; sub-stages are
indented) and the functions with the most own time, on the CPU clock by default (``--timer wall``
otherwise).  cProfile slows pure-Python code more than compiled calls, so the Python shares are upper
bounds.  ``plan-stages`` times the command's top-level stages (the recording included) in CPU without a profiler,
with the verifier's signed-distance queries of each (``kitchen-planner plan --profile`` prints the same stages' CPU
seconds); ``--save`` keeps the plan and its layout (pickle).  ``verify-stages`` times verification and the job
file's point selection and check on a saved plan, ``--repeat`` times in one process with one verifier, so that a
change to the verifier can be compared without planning again (on this shared machine compare runs of one process,
interleaved: CPU seconds move by 15 % with the other sessions' load); it also counts the measurements the
near-first query decided (verifier.NEAR_WITHIN_M).  ``verify-instructions`` counts the CPU instructions of one
verification and one job file on a saved plan under valgrind's callgrind (the load cannot disturb them; about
30 G instructions, 10 to 20 minutes of wall time here), the signed-distance query's share included.
benchmarks/PROFILE.md reads these figures.
"""

from __future__ import annotations

import argparse
import cProfile
import pstats
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

#: (label, indent, (file suffix, function name)) of each stage, in pipeline order.
ANALYSIS_STAGES = (
    ("read and parse (reader.read_recipe)", 0, ("analysis/reader.py", "read_recipe")),
    ("extraction (Extractor.extract)", 0, ("analysis/extraction.py", "extract")),
    ("span matching (Extractor._items)", 1, ("analysis/extraction.py", "_items")),
    ("Extractor._match", 2, ("analysis/extraction.py", "_match")),
    ("Vocabulary.matches_at", 3, ("analysis/vocabulary.py", "matches_at")),
    ("Extractor._food_mentions", 3, ("analysis/extraction.py", "_food_mentions")),
    ("Extractor._vocab_item", 3, ("analysis/extraction.py", "_vocab_item")),
    ("Extractor._may_start_code (skips tokens that start nothing)", 2, ("analysis/extraction.py", "_may_start_code")),
    ("tokenising pieces (_tokenize_piece)", 1, ("analysis/extraction.py", "_tokenize_piece")),
    ("morphology.tokenize", 2, ("analysis/morphology.py", "tokenize")),
    ("sequencing (Sequencer.sequence)", 0, ("analysis/sequencing.py", "sequence")),
    ("_conditional_marker", 1, ("analysis/sequencing.py", "_conditional_marker")),
    ("step headings (pipeline.split_heading, re-extracts)", 0, ("analysis/pipeline.py", "split_heading")),
)
PLAN_STAGES = (
    ("recipe analysis (cli _analyse)", 0, ("cli/planning.py", "_analyse")),
    ("kitchen composition (kitchen.compose_kitchen)", 0, ("planning/kitchen.py", "compose_kitchen")),
    ("planning (plan_recipe_with_stats)", 0, ("planning/planner.py", "plan_recipe_with_stats")),
    ("layout validation (scene.validate_layout)", 1, ("planning/scene.py", "validate_layout")),
    ("scene builds (scene.build_scene)", 1, ("planning/scene.py", "build_scene")),
    ("ProcessModelDirectives", 2, ("~", "<built-in method pydrake.multibody.parsing.ProcessModelDirectives>")),
    ("key poses (ik.solve_ik)", 1, ("planning/ik.py", "solve_ik")),
    ("joint paths (RecipePlanner._path)", 1, ("planning/planner.py", "_path")),
    ("trajectory optimisation (trajectory._kto)", 2, ("planning/trajectory.py", "_kto")),
    ("RRT-Connect (trajectory.rrt_connect_path)", 2, ("planning/trajectory.py", "rrt_connect_path")),
    ("Toppra (trajectory.retime_toppra)", 2, ("planning/trajectory.py", "retime_toppra")),
    ("dense collision checks (trajectory.collision_free)", 2, ("planning/trajectory.py", "collision_free")),
    ("dense collision checks (trajectory.first_collision)", 2, ("planning/trajectory.py", "first_collision")),
    ("all CheckConfigsCollisionFree batches", 2, ("~", "<built-in method pydrake.planning.CheckConfigsCollisionFree>")),
    ("blends (RecipePlanner._blend)", 1, ("planning/planner.py", "_blend")),
    ("verification (verify.verify_plan)", 0, ("planning/verify.py", "verify_plan")),
    ("the verifier's model (KitchenModel.__init__)", 1, ("verification/model.py", "__init__")),
    ("signed-distance queries (KitchenModel.contacts)", 1, ("verification/model.py", "contacts")),
    ("export (export.write_job_file)", 0, ("export/job_file.py", "write_job_file")),
    ("point selection, chords checked as written (sparse.sparse_points)", 1, ("export/sparse.py", "sparse_points")),
    ("corridor test (sparse._deviation_limit)", 2, ("export/sparse.py", "_deviation_limit")),
    ("check of the written text (program.verify_written)", 1, ("export/program.py", "verify_written")),
    ("Meshcat recording (viewer.record_html)", 0, ("planning/viewer.py", "record_html")),
    ("keyframe search (viewer._keyframe_ticks)", 1, ("planning/viewer.py", "_keyframe_ticks")),
    ("held objects' tracks (verify.held_object_tracks)", 0, ("planning/verify.py", "held_object_tracks")),
    ("all Solve calls (SNOPT/IPOPT)", 0, ("~", "<built-in method pydrake.solvers.Solve>")),
    ("all CheckConfigCollisionFree calls", 0, ("~", "<built-in method pydrake.planning.CheckConfigCollisionFree>")),
)


def _cumulative(stats: pstats.Stats, suffix: str, name: str) -> tuple[float, int]:
    total, calls = 0.0, 0
    for (filename, _, function), (_, ncalls, _, cumtime, _) in stats.stats.items():
        if function == name and (filename.endswith(suffix) or suffix == "~" == filename):
            total += cumtime
            calls += ncalls
    return total, calls


def report(stats: pstats.Stats, stages, whole_s: float, top: int = 20) -> None:
    print(f"{'stage':<58} {'s':>8} {'share':>6} {'calls':>7}")
    for label, indent, (suffix, name) in stages:
        seconds, calls = _cumulative(stats, suffix, name)
        if calls:
            print(f"{'  ' * indent + label:<58} {seconds:>8.2f} {100 * seconds / whole_s:>5.0f}% {calls:>7}")
        else:
            print(f"{'  ' * indent + label:<58} {'(not called)':>8}")
    print(f"\nfunctions with the most own time (of {whole_s:.1f} s profiled):")
    stats.sort_stats("tottime").print_stats(top)


_TIMER = {"wall": time.perf_counter, "cpu": time.process_time}
_timer_name = "cpu"


def _profiler() -> cProfile.Profile:
    """cProfile with the chosen clock: CPU (the default: immune to the machine's load, but each reading costs
    about a microsecond, which inflates functions called very often) or wall (cheaper, but load shows)."""
    return cProfile.Profile(_TIMER[_timer_name])


def profile_analysis(count: int, repeat: int) -> None:
    from kitchen_planner.analysis.batch import worker_vocabulary
    from kitchen_planner.analysis.pipeline import analyze_file

    worker_vocabulary()
    paths = sorted(p for p in (ROOT / "tests/data/webstyle/dev").iterdir() if p.suffix in (".txt", ".json", ".html"))
    timed = []
    for path in paths:
        analyze_file(path)  # warm-up
        started = time.process_time()
        analysis = analyze_file(path)
        timed.append((time.process_time() - started, path, sum(len(s.text) for s in analysis.recipe.steps)))
    slowest = sorted(timed, reverse=True)[:count]
    for seconds, path, chars in slowest:
        print(f"slow recipe {path.name}: {seconds * 1000:.1f} ms CPU, {chars} step characters "
              f"({seconds / chars * 1e6:.0f} us/char)")
    profile = _profiler()
    started = time.process_time()
    profile.enable()
    for _ in range(repeat):
        for _, path, _ in slowest:
            analyze_file(path)
    profile.disable()
    whole = time.process_time() - started
    stats = pstats.Stats(profile)
    whole_s, _ = _cumulative(stats, "analysis/pipeline.py", "analyze_file")
    print(f"profiled {repeat} x {len(slowest)} analyses: {whole:.1f} s CPU under cProfile ({_timer_name} clock)\n")
    report(stats, ANALYSIS_STAGES, whole_s)


def profile_plan(cli_arguments: list[str]) -> None:
    from kitchen_planner.cli import main as cli_main

    arguments = cli_arguments or ["plan", str(ROOT / "examples/pancake.txt"), "-o", "/tmp/p.job",
                                  "--html", "/tmp/p.html"]
    profile = _profiler()
    started = time.process_time()
    profile.enable()
    try:
        cli_main.main(args=arguments, prog_name="kitchen-planner", standalone_mode=False)
    except SystemExit as stop:  # a coded error: the profile up to it is still worth reading
        print(f"(the command exited with status {stop.code})")
    finally:
        profile.disable()
    whole = time.process_time() - started
    print(f"kitchen-planner {' '.join(arguments)}: {whole:.1f} s CPU under cProfile ({_timer_name} clock)\n")
    report(pstats.Stats(profile), PLAN_STAGES, whole)


def _count_queries(counts: list[int]) -> None:
    """Count the verifier's signed-distance queries (one a measured configuration) into counts[0]."""
    from kitchen_planner.verification.model import KitchenModel

    contacts = KitchenModel.contacts

    def counted(self, *args, **kwargs):
        counts[0] += 1
        return contacts(self, *args, **kwargs)

    KitchenModel.contacts = counted


def _count_near(counts: list[int]) -> None:
    """Count the near-first measurements (verifier.Walk._near_measurement): counts[0] asked near, counts[1] decided."""
    from kitchen_planner.verification import verifier

    near_measurement = getattr(verifier.Walk, "_near_measurement", None)
    if near_measurement is None:  # code from before the near-first query (compared side by side)
        return

    def counted(self, *args):
        result = near_measurement(self, *args)
        counts[0] += 1
        counts[1] += result is not None
        return result

    verifier.Walk._near_measurement = counted


def _verify_and_export(path: str):
    """(run(): verification and the job file's selection and check of the plan saved at ``path``, each timed, with
    the verifier's queries and near-first counts of each)."""
    import logging
    import pickle

    from kitchen_planner.export import program
    from kitchen_planner.export.job_file import job_file_text
    from kitchen_planner.planning.verify import verify_plan
    from kitchen_planner.verification import Verifier, VerifierSettings

    logging.getLogger("drake").setLevel(logging.WARNING)
    with open(path, "rb") as stream:
        plan, layout = pickle.load(stream)
    verifier = Verifier(layout, VerifierSettings(), foods=plan.foods)
    queries, near = [0], [0, 0]
    _count_queries(queries)
    _count_near(near)

    def verification():
        return verify_plan(plan, layout, verifier=verifier)

    def job_file():
        program._CACHE.clear()  # the job file's selection is cached per plan: select again
        return job_file_text(plan, verify=verifier)

    return verification, job_file, queries, near


def count_verify_instructions(path: str, child: bool = False) -> int:
    """Instructions (callgrind) of verification and of the job file on the saved plan; 2 without valgrind.
    ``child``: the process measured (under valgrind)."""
    import os
    import shutil
    import subprocess
    import tempfile

    if child:
        verification, job_file, queries, near = _verify_and_export(path)

        def dump(label: str) -> None:
            subprocess.run(["callgrind_control", f"--dump={label}", str(os.getpid())], check=True,
                           stdout=subprocess.DEVNULL)

        dump("setup")
        report = verification()
        dump("verification")
        counts = queries[0], near[1]
        job_file()
        dump("jobfile")
        print(report.describe())
        print(f"{counts[0]} {counts[1]} {queries[0] - counts[0]} {near[1] - counts[1]}")  # last: the parent reads it
        return 0
    if not shutil.which("valgrind") or not shutil.which("callgrind_control"):
        print("valgrind (callgrind) is not installed")
        return 2
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from bench_instructions import _counts

    with tempfile.TemporaryDirectory() as folder:
        run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={folder}/callgrind.out.%p",
                              sys.executable, __file__, "verify-instructions", path, _CALLGRIND_CHILD],
                             capture_output=True, text=True)
        if run.returncode != 0:
            print(run.stdout + run.stderr)
            return 1
        counts = _counts(Path(folder))
    lines = run.stdout.strip().splitlines()
    v_queries, v_near, j_queries, j_near = (int(x) for x in lines[-1].split())
    print("\n".join(lines[:-1]))  # the verification report
    print(f"verification {counts['verification'] / 1e9:.3f} G instructions ({v_queries} queries, {v_near} decided "
          f"near), job file {counts['jobfile'] / 1e9:.3f} G ({j_queries} queries, {j_near} decided near)")
    return 0


_CALLGRIND_CHILD = "--under-callgrind"


def time_verify_stages(path: str, repeat: int) -> None:
    """Verification and the job file's selection and check of a saved plan (plan-stages --save), ``repeat`` times."""
    verification, job_file, queries, near = _verify_and_export(path)
    rows = []
    for run in range(repeat):
        started, before, near_before = time.process_time(), queries[0], near[1]
        verification()
        middle, between, near_between = time.process_time(), queries[0], near[1]
        job_file()
        rows.append((middle - started, between - before, time.process_time() - middle, queries[0] - between))
        print(f"run {run + 1}: verification {rows[-1][0]:6.2f} s CPU ({rows[-1][1]} queries, "
              f"{near_between - near_before} decided near), job file {rows[-1][2]:6.2f} s CPU ({rows[-1][3]} queries, "
              f"{near[1] - near_between} decided near)", flush=True)
    print(f"least: verification {min(r[0] for r in rows):.2f} s, job file {min(r[2] for r in rows):.2f} s")


def time_plan_stages(save: str | None = None) -> None:
    """The plan command's top-level stages timed in CPU without a profiler (what the profile's shares scale)."""
    import logging

    from kitchen_planner import export
    from kitchen_planner.analysis.pipeline import analyze_file
    from kitchen_planner.errors import KitchenPlannerError
    from kitchen_planner.planning.kitchen import compose_kitchen
    from kitchen_planner.planning.planner import PlannerOptions, plan_recipe_with_stats
    from kitchen_planner.planning.verify import verify_plan

    logging.getLogger("drake").setLevel(logging.WARNING)
    rows = []
    queries = [0]  # the verifier's signed-distance queries (one a measured configuration)
    _count_queries(queries)

    def stage(label, function):
        started, before = time.process_time(), queries[0]
        try:
            return function()
        finally:
            rows.append((label, time.process_time() - started, queries[0] - before))

    try:
        analysis = stage("recipe analysis", lambda: analyze_file(ROOT / "examples/pancake.txt"))
        layout = stage("kitchen composition", lambda: compose_kitchen(analysis, seed=0).layout)
        plan, _ = stage("planning", lambda: plan_recipe_with_stats(analysis, layout, PlannerOptions(seed=0)))
        if save:
            import pickle

            with open(save, "wb") as stream:
                pickle.dump((plan, layout), stream)
        stage("verification", lambda: verify_plan(plan, layout))
        stage("export (job file)", lambda: export.write_job_file(plan, "/tmp/p.job"))
        from kitchen_planner.planning import viewer
        from kitchen_planner.planning.verify import held_object_tracks

        stage("Meshcat recording", lambda: viewer.record_html(
            layout, plan, "/tmp/p.html", object_tracks=held_object_tracks(plan, layout)))
    except KitchenPlannerError as error:
        print(f"(stopped: {error})")
    total = sum(seconds for _, seconds, _ in rows)
    for label, seconds, count in rows:
        print(f"{label:<24} {seconds:>7.2f} s CPU {100 * seconds / total:>4.0f}%"
              + (f"  {count:>6} verifier signed-distance queries" if count else ""))
    print(f"{'total':<24} {total:>7.2f} s CPU (imports not counted)")


def main() -> None:
    if len(sys.argv) == 4 and sys.argv[1] == "verify-instructions" and sys.argv[3] == _CALLGRIND_CHILD:
        sys.exit(count_verify_instructions(sys.argv[2], child=True))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", choices=("analysis", "plan", "plan-stages", "verify-stages", "verify-instructions"))
    parser.add_argument("--save", default=None, help="plan-stages: keep the plan and layout in this file (pickle)")
    parser.add_argument("--recipes", type=int, default=4, help="analysis: how many of the slowest dev recipes")
    parser.add_argument("--repeat", type=int, default=None,
                        help="analysis: profiled runs of each (15); verify-stages: runs (3)")
    parser.add_argument("--timer", choices=tuple(_TIMER), default="cpu", help="the profiler's clock")
    parser.add_argument("cli", nargs="*", help="plan: the command's arguments (after --)")
    arguments = parser.parse_args()
    global _timer_name
    _timer_name = arguments.timer
    if arguments.what == "analysis":
        profile_analysis(arguments.recipes, arguments.repeat or 15)
    elif arguments.what == "plan-stages":
        time_plan_stages(arguments.save)
    elif arguments.what == "verify-instructions":
        if not arguments.cli:
            parser.error("verify-instructions needs the file plan-stages --save wrote")
        sys.exit(count_verify_instructions(arguments.cli[0]))
    elif arguments.what == "verify-stages":
        if len(arguments.cli) != 1:
            parser.error("verify-stages needs the file plan-stages --save wrote")
        time_verify_stages(arguments.cli[0], arguments.repeat or 3)
    else:
        profile_plan(arguments.cli)


if __name__ == "__main__":
    main()
