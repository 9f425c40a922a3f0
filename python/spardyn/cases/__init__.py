"""Case files: TOML, validated on load.

A case is one TOML file (``docs/case-format.md`` lists every key). The shipped cases live in
``spardyn/cases/NAME.toml``; ``load_case("paper-B")`` reads one, ``load_case("my.toml")`` reads a
file. A file may start from another with ``extends = "paper-A"`` and give only what differs:
tables merge key by key, everything else (numbers, arrays, arrays of tables such as
``spar.sections``) replaces what the parent had. ``name`` and ``description`` are never inherited.

Overrides (``--set`` on the command line, sweeps) are ``"dotted.path=VALUE"`` strings, VALUE read
as a TOML value or else as a bare string, or a mapping ``{dotted.path: value}``; they are applied
after loading and validated exactly like the file.

Every error is a :class:`~spardyn.errors.CaseError` naming the file, the dotted field
(``mooring.segments[1].weight_per_length``) and what is wrong with the value given.

``Case.data`` holds the validated table with every constant default filled in and nothing
derived; ``Case.native()`` is the plain dict the Rust core reads, with the derived values made
explicit (section diameters and coefficients, segment axial stiffness, the output window).
"""

from spardyn.cases._case import Case, load_case
from spardyn.cases._reading import parse_override, shipped_cases
from spardyn.cases._schema import schema_keys
from spardyn.dofs import DOFS

__all__ = ["DOFS", "Case", "load_case", "parse_override", "schema_keys", "shipped_cases"]
