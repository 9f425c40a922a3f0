"""The case file's JSON Schema (draft 2020-12), generated from the one schema the loader checks
(:mod:`spardyn.cases._schema`: the keys, types, choices and defaults) and the core's ranges of
single values (``spardyn._native.case_ranges``), with each key's unit
(:data:`spardyn.units.CASE_KEY_UNITS`) in its description. Editors that validate
TOML against a JSON Schema (Even Better TOML / taplo) check a case file as it is typed; the
schema is shipped as ``spardyn/data/case.schema.json`` and ``spardyn docs schema`` prints it.

What a JSON Schema cannot say is left to the loader: the checks across fields
(``spar.draft`` below the hull's top, a line's ``anchor`` or ``heading``), ``extends`` (a file
that extends another gives only the keys it changes, so none is required in it), and the
``name``, which defaults to the file's stem.
"""

from __future__ import annotations

import json
from typing import Any

from spardyn import _native
from spardyn.cases._fields import JSON_SCHEMAS
from spardyn.cases._schema import _ABSENT, _REQUIRED, _SCHEMA, _Field, _StringOrTable, _Table, _Tables, _Tagged
from spardyn.units import CASE_KEY_UNITS

__all__ = ["SCHEMA_ID", "case_json_schema", "case_json_schema_text"]

SCHEMA_ID = "https://spardyn.invalid/case.schema.json"
"""The schema's ``$id``: a name, not a place to fetch it from (the schema is shipped)."""


# The core's range of each ranged key; a line's own key (``mooring.lines[].fairlead_angle``) has
# the range of the same key of ``[mooring]``.
_RANGES = {key: dict(bounds) for key, bounds in _native.case_ranges()}


def _field(field: _Field, key: str) -> dict[str, Any]:
    schema = dict(JSON_SCHEMAS[field.check])
    ranged = key.replace("mooring.lines[].", "mooring.")
    whole = schema.get("type") == "integer"
    schema.update({word: int(bound) if whole else bound for word, bound in _RANGES.get(ranged, {}).items()})
    if f"{ranged}[]" in _RANGES:  # each entry of an array of numbers
        schema["items"] = {**schema["items"], **_RANGES[f"{ranged}[]"]}
    notes = [schema.pop("description")] if "description" in schema else []
    unit = CASE_KEY_UNITS.get(key)
    if unit is not None:
        notes.append(f"unit: {unit}")
    if field.default not in (_REQUIRED, _ABSENT):
        schema["default"] = field.default
    if notes:
        schema["description"] = "; ".join(notes)
    return schema


def _node(node: Any, key: str, required: bool) -> dict[str, Any]:
    if isinstance(node, _Field):
        return _field(node, key)
    if isinstance(node, _Tables):
        return {"type": "array", "items": _table(node.table, f"{key}[]", required), "minItems": node.min_length}
    if isinstance(node, _StringOrTable):
        return {"anyOf": [{"enum": list(node.strings)}, _table(node.table, key, required)]}
    if isinstance(node, _Tagged):
        variants = []
        for tag, variant in node.variants.items():
            schema = _table(variant, key, required)
            schema["properties"] = {node.tag: {"const": tag}, **schema["properties"]}
            if tag != node.default:  # the default kind may leave its tag out
                schema["required"] = [node.tag, *schema.get("required", [])]
            variants.append(schema)
        return {"type": "object", "oneOf": variants}
    return _table(node, key, required)


def _is_required(node: Any) -> bool:
    """Whether the loader refuses a table without this key: a field without a default, a
    required array of tables, or a table (a tagged one: its default kind) with such a key."""
    if isinstance(node, _Field):
        return node.default is _REQUIRED
    if isinstance(node, _Tables):
        return node.required
    if isinstance(node, _StringOrTable):
        return node.default is _REQUIRED
    if isinstance(node, _Tagged):
        return any(_is_required(child) for child in node.variants[node.default].fields.values())
    return any(_is_required(child) for child in node.fields.values())


def _table(table: _Table, prefix: str, required: bool) -> dict[str, Any]:
    properties = {}
    needed = []
    for key, child in table.fields.items():
        path = f"{prefix}.{key}" if prefix else key
        properties[key] = _node(child, path, required)
        if required and _is_required(child):
            needed.append(key)
    schema: dict[str, Any] = {"type": "object", "properties": properties, "additionalProperties": False}
    if needed:
        schema["required"] = needed
    return schema


def _top(required: bool) -> dict[str, Any]:
    schema = _table(_SCHEMA, "", required)
    schema["properties"] = {
        "extends": {"type": "string", "description": "a shipped case name or a path (relative to this file)"},
        **schema["properties"],
    }
    if required:  # the name defaults to the file's stem
        schema["required"] = [key for key in schema.get("required", []) if key != "name"]
    return schema


def case_json_schema() -> dict[str, Any]:
    """The JSON Schema of a case file: a file with ``extends`` needs none of the required keys
    (its parent gives them); one without needs them all."""
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": "spardyn case file",
        "description": "A spardyn case (docs/case-format.md): SI units, angles in degrees.",
        "if": {"type": "object", "required": ["extends"]},
        "then": _top(required=False),
        "else": _top(required=True),
    }


def case_json_schema_text() -> str:
    """:func:`case_json_schema` as the text shipped in ``spardyn/data/case.schema.json``."""
    return json.dumps(case_json_schema(), indent=2) + "\n"
