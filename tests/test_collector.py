"""The analysis runs with the cyclic collector paused and leaves it as it found it (analysis/collector.py)."""

import gc

import pytest

from kitchen_planner.analysis.collector import collector_paused
from pathlib import Path

from kitchen_planner.analysis.pipeline import analyze_file

PANCAKE = Path(__file__).resolve().parents[1] / "examples/pancake.txt"


def test_collector_is_off_inside_and_on_again_after():
    seen = []

    @collector_paused
    def work():
        seen.append(gc.isenabled())
        return 7

    assert gc.isenabled()
    assert work() == 7
    assert seen == [False]
    assert gc.isenabled()


def test_collector_is_on_again_after_an_error():
    @collector_paused
    def failing():
        raise ValueError("bad recipe")

    with pytest.raises(ValueError):
        failing()
    assert gc.isenabled()


def test_a_collector_switched_off_by_the_caller_stays_off():
    @collector_paused
    def work():
        return gc.isenabled()

    gc.disable()
    try:
        assert work() is False
        assert not gc.isenabled()
    finally:
        gc.enable()


def test_nested_pauses_switch_it_on_only_at_the_outermost():
    states = []

    @collector_paused
    def inner():
        states.append(gc.isenabled())

    @collector_paused
    def outer():
        inner()
        states.append(gc.isenabled())

    outer()
    assert states == [False, False]
    assert gc.isenabled()


def test_analysis_leaves_the_collector_on_and_its_cycles_are_collected():
    assert analyze_file(PANCAKE).steps
    assert gc.isenabled()

    class Node:
        pass

    @collector_paused
    def makes_a_cycle():
        node = Node()
        node.me = node  # garbage only the collector can free
        return id(node)

    gc.collect()
    before = sum(isinstance(o, Node) for o in gc.get_objects())
    for _ in range(50):
        makes_a_cycle()
    gc.collect()
    assert sum(isinstance(o, Node) for o in gc.get_objects()) == before
