"""Batch runs: in-process, on a process pool, and on a Dask cluster started by the test."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis.batch import BatchResult, iter_analyses, iter_map, resolve_jobs  # noqa: E402
from kitchen_planner.errors import KitchenPlannerError, RecipeError  # noqa: E402

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def square_or_fail(item: str) -> int:
    """Module-level, so worker processes can unpickle it."""
    number = int(item)
    if number == 3:
        raise RecipeError("three is not welcome", path=item, code="E199")
    if number == 5:
        raise ZeroDivisionError("a bug")
    return number * number


ITEMS = [str(number) for number in range(12)]
EXPECTED = [n * n if n not in (3, 5) else None for n in range(12)]


def _check(results: list[BatchResult]) -> None:
    assert [result.index for result in results] == list(range(12))
    assert [result.path for result in results] == ITEMS
    assert [result.value for result in results] == EXPECTED
    assert results[3].error == "[E199] 3: three is not welcome"
    assert results[5].error.startswith("[E399] 5: internal error: ZeroDivisionError")
    assert all(result.ok for index, result in enumerate(results) if index not in (3, 5))


def test_in_process_batch_yields_in_order_with_coded_errors():
    _check(list(iter_map(square_or_fail, ITEMS, jobs=1)))


def test_process_pool_batch_gives_the_same_results_in_order():
    _check(list(iter_map(square_or_fail, ITEMS, jobs=2, chunksize=2)))


def test_unordered_batch_gives_every_result_once():
    results = sorted(iter_map(square_or_fail, ITEMS, jobs=2, ordered=False, chunksize=3), key=lambda r: r.index)
    _check(results)


def test_batch_streams_with_a_bounded_window():
    consumed = []

    def items():
        for item in ITEMS:
            consumed.append(item)
            yield item

    stream = iter_map(square_or_fail, items(), jobs=2, chunksize=1, window=2)
    first = next(stream)
    assert first.index == 0
    # only the window (2 chunks of 1) plus the chunk that filled it were read before the first result
    assert len(consumed) <= 3
    stream.close()  # stopping early shuts the pool down without hanging


def test_jobs_resolution():
    assert resolve_jobs(3, 1000) == 3
    assert resolve_jobs(0, 5) == 1
    assert resolve_jobs(0, 10_000) >= 1
    with pytest.raises(KitchenPlannerError, match=r"\[E911\]"):
        resolve_jobs(-1)


def test_dask_batch_on_a_local_cluster():
    import distributed
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False, host="127.0.0.1",
                                  protocol="tcp://", dashboard_address=None) as cluster:
        results = list(iter_map(square_or_fail, ITEMS, scheduler=cluster.scheduler_address, chunksize=2, window=3))
        _check(results)
        unordered = sorted(iter_map(square_or_fail, ITEMS, scheduler=cluster.scheduler_address, ordered=False),
                           key=lambda r: r.index)
        _check(unordered)


def test_dask_unreachable_scheduler_is_a_coded_error(monkeypatch):
    import distributed  # noqa: F401  (declared dependency: fail, never skip)
    monkeypatch.setattr("kitchen_planner.analysis.batch.DASK_CONNECT_TIMEOUT_S", 1.0)
    with pytest.raises(KitchenPlannerError, match=r"\[E913\]"):
        list(iter_map(square_or_fail, ITEMS, scheduler="tcp://127.0.0.1:9"))


def test_iter_analyses_runs_the_pipeline_on_files(tmp_path):
    recipe = ("ホットケーキ\n\n[ingredients]\nホットケーキミックス 100g\n水 100cc\n\n[steps]\n"
              "1. HMと水をボールに入れ、泡立て器でよくかき混ぜる\n2. 3分焼き、ひっくり返します\n")
    paths = []
    for number in range(3):
        path = tmp_path / f"r{number}.txt"
        path.write_text(recipe, encoding="utf-8")
        paths.append(path)
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"")
    paths.append(bad)
    results = list(iter_analyses(paths, jobs=2))
    assert [result.path for result in results] == [str(path) for path in paths]
    assert all(result.ok for result in results[:3])
    assert results[0].analysis.tasks == results[2].analysis.tasks
    assert results[0].analysis.tasks, "the pancake steps give tasks"
    assert results[3].error is not None and results[3].error.startswith("[E")


def test_pool_results_are_the_in_process_values():
    """The workers send sentences in a compact form (batch._reduce_sentence): the parent gets the same values."""
    import dataclasses
    import pickle
    from multiprocessing.reduction import ForkingPickler

    from kitchen_planner.types import Morpheme, SentenceAnalysis

    paths = [EXAMPLES / "pancake.txt"] + sorted((EXAMPLES.parent / "tests/data/devset").glob("*.txt"))[:3]
    alone = [result.analysis for result in iter_analyses(paths, jobs=1)]
    pooled = [result.analysis for result in iter_analyses(paths, jobs=2)]
    for one, two in zip(alone, pooled, strict=True):
        assert dataclasses.replace(one, elapsed_s=0.0) == dataclasses.replace(two, elapsed_s=0.0)
        sentences = [sentence for step in two.steps for sentence in step.sentences]
        assert sentences and all(type(s) is SentenceAnalysis for s in sentences)
        assert all(type(m) is Morpheme for s in sentences for m in s.morphemes)
        compact, plain = bytes(ForkingPickler.dumps(one)), pickle.dumps(one)
        assert pickle.loads(compact) == one
        assert len(compact) < 0.9 * len(plain)  # the compact form is the one the pool's pickler uses


def _small_corpus(tmp_path, copies: int = 4):
    recipe = ("ホットケーキ\n\n[ingredients]\nホットケーキミックス 100g\n水 100cc\n\n[steps]\n"
              "1. HMと水をボールに入れ、泡立て器でよくかき混ぜる\n2. 3分焼き、ひっくり返します\n")
    gold_dir = tmp_path / "gold"
    gold_dir.mkdir()
    for number in range(copies):
        (tmp_path / f"cake{number}.txt").write_text(recipe, encoding="utf-8")
        (gold_dir / f"cake{number}.yaml").write_text(
            f"id: cake{number}\nrecipe: cake{number}.txt\nsteps:\n  - n: 1\n    tasks:\n"
            "      - [add, \"U:ボール|ボウル\", \"A:水\", \"F:HM|ホットケーキミックス\"]\n"
            "      - [mix, \"S:よく\", \"T:泡立て器\"]\n  - n: 2\n    tasks:\n      - [bake, \"S:3分\"]\n"
            "      - [flip]\n", encoding="utf-8")
    return tmp_path, gold_dir


def test_evaluation_is_the_same_on_one_process_a_pool_and_dask(tmp_path):
    import distributed
    from kitchen_planner.evaluation.scoring import evaluate_directory

    recipes, gold_dir = _small_corpus(tmp_path)
    serial = evaluate_directory(recipes, gold_dir, jobs=1)
    pooled = evaluate_directory(recipes, gold_dir, jobs=2)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=False, host="127.0.0.1",
                                  protocol="tcp://", dashboard_address=None) as cluster:
        on_dask = evaluate_directory(recipes, gold_dir, scheduler=cluster.scheduler_address)
    assert list(serial.recipes["recipe"]) == [f"cake{n}" for n in range(4)]
    for other in (pooled, on_dask):
        assert other.summary.equals(serial.summary)
        assert other.failures.equals(serial.failures)
        assert list(other.recipes["recipe"]) == list(serial.recipes["recipe"])


def interrupt_handler_name(item: str) -> str:
    """Runs in a worker: what Ctrl-C would do there."""
    import signal

    return "ignored" if signal.getsignal(signal.SIGINT) == signal.SIG_IGN else "raises"


def test_workers_leave_ctrl_c_to_the_parent():
    """Issue 13 item 12: no KeyboardInterrupt traceback from every worker; the parent stops them."""
    results = list(iter_map(interrupt_handler_name, ["a", "b", "c"], jobs=2, chunksize=1))
    assert [result.value for result in results] == ["ignored"] * 3


def frozen_and_collecting(item: str) -> tuple[bool, bool]:
    """Runs in a worker: (whether what it inherited is out of the collector's reach, whether it still collects)."""
    import gc

    return gc.get_freeze_count() > 0, gc.isenabled()


def test_workers_keep_what_they_inherit_out_of_the_collector_and_still_collect():
    """A forked worker's collector walking the inherited heap copies the parent's pages: it is frozen at start."""
    results = list(iter_map(frozen_and_collecting, ["a", "b", "c"], jobs=2, chunksize=1))
    assert [result.value for result in results] == [(True, True)] * 3


def test_a_consumer_that_stops_early_does_not_wait_for_the_chunk_in_progress():
    import time

    results = iter_map(time.sleep, [0.1, 30, 30, 30], jobs=2, chunksize=1)
    assert next(results).ok
    started = time.perf_counter()
    results.close()  # what Ctrl-C in the consumer does to the generator
    assert time.perf_counter() - started < 3.0  # not the 30 s of the chunks in progress


def test_ctrl_c_in_the_consumer_can_end_a_suspended_batch_before_leaving():
    """Ctrl-C can land in the consumer while the batch's generator is suspended, and the traceback keeps the
    generator alive: the command line's handler ends the running pool's workers itself, or the interpreter
    would join the pool's threads at exit (an "Exception ignored in threading" after the one E903 line)."""
    import time

    from kitchen_planner.analysis import batch

    results = iter_map(time.sleep, [0.1, 30, 30, 30], jobs=2, chunksize=1)
    assert next(results).ok  # suspended: the generator still holds its pool
    stopped_before = batch.stopped_pool_count()
    started = time.perf_counter()
    batch.stop_running_pools()
    assert time.perf_counter() - started < 3.0  # not the 30 s of the chunks in progress
    assert batch.stopped_pool_count() > stopped_before
    assert not batch._running_pools
    stopped_by_the_handler = batch.stopped_pool_count()
    results.close()  # the generator's own cleanup later finds nothing left to stop
    assert batch.stopped_pool_count() == stopped_by_the_handler


def test_analysing_from_the_command_line_imports_no_planning_code():
    """`kitchen-planner analyze` (this runner, one recipe) loads no other command's module, no Drake, numpy or
    pandas: the other commands are imported when named."""
    root = Path(__file__).resolve().parents[1]
    probe = ("import sys; from kitchen_planner.cli import main\n"
             "try:\n    main(['analyze', sys.argv[1]])\nexcept SystemExit:\n    pass\n"
             "print(sorted(m for m in sys.modules if m.startswith('kitchen_planner.cli.') or "
             "m.split('.')[0] in ('pydrake', 'numpy', 'pandas')))")
    completed = subprocess.run([sys.executable, "-c", probe, str(root / "examples" / "pancake.txt")],
                               capture_output=True, text=True, cwd=root, check=True)
    assert completed.stdout.strip().splitlines()[-1] == "[]"
