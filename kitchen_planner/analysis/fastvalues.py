"""Building the frozen values of the hot loops (one Morpheme per token, one Item per word) at a third of the cost.

A frozen dataclass's ``__init__`` sets each field with ``object.__setattr__``; a sentence makes hundreds of
them.  :func:`builder` returns a function taking the same arguments (positional or by name, with the same
defaults) that fills the instance's ``__dict__`` in one step: the value is the same object in every respect
(equality, hash, repr, pickling), as ``tests/test_fastvalues.py`` checks field by field.  Only for frozen
dataclasses whose ``__init__`` does nothing more (no ``__post_init__``, no ``InitVar``, no factories).
"""

from __future__ import annotations

import dataclasses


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
