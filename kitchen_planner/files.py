"""Writing output files whole or not at all, and reading YAML/JSON within limits.

:func:`write_text_atomically` writes one file (temporary in the target's directory, fsync, rename);
:class:`OutputSet` writes a command's outputs as one set (checked before work, renamed only when all
were written).  :func:`check_yaml_limits` and :func:`check_json_nesting` refuse nesting, alias
expansion and numbers that would take unbounded work before a loader touches them.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import tempfile
import threading
from pathlib import Path
from typing import Iterable

from kitchen_planner.errors import ExportError, KitchenPlannerError, printable


def write_text_atomically(path: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
    """Write ``text`` to ``path`` through a temporary file in the same directory, fsync, os.replace."""
    target = Path(path)
    data = text.encode(encoding)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise ExportError(f"the directory {str(directory)!r} does not exist", path=str(target), code="E714")
    if target.is_dir():
        raise ExportError("is a directory", path=str(target), code="E714")
    try:
        mode = target.stat().st_mode & 0o777
    except OSError:
        mode = 0o644
    temporary = None
    try:
        handle, temporary = tempfile.mkstemp(prefix=f".{target.name}.", suffix=".tmp", dir=directory)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, target)
        temporary = None
    except OSError as error:
        raise ExportError(f"could not write: {error.strerror or error}", path=str(target), code="E714") from None
    finally:
        if temporary is not None:
            try:
                os.unlink(temporary)
            except OSError:
                pass
    try:  # make the rename itself durable; not every platform can open a directory
        directory_handle = os.open(directory, os.O_RDONLY)
    except OSError:
        return target
    try:
        os.fsync(directory_handle)
    except OSError:
        pass
    finally:
        os.close(directory_handle)
    return target


# ---------------------------------------------------------------------------
# Outputs as one set


def check_output_path(path: str | os.PathLike) -> Path:
    """Refuse (E714) an output path whose directory is missing or not writable, or that is a directory."""
    target = Path(path)
    directory = target.parent if str(target.parent) else Path(".")
    if not directory.is_dir():
        raise ExportError(f"the directory {printable(directory)!r} does not exist", path=str(target), code="E714")
    if target.is_dir():
        raise ExportError("is a directory", path=str(target), code="E714")
    if not os.access(directory, os.W_OK | os.X_OK):
        raise ExportError(f"the directory {printable(directory)!r} is not writable", path=str(target), code="E714")
    return target


class OutputSet:
    """A command's output files, written as one set: all of them or none.

    The paths are checked when the set is made, before any work (E714: missing or read-only
    directory, a directory in the way; E715: the same file named twice).  Writers write to
    :meth:`temporary` paths; :meth:`commit` renames every temporary onto its target only when
    all were written, and restores the previous files if a rename fails.  Leaving the ``with``
    block by an exception (a failed write, a coded error, Ctrl-C) deletes the temporaries, so
    every previous file stays as it was.

        with OutputSet([job, json_path]) as outputs:
            write_job_file(plan, outputs.temporary(job))
            write_trajectory_json(plan, outputs.temporary(json_path))
        # committed here
    """

    def __init__(self, targets: Iterable[str | os.PathLike] = ()):
        self._targets: dict[Path, Path | None] = {}  # target -> its temporary, once made
        self._seen: dict[str, Path] = {}
        for target in targets:
            self.add(target)

    def add(self, target: str | os.PathLike) -> Path:
        """Check one more output path (E714, E715); return it as a Path."""
        path = check_output_path(target)
        key = os.path.normcase(os.path.abspath(path))
        if key in self._seen:
            raise ExportError(f"is named twice as an output (also as {printable(self._seen[key])!r})",
                              path=str(path), code="E715")
        self._seen[key] = path
        self._targets[path] = None
        return path

    @property
    def targets(self) -> tuple[Path, ...]:
        return tuple(self._targets)

    def temporary(self, target: str | os.PathLike) -> Path:
        """A new empty temporary file beside ``target`` (which must be in the set) for a writer to fill."""
        path = self._checked(target)
        if self._targets[path] is None:
            handle = self._reserve(path)
            os.close(handle)
        return self._targets[path]

    def _checked(self, target: str | os.PathLike) -> Path:
        path = Path(target)
        if path not in self._targets:
            raise ExportError("is not one of this command's checked outputs", path=str(path), code="E715")
        return path

    def _reserve(self, path: Path) -> int:
        """Create ``path``'s temporary; its open descriptor."""
        directory = path.parent if str(path.parent) else Path(".")
        with interrupts_deferred():  # a Ctrl-C here must not leave an untracked temporary behind
            try:
                handle, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=f".tmp{path.suffix}", dir=directory)
            except OSError as error:
                raise ExportError(f"could not write: {error.strerror or error}", path=str(path),
                                  code="E714") from None
            self._targets[path] = Path(name)
        return handle

    def write_text(self, target: str | os.PathLike, text: str, *, encoding: str = "utf-8") -> Path:
        """Write ``text`` to ``target``'s temporary (renamed at :meth:`commit`)."""
        return self.write_bytes(target, text.encode(encoding, errors="strict"))

    def write_bytes(self, target: str | os.PathLike, data: bytes) -> Path:
        path = self._checked(target)
        try:
            if self._targets[path] is None:  # written through the new descriptor: no truncate-and-rewrite,
                handle = self._reserve(path)  # which ext4 makes slow to delete (auto_da_alloc)
                with os.fdopen(handle, "wb") as stream:  # made durable at commit
                    stream.write(data)
            else:
                with open(self._targets[path], "wb") as stream:
                    stream.write(data)
        except OSError as error:
            raise ExportError(f"could not write: {error.strerror or error}", path=str(target), code="E714") from None
        return self._targets[path]

    def commit(self) -> tuple[Path, ...]:
        """Rename every written temporary onto its target; on a failed rename put the old files back (E716)."""
        with interrupts_deferred():  # the renames are done together or not at all, Ctrl-C or not
            return self._commit()

    def _commit(self) -> tuple[Path, ...]:
        pending = [(target, temporary) for target, temporary in self._targets.items() if temporary is not None]
        backups: list[tuple[Path, Path | None]] = []  # (target, backup of its previous file or None)
        try:
            _make_durable([temporary for _, temporary in pending])
            for target, temporary in pending:
                _keep_mode(target, temporary)
                backups.append((target, _backup(target)))
            for done, (target, temporary) in enumerate(pending):
                try:
                    os.replace(temporary, target)
                except OSError as error:
                    _restore(backups[:done])
                    raise ExportError(f"could not replace the file: {error.strerror or error}; no output was "
                                      "changed", path=str(target), code="E716") from None
        finally:
            for _, backup in backups:
                _unlink(backup)
            self.discard()  # renamed temporaries are gone; the rest are deleted
        for directory in {(t.parent if str(t.parent) else Path(".")) for t, _ in pending}:
            _fsync_directory(directory)
        return tuple(target for target, _ in pending)

    def discard(self) -> None:
        """Delete every temporary not yet renamed (the targets are untouched)."""
        for target, temporary in self._targets.items():
            if temporary is not None:
                _unlink(temporary)
                self._targets[target] = None

    def __enter__(self) -> "OutputSet":
        return self

    def __exit__(self, kind, value, traceback) -> None:
        if kind is None:
            self.commit()
        else:
            self.discard()


#: Above this many files a commit flushes the file system once instead of each file (4 ms an fsync on ext4).
FSYNC_EACH_UP_TO = 16


def _make_durable(paths: list[Path]) -> None:
    """Data on disk before the renames, so a crash never leaves a renamed but empty file."""
    if len(paths) > FSYNC_EACH_UP_TO and hasattr(os, "sync"):
        os.sync()
        return
    for path in paths:
        _fsync_path(path)


@contextlib.contextmanager
def interrupts_deferred():
    """Hold Ctrl-C (SIGINT) until the block is done; it is delivered right after.  Main thread only.

    A Python-level handler records the signal instead of blocking it with a thread mask: a signal sent to the
    process may be taken by any thread (a process pool's manager thread among them), and Python then runs its
    handler in the main thread wherever that is, mask or not.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    received: list[int] = []
    previous = signal.signal(signal.SIGINT, lambda signum, frame: received.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
        if received:
            if callable(previous):
                previous(signal.SIGINT, None)  # the default handler raises KeyboardInterrupt
            elif previous == signal.SIG_DFL:
                raise KeyboardInterrupt


def _keep_mode(target: Path, temporary: Path) -> None:
    try:
        mode = target.stat().st_mode & 0o777
    except OSError:
        umask = os.umask(0)
        os.umask(umask)
        mode = 0o666 & ~umask
    try:
        os.chmod(temporary, mode)
    except OSError:
        pass


def _backup(target: Path) -> Path | None:
    """A hard link to the previous file (same directory), to put back if a later rename fails."""
    if not target.exists():
        return None
    directory = target.parent if str(target.parent) else Path(".")
    name = Path(tempfile.mktemp(prefix=f".{target.name}.", suffix=".bak", dir=directory))
    try:
        os.link(target, name)
    except OSError:
        return None
    return name


def _restore(backups: list[tuple[Path, Path | None]]) -> None:
    for target, backup in backups:
        try:
            if backup is None:
                os.unlink(target)
            else:
                os.replace(backup, target)
        except OSError:
            pass


def _unlink(path: Path | None) -> None:
    if path is None:
        return
    try:
        os.unlink(path)
    except OSError:
        pass


def _fsync_path(path: Path) -> None:
    """fsync a file or a directory (a directory makes a rename in it durable); quietly where a platform cannot."""
    try:
        handle = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(handle)
    except OSError:
        pass
    finally:
        os.close(handle)


_fsync_directory = _fsync_path


def unique_names(stems: Iterable[str], suffix: str) -> list[str]:
    """One file name per stem, never two alike: ``pancake.json``, ``pancake-2.json``, ... in input order."""
    taken: set[str] = set()
    names = []
    for stem in stems:
        name = f"{stem}{suffix}"
        number = 2
        while name.casefold() in taken:  # case-insensitive file systems would merge Pancake and pancake
            name = f"{stem}-{number}{suffix}"
            number += 1
        taken.add(name.casefold())
        names.append(name)
    return names


# ---------------------------------------------------------------------------
# YAML read within limits (gold files, layouts)

#: Deepest nesting of mappings and sequences accepted in a YAML or JSON file.
MAX_NESTING_DEPTH = 64
#: Most nodes a YAML document may have once its aliases are expanded.
MAX_YAML_NODES = 100_000
#: Most digits a number may have (Python refuses to convert more than 4,300; no recipe needs 41).
MAX_NUMBER_DIGITS = 40

_LONG_NUMBER = re.compile(rf"[-+]?(?:0[xob])?[0-9_]{{{MAX_NUMBER_DIGITS + 1},}}(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?")


def check_yaml_limits(text: str, source: str, error_type: type[KitchenPlannerError], code: str) -> None:
    """Refuse YAML that would take unbounded work to load, before any of it is built.

    Reads the event stream (PyYAML's parser is not recursive) and refuses, as ``error_type(code)``,
    nesting deeper than :data:`MAX_NESTING_DEPTH`, more than :data:`MAX_YAML_NODES` nodes after
    alias expansion (a "billion laughs" document), and plain numbers of more than
    :data:`MAX_NUMBER_DIGITS` digits.  Syntax errors are left to the caller's loader.
    """
    import yaml

    sizes: dict[str, tuple[int, int]] = {}  # anchor -> (expanded nodes, depth below it)
    open_nodes: list[list] = []  # [anchor, nodes so far, deepest below]
    total = 0

    def refuse(message: str, event) -> None:
        line = event.start_mark.line + 1 if getattr(event, "start_mark", None) else None
        raise error_type(message, path=source, line=line, code=code)

    def finish(anchor, nodes: int, below: int) -> None:
        if anchor:
            sizes[anchor] = (nodes, below)
        if open_nodes:
            open_nodes[-1][1] += nodes
            open_nodes[-1][2] = max(open_nodes[-1][2], below + 1)

    try:
        for event in yaml.parse(text, Loader=yaml.SafeLoader):
            if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
                open_nodes.append([event.anchor, 1, 0])
                total += 1
                if len(open_nodes) > MAX_NESTING_DEPTH:
                    refuse(f"nested more than {MAX_NESTING_DEPTH} levels deep", event)
            elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
                anchor, nodes, below = open_nodes.pop()
                finish(anchor, nodes, below)
            elif isinstance(event, yaml.ScalarEvent):
                total += 1
                if event.implicit[0] and len(event.value) > MAX_NUMBER_DIGITS and _LONG_NUMBER.fullmatch(event.value):
                    refuse(f"a number of {len(event.value)} characters; numbers have at most "
                           f"{MAX_NUMBER_DIGITS} digits", event)
                finish(event.anchor, 1, 0)
            elif isinstance(event, yaml.AliasEvent):
                nodes, below = sizes.get(event.anchor, (1, 0))
                total += nodes
                if len(open_nodes) + below > MAX_NESTING_DEPTH:
                    refuse(f"alias *{event.anchor} nests the document more than {MAX_NESTING_DEPTH} levels deep",
                           event)
                finish(None, nodes, below)
            if total > MAX_YAML_NODES:
                refuse(f"more than {MAX_YAML_NODES:,} values once its aliases are expanded", event)
    except yaml.YAMLError:
        return  # the loader reports the syntax error with its own code


def check_json_nesting(text: str, source: str, error_type: type[KitchenPlannerError], code: str,
                       line_offset: int = 0) -> None:
    """Refuse JSON nested deeper than :data:`MAX_NESTING_DEPTH` before :func:`json.loads` recurses into it."""
    depth = 0
    for match in _JSON_TOKEN.finditer(text):
        token = match.group(0)
        if token[0] == '"':
            continue
        if token in "[{":
            depth += 1
            if depth > MAX_NESTING_DEPTH:
                line = text.count("\n", 0, match.start()) + 1 + max(0, line_offset - 1)
                raise error_type(f"the JSON is nested more than {MAX_NESTING_DEPTH} levels deep",
                                 path=source, line=line, code=code)
        else:
            depth = max(0, depth - 1)


_JSON_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*"?|[\[\]{}]')
