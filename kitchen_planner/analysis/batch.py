"""Running one function over many recipes: in-process, on every core, or on a Dask cluster.

Results stream: at most ``window`` items are in flight (submitted but not yet yielded),
so memory stays flat however large the corpus.  Work is sent in small chunks to keep
the per-item overhead of inter-process messages low.  Workers ignore Ctrl-C: the parent
gets it, ends the workers at once (no wait for a chunk in progress) and lets it propagate.

    for result in iter_analyses(paths, jobs=4):
        if result.error: ...            # the coded message of a bad recipe
        else: use(result.analysis)
"""

from __future__ import annotations

import functools
import os
import signal
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Sequence

from kitchen_planner.errors import AnalysisError, KitchenPlannerError


@dataclass(frozen=True)
class BatchResult:
    """One item's outcome: ``value`` (e.g. a RecipeAnalysis) or ``error`` (a coded message)."""

    index: int  # position in the input
    path: str
    value: Any = None
    error: str | None = None

    @property
    def analysis(self):
        """The value, under the name ``iter_analyses`` callers expect."""
        return self.value

    @property
    def ok(self) -> bool:
        return self.error is None


def default_jobs() -> int:
    """The number of usable cores."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not Linux
        return max(1, os.cpu_count() or 1)


#: How long to wait for a Dask scheduler to answer, s.
DASK_CONNECT_TIMEOUT_S = 10.0

#: Below this many items, ``jobs=0`` (automatic) stays in one process: starting workers costs more.
SMALL_BATCH = 32


def resolve_jobs(jobs: int, item_count: int | None = None) -> int:
    """``jobs`` as given, or for 0 (automatic) every core, or 1 for a small batch."""
    if jobs < 0:
        raise AnalysisError(f"--jobs must be 0 (automatic) or more, not {jobs}", code="E911")
    if jobs > 0:
        return jobs
    if item_count is not None and item_count < SMALL_BATCH:
        return 1
    return default_jobs()


def _run_one(function: Callable[[Any], Any], index: int, item: Any) -> BatchResult:
    path = str(item[0] if isinstance(item, tuple) else item)
    try:
        return BatchResult(index, path, function(item))
    except KitchenPlannerError as error:
        return BatchResult(index, path, error=str(error))
    except Exception as error:  # a bug must not stop a 10,000-recipe batch; it is reported per item
        return BatchResult(index, path, error=str(AnalysisError(
            f"internal error: {type(error).__name__}: {error}", path=path, code="E399")))


def _run_chunk(function: Callable[[Any], Any], chunk: Sequence[tuple[int, Any]]) -> list[BatchResult]:
    _register_compact_sentences()
    return [_run_one(function, index, item) for index, item in chunk]


def _chunks(items: Iterable[Any], size: int) -> Iterator[list[tuple[int, Any]]]:
    chunk: list[tuple[int, Any]] = []
    for index, item in enumerate(items):
        chunk.append((index, item))
        if len(chunk) == size:
            yield chunk
            chunk = []
    if chunk:
        yield chunk


def iter_map(function: Callable[[Any], Any], items: Iterable[Any], *, jobs: int = 1,
             scheduler: str | None = None, ordered: bool = True, chunksize: int = 4,
             window: int | None = None) -> Iterator[BatchResult]:
    """Apply a picklable module-level ``function`` to each item, streaming :class:`BatchResult` values.

    ``jobs`` > 1 uses a process pool (0: automatic, see :func:`resolve_jobs`); ``scheduler`` (a ``dask.distributed`` address)
    sends the chunks to a Dask cluster instead.  ``ordered`` yields in input order,
    else as completed.  ``window`` bounds the chunks in flight (default 4 per worker).
    Items are paths or tuples whose first element names the item in messages.
    """
    if jobs == 0:
        count = len(items) if hasattr(items, "__len__") else None
        jobs = resolve_jobs(0, count)
    elif jobs < 0:
        raise AnalysisError(f"--jobs must be 0 (automatic) or more, not {jobs}", code="E911")
    if scheduler is not None:
        yield from _iter_dask(function, items, scheduler, ordered, chunksize, window)
        return
    if jobs == 1:
        for index, item in enumerate(items):
            yield _run_one(function, index, item)
        return
    yield from _iter_processes(function, items, jobs, ordered, chunksize, window or 4 * jobs)


def _ignore_interrupts() -> None:
    """Ctrl-C is the parent's to handle (no traceback from every worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _start_worker() -> None:
    """Worker initialiser: Ctrl-C ignored, and what the worker inherited from the parent (the vocabulary, the
    word caches, the modules) moved out of the cyclic collector's reach (``gc.freeze``).  A forked worker
    shares those pages with the parent until it writes to them; the collector's passes would walk every
    inherited object, writing to each one's header, and so copy the parent's heap page by page and pay for it
    in every worker.  The worker's own values are collected as before."""
    import gc

    _ignore_interrupts()
    gc.freeze()


_abandoned_pools = 0
#: Pools whose batch is running: Ctrl-C can land in the consumer while the batch's generator is suspended,
#: and the generator's cleanup would then wait until its frame is freed (at interpreter exit, joining threads).
_running_pools: set = set()


def stopped_pool_count() -> int:
    """How many pools this process has ended mid-work (see :func:`workers_were_stopped`)."""
    return _abandoned_pools


def workers_were_stopped() -> bool:
    """Whether a pool's workers were ended mid-work in this process.

    A worker ended while sending a result leaves the pool's result thread waiting for the rest of
    that message, and the interpreter joins that thread at exit: after Ctrl-C the command line leaves
    with ``os._exit`` when this is true (its files are already discarded).
    """
    return _abandoned_pools > 0


def stop_running_pools() -> None:
    """End the workers of every batch still running in this process (the command line's Ctrl-C handler
    calls this before deciding how to leave)."""
    for pool in list(_running_pools):
        _running_pools.discard(pool)
        _stop_workers(pool)


def _stop_workers(pool) -> None:
    """End the workers at once (Ctrl-C, or a consumer that stopped early): no wait for a chunk in progress."""
    global _abandoned_pools
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        try:
            if process.is_alive():
                _abandoned_pools += 1
            process.terminate()
        except (OSError, AttributeError, ValueError):
            pass
    pool.shutdown(wait=False, cancel_futures=True)
    for process in list((getattr(pool, "_processes", None) or {}).values()):
        process.join(timeout=1.0)


def _iter_processes(function, items, jobs, ordered, chunksize, window) -> Iterator[BatchResult]:
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait

    _register_compact_sentences()
    task = functools.partial(_run_chunk, function)
    pool = ProcessPoolExecutor(max_workers=jobs, initializer=_start_worker)
    _running_pools.add(pool)
    finished = False
    try:
        chunks = _chunks(items, chunksize)
        if ordered:
            in_flight: deque = deque()
            for chunk in chunks:
                in_flight.append(pool.submit(task, chunk))
                if len(in_flight) >= window:
                    yield from in_flight.popleft().result()
            while in_flight:
                yield from in_flight.popleft().result()
        else:
            pending: set = set()
            for chunk in chunks:
                pending.add(pool.submit(task, chunk))
                if len(pending) >= window:
                    done, pending = wait(pending, return_when=FIRST_COMPLETED)
                    for future in done:
                        yield from future.result()
            for future in _completed(pending):
                yield from future.result()
        finished = True
    finally:  # Ctrl-C, an error or a consumer that stops early: stop the workers now
        if pool in _running_pools:
            _running_pools.discard(pool)
            if finished:
                pool.shutdown(wait=True)
            else:
                _stop_workers(pool)


def _completed(futures):
    from concurrent.futures import as_completed

    return as_completed(futures)


def _iter_dask(function, items, scheduler, ordered, chunksize, window) -> Iterator[BatchResult]:
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise AnalysisError("--scheduler needs dask.distributed: pip install 'kitchen_planner[dask]'",
                            code="E912") from None
    try:
        client = Client(scheduler, timeout=f"{DASK_CONNECT_TIMEOUT_S}s", set_as_default=False)
    except Exception as error:  # unreachable or refused address
        raise AnalysisError(f"cannot connect to the Dask scheduler {scheduler}: {error}", code="E913") from None
    try:
        workers = max(1, sum(client.nthreads().values()))
        window = window or 4 * workers
        task = functools.partial(_run_chunk, function)
        chunks = _chunks(items, chunksize)
        if ordered:
            in_flight: deque = deque()
            for chunk in chunks:
                in_flight.append(client.submit(task, chunk, pure=False))
                if len(in_flight) >= window:
                    yield from in_flight.popleft().result()
            while in_flight:
                yield from in_flight.popleft().result()
        else:
            queue = None  # made with the first future
            count = 0
            for chunk in chunks:
                future = client.submit(task, chunk, pure=False)
                if queue is None:
                    queue = as_completed([future], loop=client.loop)
                else:
                    queue.add(future)
                count += 1
                if count >= window:
                    yield from next(queue).result()
                    count -= 1
            for future in queue or ():
                yield from future.result()
    finally:
        client.close()


# --------------------------------------------------------------------------
# Results sent back by the workers
#
# A worker's results are pickled to the parent, which unpickles them while both cores analyse: most of an
# analysis's objects are its morphemes (about 250 a recipe), each pickled as a dict of eleven fields.  A
# sentence is sent instead as its fields with its morphemes' values in one flat tuple, rebuilt with the fast
# builder: the same values (equal, same types), a quarter smaller, unpickled in about half the time.
# Registered with multiprocessing's pickler only (the process pool's), so nothing else changes.


def _sentence_from(text, morpheme_values, matches, tasks, excluded, flat, note):
    from kitchen_planner.analysis.fastvalues import sentence_builders

    morpheme, sentence = sentence_builders()
    width = _MORPHEME_WIDTH
    morphemes = tuple(morpheme(*morpheme_values[at:at + width]) for at in range(0, len(morpheme_values), width))
    return sentence(text, morphemes, matches, tasks, excluded, flat, note)


def _reduce_sentence(sentence):
    values = tuple(value for morpheme in sentence.morphemes for value in morpheme.__dict__.values())
    return _sentence_from, (sentence.text, values, sentence.matches, sentence.tasks, sentence.excluded,
                            sentence.flat, sentence.note)


_registered = False


def _register_compact_sentences() -> None:
    """Called where a pool starts and in the workers (with any start method): multiprocessing is imported only
    by a batch that uses it."""
    global _registered
    if _registered:
        return
    _registered = True
    import dataclasses
    from multiprocessing.reduction import ForkingPickler

    from kitchen_planner.types import Morpheme, SentenceAnalysis

    if [f.name for f in dataclasses.fields(SentenceAnalysis)] != list(_SENTENCE_FIELDS) or \
            len(dataclasses.fields(Morpheme)) != _MORPHEME_WIDTH:
        return  # the types changed: keep the default pickling rather than send something else
    ForkingPickler.register(SentenceAnalysis, _reduce_sentence)


_SENTENCE_FIELDS = ("text", "morphemes", "matches", "tasks", "excluded", "flat", "note")
_MORPHEME_WIDTH = 11


# --------------------------------------------------------------------------
# Recipe analysis over many files


@functools.lru_cache(maxsize=1)
def worker_vocabulary():
    """The default vocabulary, loaded once per process."""
    from kitchen_planner.analysis.pipeline import load_default_vocabulary

    return load_default_vocabulary()


def analyze_path(path: str | Path):
    """Analyse one recipe file with the default vocabulary (runs in a worker)."""
    from kitchen_planner.analysis.pipeline import analyze_file

    return analyze_file(Path(path), vocabulary=worker_vocabulary())


def iter_analyses(paths: Iterable[str | Path], *, jobs: int = 1, scheduler: str | None = None,
                  ordered: bool = True) -> Iterator[BatchResult]:
    """Analyse recipe files, yielding a :class:`BatchResult` (``.path``, ``.analysis``, ``.error``) each.

    ``jobs=0`` picks every core (one process when ``paths`` is a short sequence).
    Raises :class:`~kitchen_planner.errors.VocabularyError` at once if the vocabulary is broken.
    """
    worker_vocabulary()  # a broken vocabulary is one error (E2xx) here, not one per recipe; workers inherit it
    if jobs == 0 and hasattr(paths, "__len__"):
        jobs = resolve_jobs(0, len(paths))
    return iter_map(analyze_path, (str(path) for path in paths), jobs=jobs, scheduler=scheduler, ordered=ordered)
