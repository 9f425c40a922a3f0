"""The tests that choose the reproduction's verdict sentences, and their thresholds.

A verdict on the page ("reproduced", "explained", "of the other sign", "the main damping") is
chosen from the computed numbers by one of these tests, never written as a fixed sentence, so that
``spardyn reproduce --set ...`` (or a changed model) yields a page that is true for that run. Each
threshold is stated on the page (:func:`thresholds_markdown`).
"""

from __future__ import annotations

import math

from spardyn.reproduce.paper import NO_TREND_PERCENT, TOLERANCE_PERCENT

__all__ = [
    "MODEST_PERCENT",
    "SAME_PERCENT",
    "agrees",
    "between",
    "closer",
    "same_sign",
    "thresholds_markdown",
]

# Two periods (or two readings of one quantity) this close are "the same" (percent).
SAME_PERCENT = 1.0
# A spread of a maximum this small, against the maximum, is "modest" (percent).
MODEST_PERCENT = 50.0


def agrees(ours: float, reference: float, percent: float = TOLERANCE_PERCENT) -> bool:
    """Whether ``ours`` is within ``percent`` % of ``reference`` (|ours - ref| <= p/100 |ref|)."""
    return math.isfinite(ours) and abs(ours - reference) <= percent / 100.0 * abs(reference)


def closer(target: float, before: float, after: float) -> bool:
    """Whether ``after`` lies nearer ``target`` than ``before`` does."""
    return abs(after - target) < abs(before - target)


def same_sign(first: float, second: float) -> bool:
    """Whether two non-zero numbers have the same sign."""
    return math.copysign(1.0, first) == math.copysign(1.0, second)


def between(value: float, first: float, second: float) -> bool:
    """Whether ``value`` lies between ``first`` and ``second`` (either order)."""
    return min(first, second) <= value <= max(first, second)


def thresholds_markdown() -> str:
    """The thresholds of the page's verdicts, as one paragraph."""
    return (
        f"The verdicts on this page are chosen from the numbers of the run: ours *agrees* with (or "
        f"*reproduces*) a value when within {TOLERANCE_PERCENT:g} % of it; two periods or two readings are "
        f"*the same* within {SAME_PERCENT:g} %; a percentage change smaller than {NO_TREND_PERCENT:g} % is *no "
        f"trend*, and a trend is *reproduced* when ours has the paper's direction; a spread is *modest* below "
        f"{MODEST_PERCENT:g} % of the value it spreads about. A reading *explains* a paper's value when it "
        f"reproduces it."
    )
