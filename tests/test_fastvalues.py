"""analysis/fastvalues.py: the fast builders make the same values as the dataclasses' own __init__."""

from __future__ import annotations

import dataclasses
import pickle
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from kitchen_planner.analysis.fastvalues import builder  # noqa: E402
from kitchen_planner.types import (Code, CodeMatch, CodeType, Item, ItemKind, Morpheme, Role,  # noqa: E402
                                   SentenceCodes)


def _same(made, expected) -> None:
    assert type(made) is type(expected)
    assert made == expected and hash(made) == hash(expected) and repr(made) == repr(expected)
    assert vars(made) == vars(expected) and list(vars(made)) == list(vars(expected))  # same fields, same order
    assert pickle.loads(pickle.dumps(made)) == expected
    with pytest.raises(dataclasses.FrozenInstanceError):
        made.start = 3  # still frozen


def test_positional_arguments_give_the_dataclass_value():
    fields = ("塩", "塩", "塩", "名詞", "普通名詞", "一般", "", "", "シオ", 4, 5)
    _same(builder(Morpheme)(*fields), Morpheme(*fields))


def test_defaults_and_keywords_give_the_dataclass_value():
    code = Code(CodeType.A, 3, "塩", "しお", start=2)
    _same(builder(Code)(CodeType.A, 3, "塩", "しお", start=2), code)
    _same(builder(Code)(type=CodeType.V, id=1, word="焼く", surface="焼き", role=Role.OPERATION),
          Code(type=CodeType.V, id=1, word="焼く", surface="焼き", role=Role.OPERATION))
    _same(builder(Item)(kind=ItemKind.CODE, first=0, last=1, surface="しお", codes=(code,), via="vocab"),
          Item(kind=ItemKind.CODE, first=0, last=1, surface="しお", codes=(code,), via="vocab"))
    _same(builder(CodeMatch)(code, 0, 1, "vocab"), CodeMatch(code, 0, 1, "vocab"))


def test_missing_or_unknown_arguments_fail_as_in_the_dataclass():
    make = builder(SentenceCodes)
    with pytest.raises(TypeError):
        make("text")
    with pytest.raises(TypeError):
        make("text", (), (), (), colour="red")


def test_only_plain_frozen_dataclasses_are_accepted():
    @dataclasses.dataclass
    class Mutable:
        x: int

    @dataclasses.dataclass(frozen=True)
    class Checked:
        x: int

        def __post_init__(self):
            if self.x < 0:
                raise ValueError

    @dataclasses.dataclass(frozen=True)
    class Listed:
        xs: list = dataclasses.field(default_factory=list)

    for cls in (Mutable, Checked, Listed):
        with pytest.raises(TypeError):
            builder(cls)
