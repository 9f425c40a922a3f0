"""A MoorDyn input file's sections and rows, and the readers of its numbers.

A file is a sequence of sections, each opened by a header line of dashes around a key phrase
(``---- LINE TYPES ----``); a table section has a column-name line and a units line before its
rows. Everything after ``!``, ``#`` or ``%`` on a line is a comment.
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from spardyn.errors import SpardynError


class MoorDynError(SpardynError, ValueError):
    """A MoorDyn input file that cannot be read: ``FILE:LINE: REASON`` (``line`` is ``None``
    when the problem concerns the file as a whole)."""

    def __init__(self, file: str, line: int | None, reason: str) -> None:
        self.file, self.line, self.reason = str(file), line, reason
        super().__init__(f"{self.file}:{line}: {reason}" if line is not None else f"{self.file}: {reason}")

    def __reduce__(self) -> tuple[type, tuple[str, int | None, str]]:
        return (type(self), (self.file, self.line, self.reason))



# A header line: dashes, a key phrase, optionally more dashes ("---- LINE TYPES ----").
_HEADER = re.compile(r"^\s*-{3,}\s*(?P<phrase>[^-].*?)?\s*-*\s*$")
_COMMENT = re.compile(r"[!#%]")

# The key phrases of each section, upper case; v1's names beside v2's.
_SECTIONS: dict[str, tuple[str, ...]] = {
    "line_types": ("LINE TYPES", "LINE TYPE", "LINE DICTIONARY"),
    "rod_types": ("ROD TYPES", "ROD DICTIONARY"),
    "bodies": ("BODIES", "BODY LIST", "BODY PROPERTIES"),
    "rods": ("RODS", "ROD LIST", "ROD PROPERTIES"),
    "points": ("POINTS", "POINT LIST", "POINT PROPERTIES", "CONNECTION PROPERTIES", "CONNECTIONS", "NODE PROPERTIES"),
    "lines": ("LINES", "LINE LIST", "LINE PROPERTIES"),
    "failure": ("FAILURE",),
    "control": ("CONTROL",),
    "external_loads": ("EXTERNAL LOADS",),
    "options": ("OPTIONS", "SOLVER OPTIONS"),
    "outputs": ("OUTPUTS", "OUTPUT", "OUTPUT LIST"),
    "end": ("NEED THIS LINE", ""),  # the last line; "": a line of dashes alone
}
_KIND_OF_PHRASE = {phrase: kind for kind, phrases in _SECTIONS.items() for phrase in phrases}
# Sections that are tables: a column-name line and a units line come before the rows.
_TABLES = ("line_types", "rod_types", "bodies", "rods", "points", "lines", "failure", "control", "external_loads")
_SECTION_NAMES = {kind: phrases[0] for kind, phrases in _SECTIONS.items()}


@dataclass(frozen=True)
class _Row:
    line: int  # 1-based line number in the file
    tokens: tuple[str, ...]


@dataclass
class _Section:
    kind: str
    phrase: str
    line: int
    columns: tuple[str, ...] = ()  # the column-name line of a table
    rows: list[_Row] = field(default_factory=list)


def _split_sections(text: str, source: str) -> tuple[dict[str, _Section], list[_Section]]:
    """The file's sections by kind, and the others: those whose key phrase is not MoorDyn's and
    what follows the last line (``need this line``, dashes alone), whose rows are skipped. The
    title section (``MoorDyn Input File``) and the text before it are free text."""
    sections: dict[str, _Section] = {}
    skipped: list[_Section] = []
    current: _Section | None = None
    preamble = 0  # lines of a table's column names and units still to skip
    for number, raw in enumerate(text.splitlines(), start=1):
        header = _HEADER.match(raw)
        if header:
            phrase = " ".join((header["phrase"] or "").upper().split())
            kind = "front" if phrase.startswith("MOORDYN") else _KIND_OF_PHRASE.get(phrase, "unknown")
            current = _Section(kind, phrase, number)
            if kind in ("unknown", "end"):
                skipped.append(current)
            elif kind != "front":
                if kind in sections:
                    first = sections[kind]
                    raise MoorDynError(source, number, f"a second {phrase} section (the first is at line {first.line})")
                sections[kind] = current
            preamble = 2 if kind in _TABLES else 0
            continue
        if current is None or current.kind == "front":
            continue  # free text: the title, notes, the Echo flag
        if preamble:
            if raw.strip():
                if preamble == 2:
                    current.columns = tuple(raw.split())
                preamble -= 1
            continue
        tokens = tuple(_COMMENT.split(raw, maxsplit=1)[0].split())
        if not tokens:
            continue
        if current.kind == "outputs" and tokens[0].upper() == "END":
            current = None
            continue
        current.rows.append(_Row(number, tokens))
    return sections, skipped


def _number(token: str, source: str, row: _Row, what: str) -> float:
    try:
        value = float(token.replace("D", "E").replace("d", "e"))  # Fortran's 1.0D6 too
    except ValueError:
        raise MoorDynError(source, row.line, f"{what} must be a number, got {token!r}") from None
    if not math.isfinite(value):
        raise MoorDynError(source, row.line, f"{what} must be a finite number, got {token!r}")
    return value


def _positive(token: str, source: str, row: _Row, what: str) -> float:
    value = _number(token, source, row, what)
    if value <= 0.0:
        raise MoorDynError(source, row.line, f"{what} must be > 0, got {token}")
    return value


def _integer(token: str, source: str, row: _Row, what: str) -> int:
    if not re.fullmatch(r"[+-]?\d+", token):
        raise MoorDynError(source, row.line, f"{what} must be a whole number, got {token!r}")
    return int(token)


def _nonzero(names: Sequence[str], tokens: Sequence[str]) -> list[str]:
    """``"NAME = VALUE"`` for each token that is not a zero (an unreadable one is shown as is)."""
    out = []
    for name, token in zip(names, tokens, strict=False):
        try:
            if float(token.replace("D", "E").replace("d", "e")) == 0.0:
                continue
        except ValueError:
            pass
        out.append(f"{name} = {token}")
    return out

