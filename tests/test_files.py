"""Outputs as one set (kitchen_planner.files.OutputSet), unique batch names, and YAML/JSON read within limits."""

from __future__ import annotations

import os

import pytest

from kitchen_planner.errors import ExportError, GoldError
from kitchen_planner.files import (MAX_NESTING_DEPTH, MAX_NUMBER_DIGITS, MAX_YAML_NODES, OutputSet,
                                   check_json_nesting, check_yaml_limits, unique_names, write_text_atomically)


def _no_temporaries(directory) -> bool:
    return not [p for p in directory.iterdir() if p.name.startswith(".")]


def test_a_set_is_renamed_only_when_every_file_was_written(tmp_path):
    job, trajectory = tmp_path / "old.job", tmp_path / "plan.json"
    job.write_text("previous job\n")
    with OutputSet([job, trajectory]) as outputs:
        outputs.write_text(job, "new job\n")
        assert job.read_text() == "previous job\n"  # nothing replaced before the set is done
        outputs.write_text(trajectory, "{}\n")
    assert job.read_text() == "new job\n" and trajectory.read_text() == "{}\n"
    assert _no_temporaries(tmp_path)


def test_a_failure_inside_the_set_leaves_every_previous_file(tmp_path):
    job, trajectory = tmp_path / "old.job", tmp_path / "plan.json"
    job.write_text("previous job\n")
    with pytest.raises(RuntimeError):
        with OutputSet([job, trajectory]) as outputs:
            outputs.write_text(job, "new job\n")
            raise RuntimeError("the second writer failed")
    assert job.read_text() == "previous job\n" and not trajectory.exists()
    assert _no_temporaries(tmp_path)


def test_ctrl_c_inside_the_set_leaves_every_previous_file(tmp_path):
    job = tmp_path / "old.job"
    job.write_text("previous job\n")
    with pytest.raises(KeyboardInterrupt):
        with OutputSet([job]) as outputs:
            outputs.write_text(job, "new job\n")
            raise KeyboardInterrupt
    assert job.read_text() == "previous job\n" and _no_temporaries(tmp_path)


def test_issue_13_item_9_a_missing_directory_is_refused_before_any_work(tmp_path):
    """plan small.txt -o old.job --json nodir/x.json: E714 at once, old.job untouched."""
    job = tmp_path / "old.job"
    job.write_text("previous job\n")
    with pytest.raises(ExportError) as raised:
        OutputSet([job, tmp_path / "nodir" / "x.json"])
    assert raised.value.code == "E714" and "nodir" in str(raised.value)
    assert job.read_text() == "previous job\n"


def test_writers_that_take_a_path_write_to_the_temporary(tmp_path):
    """The exporters write a path (write_text_atomically); the set hands them its temporary."""
    job = tmp_path / "pancake.job"
    with OutputSet([job]) as outputs:
        temporary = outputs.temporary(job)
        assert temporary.parent == tmp_path and temporary.name.endswith(".job") and temporary != job
        write_text_atomically(temporary, "process=0\n")
        assert not job.exists()
    assert job.read_text() == "process=0\n"
    assert oct(job.stat().st_mode & 0o777) != oct(0o600)  # not mkstemp's private mode


def test_an_existing_files_mode_is_kept(tmp_path):
    job = tmp_path / "old.job"
    job.write_text("x")
    job.chmod(0o640)
    with OutputSet([job]) as outputs:
        outputs.write_text(job, "y")
    assert job.stat().st_mode & 0o777 == 0o640


@pytest.mark.parametrize("make_bad, code", [
    (lambda d: d / "missing" / "x.txt", "E714"),
    (lambda d: (d / "sub").mkdir() or d / "sub", "E714"),
])
def test_bad_output_paths_are_coded(tmp_path, make_bad, code):
    with pytest.raises(ExportError) as raised:
        OutputSet([make_bad(tmp_path)])
    assert raised.value.code == code


def test_the_same_file_twice_is_refused(tmp_path):
    with pytest.raises(ExportError) as raised:
        OutputSet([tmp_path / "a.json", tmp_path / "." / "a.json"])
    assert raised.value.code == "E715"


def test_a_read_only_directory_is_refused(tmp_path, monkeypatch):
    import stat

    import kitchen_planner.files as files

    locked = tmp_path / "locked"
    locked.mkdir()
    locked.chmod(0o500)
    if os.geteuid() == 0:  # root may write anywhere: answer as the directory's mode bits do for its owner
        monkeypatch.setattr(files.os, "access",
                            lambda path, mode: not (mode & os.W_OK) or bool(os.stat(path).st_mode & stat.S_IWUSR))
    try:
        with pytest.raises(ExportError) as raised:
            OutputSet([locked / "a.json"])
        assert raised.value.code == "E714"
    finally:
        locked.chmod(0o700)


def test_a_failed_rename_puts_the_previous_files_back(tmp_path, monkeypatch):
    first, second = tmp_path / "a.job", tmp_path / "b.json"
    first.write_text("old a")
    outputs = OutputSet([first, second])
    outputs.write_text(first, "new a")
    outputs.write_text(second, "new b")
    real_replace = os.replace
    calls = []

    def failing_replace(source, target):
        calls.append(target)
        if len(calls) == 2:
            raise OSError(28, "No space left on device")
        return real_replace(source, target)

    monkeypatch.setattr(os, "replace", failing_replace)
    with pytest.raises(ExportError) as raised:
        outputs.commit()
    monkeypatch.undo()
    assert raised.value.code == "E716"
    assert first.read_text() == "old a" and not second.exists()
    assert _no_temporaries(tmp_path)


def test_only_checked_paths_can_be_written(tmp_path):
    outputs = OutputSet([tmp_path / "a.json"])
    with pytest.raises(ExportError):
        outputs.temporary(tmp_path / "b.json")
    outputs.discard()


@pytest.mark.parametrize("stems, names", [
    (["pancake", "soup"], ["pancake.json", "soup.json"]),
    (["pancake", "pancake"], ["pancake.json", "pancake-2.json"]),
    (["pancake", "pancake", "pancake-2"], ["pancake.json", "pancake-2.json", "pancake-2-2.json"]),
    (["Pancake", "pancake"], ["Pancake.json", "pancake-2.json"]),  # one file on a case-insensitive disk
])
def test_batch_names_never_collide(stems, names):
    assert unique_names(stems, ".json") == names


def _alias_bomb(levels: int) -> str:
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x]"]
    for level in range(1, levels):
        lines.append(f"a{level}: &a{level} [" + ", ".join([f"*a{level - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("text, fragment", [
    ("[" * (MAX_NESTING_DEPTH + 1) + "]" * (MAX_NESTING_DEPTH + 1), "nested"),
    ("a: " + "{b: " * 1000 + "1" + "}" * 1000, "nested"),
    (_alias_bomb(9), "aliases"),
    ("n: " + "7" * (MAX_NUMBER_DIGITS + 1), "digits"),
    ("n: " + "7" * 5000, "digits"),
])
def test_yaml_over_a_limit_is_refused_before_loading(text, fragment):
    with pytest.raises(GoldError) as raised:
        check_yaml_limits(text, "x.yaml", GoldError, "E409")
    assert raised.value.code == "E409" and fragment in str(raised.value)


@pytest.mark.parametrize("text", [
    "[" * MAX_NESTING_DEPTH + "]" * MAX_NESTING_DEPTH,
    _alias_bomb(4),  # 9**4 = 6,561 values
    "n: " + "7" * MAX_NUMBER_DIGITS,
    "text: '" + "7" * 5000 + "'",  # a quoted string is not a number
    "a: [unclosed",  # syntax errors are the loader's to report
])
def test_yaml_within_the_limits_passes(text):
    check_yaml_limits(text, "x.yaml", GoldError, "E409")
    assert MAX_YAML_NODES > 9 ** 4


def test_json_nesting_counts_brackets_outside_strings():
    check_json_nesting('{"a": "' + "[" * 500 + '"}', "x.json", GoldError, "E112")
    with pytest.raises(GoldError) as raised:
        check_json_nesting('{"a":\n' + "[" * 1000 + "]" * 1000 + "}", "x.json", GoldError, "E112")
    assert raised.value.line == 2


def test_a_ctrl_c_taken_by_another_thread_is_held_until_the_block_is_done():
    """SIGINT sent to the process while a block is deferred, taken by whichever thread: the block finishes, and
    KeyboardInterrupt comes right after it (a pool's manager thread once let it through mid-block)."""
    import os
    import signal
    import threading
    import time

    from kitchen_planner.files import interrupts_deferred

    steps = []
    go = threading.Event()

    def send_when_told():  # a thread that exists before the block, as a pool's manager thread does
        go.wait(10.0)
        os.kill(os.getpid(), signal.SIGINT)

    # Python's own Ctrl-C handler, as in a terminal (a process started in the background has SIGINT ignored)
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        sender = threading.Thread(target=send_when_told)
        sender.start()
        with pytest.raises(KeyboardInterrupt):
            with interrupts_deferred():
                go.set()
                sender.join()
                for _ in range(50):  # give the interpreter many chances to run a pending handler mid-block
                    time.sleep(0.001)
                steps.append("block finished")
        assert steps == ["block finished"]
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, before)


def test_without_a_ctrl_c_the_deferred_block_leaves_the_handler_as_it_was():
    import signal

    from kitchen_planner.files import interrupts_deferred

    before = signal.getsignal(signal.SIGINT)  # Python's handler in a terminal, SIG_IGN when started in the background
    with interrupts_deferred():
        pass
    assert signal.getsignal(signal.SIGINT) is before
    for handler in (signal.default_int_handler, signal.SIG_IGN):
        signal.signal(signal.SIGINT, handler)
        try:
            with interrupts_deferred():
                pass
            assert signal.getsignal(signal.SIGINT) is handler
        finally:
            signal.signal(signal.SIGINT, before)
