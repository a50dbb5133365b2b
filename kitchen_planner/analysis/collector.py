"""The cyclic garbage collector paused while one recipe is analysed.

An analysis makes thousands of short-lived objects (morphemes, items, codes) and reaches into large long-lived
ones (the vocabulary index, the word caches).  With the collector on, its young-generation passes run every 700
allocations and walk every tracked object still alive, so the same recipe's values and the caches' new entries
are traversed again and again: 7 to 14 % of a warm analysis on the benchmark corpus.  The analysis frees its
values by reference counting (it builds no cycles of its own); whatever cycles a recipe leaves (an error's
traceback) are collected after it, when the collector runs again, so memory stays flat over any number of recipes.
"""

from __future__ import annotations

import functools
import gc


def collector_paused(function):
    """``function`` run with the cyclic collector off, then on again if it was on (also when it raises).

    A call nested in another paused call, or made while the caller has switched the collector off, leaves it
    as it is."""

    @functools.wraps(function)
    def paused(*arguments, **keywords):
        if not gc.isenabled():
            return function(*arguments, **keywords)
        gc.disable()
        try:
            return function(*arguments, **keywords)
        finally:
            gc.enable()

    return paused
