"""Building the frozen values of the hot loops (one Morpheme per token, one Item per word) at a third of the cost.

A frozen dataclass's ``__init__`` sets each field with ``object.__setattr__``; a sentence makes hundreds of
them.  :func:`builder` returns a function taking the same arguments (positional or by name, with the same
defaults) that fills the instance's ``__dict__`` in one step: the value is the same object in every respect
(equality, hash, repr, pickling), as ``tests/test_fastvalues.py`` checks field by field.  Only for frozen
dataclasses whose ``__init__`` does nothing more (no ``__post_init__``, no ``InitVar``, no factories).
"""

from __future__ import annotations

import dataclasses
import enum
import sys


def builder(cls):
    """A fast equivalent of ``cls(...)`` for a plain frozen dataclass ``cls``."""
    fields = dataclasses.fields(cls)
    if hasattr(cls, "__post_init__") or not cls.__dataclass_params__.frozen or \
            any(f.default_factory is not dataclasses.MISSING or not f.init for f in fields):
        raise TypeError(f"{cls.__name__} is not a plain frozen dataclass")
    namespace = {"_new": object.__new__, "_set": object.__setattr__, "_cls": cls}
    parameters = []
    for number, f in enumerate(fields):
        if f.default is dataclasses.MISSING:
            parameters.append(f.name)
        else:
            namespace[f"_default_{number}"] = f.default
            parameters.append(f"{f.name}=_default_{number}")
    body = ", ".join(f"{f.name!r}: {f.name}" for f in fields)
    source = (f"def build_{cls.__name__}({', '.join(parameters)}):\n"
              f"    value = _new(_cls)\n"
              f"    _set(value, '__dict__', {{{body}}})\n"
              f"    return value\n")
    exec(source, namespace)  # noqa: S102 - generated from the field names only, as dataclasses does itself
    return namespace[f"build_{cls.__name__}"]


_SENTENCE_BUILDERS: list = []


def sentence_builders():
    """(Morpheme builder, SentenceAnalysis builder), made once (what a worker's results are rebuilt with)."""
    if not _SENTENCE_BUILDERS:
        from kitchen_planner.types import Morpheme, SentenceAnalysis

        _SENTENCE_BUILDERS.extend((builder(Morpheme), builder(SentenceAnalysis)))
    return _SENTENCE_BUILDERS[0], _SENTENCE_BUILDERS[1]


def fast_enum_members() -> bool:
    """Make ``SomeEnum.MEMBER`` a plain class-attribute read on Python 3.11, as it is from 3.12 on.

    Python 3.11's ``enum.EnumType`` defines ``__getattr__``, a fallback to ``_member_map_`` that 3.12 removed
    (CPython gh-106762): every member is in its class's ``__dict__`` (or behind an ``enum.property`` that finds
    it), so the fallback answers nothing that the ordinary look-up does not.  Its mere presence makes every
    attribute read on an enum class go through a generic hook that calls ``type.__getattribute__`` as a
    Python-level method, about five times the cost of a plain class attribute, and the analysis reads
    ``ItemKind.CODE``, ``CodeType.A``, ``Role.OBJECT`` … millions of times (7 % of a warm analysis, measured with
    and without it).  Removing the fallback is 3.12's behaviour exactly; only ``EnumType.__getattr__`` itself (an
    undocumented name since 3.12) stops existing.  Returns whether it was removed now; a no-op elsewhere."""
    if sys.version_info[:2] != (3, 11) or "__getattr__" not in vars(enum.EnumType):
        return False
    del enum.EnumType.__getattr__
    return True


fast_enum_members()
