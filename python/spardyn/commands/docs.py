"""``spardyn docs``: where the documentation is, and what an installed package carries of it.

A checkout (or an editable install) has the full documentation in ``docs/`` beside the
package; an installed wheel has none of those pages, but it carries what a user of case files
needs most: every case key with its type, default and unit (``spardyn docs keys``), generated
from the schema the loader checks, and the case file's JSON Schema (``spardyn docs schema``,
shipped as ``spardyn/data/case.schema.json``) for editors that validate TOML as it is typed.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from spardyn.terminal import emit_text

PAGES = {
    "model.md": "the model: equations, frames, units, every choice where the paper is silent",
    "case-format.md": "the case file, key by key",
    "outputs.md": "the files spardyn writes: netCDF (CF-1.10), units, RAO files, the WAMIT .4 table",
    "sweeps.md": "parametric sweeps, their specs and datasets, resuming",
    "design.md": "design answers: extremes, the ULS check, fatigue, sensitivity",
    "moordyn.md": "importing MoorDyn input files",
    "raft.md": "importing RAFT YAML designs",
    "validation.md": "our numbers beside the paper's, every gap explained",
}


def register(commands: Any) -> None:
    docs = commands.add_parser("docs", help="where the documentation is; the case keys and their JSON Schema")
    docs.add_argument(
        "topic",
        nargs="?",
        choices=("where", "keys", "schema"),
        default="where",
        help="where (default): the documentation's place; keys: every case key with its type, default and "
        "unit; schema: the case file's JSON Schema",
    )
    docs.add_argument("--out", type=Path, metavar="FILE", help="with schema: write it here instead of stdout")
    docs.set_defaults(handler=handle)


def package_directory() -> Path:
    return Path(__file__).resolve().parents[1]


def docs_directory() -> Path | None:
    """The checkout's ``docs/`` when the package runs from one, else ``None``."""
    candidate = package_directory().parents[1] / "docs"
    return candidate if (candidate / "case-format.md").is_file() else None


def schema_path() -> Path:
    return package_directory() / "data" / "case.schema.json"


def where_text() -> str:
    """What ``spardyn docs`` prints."""
    from spardyn import __version__

    lines = [f"spardyn {__version__}"]
    directory = docs_directory()
    if directory is not None:
        lines.append(f"documentation: {directory}")
        lines += [f"  {name:<16}{what}" for name, what in PAGES.items() if (directory / name).is_file()]
    else:
        lines += [
            "documentation: not installed with the package; it is the docs/ directory of spardyn's source",
            "  (the source distribution or the repository), pages: " + ", ".join(PAGES),
        ]
    lines += [
        "in this installation:",
        "  spardyn docs keys     every case key with its type, default and unit",
        f"  spardyn docs schema   the case file's JSON Schema ({schema_path()})",
        "  spardyn COMMAND --help",
    ]
    return "\n".join(lines)


def keys_text() -> str:
    """Every case key as the JSON Schema describes it: ``key  type  default  range; unit``; the
    default column says ``required`` for a key a file without ``extends`` must give, ``-`` for
    an optional key without a default."""
    from spardyn.cases.json_schema import case_json_schema

    rows: list[tuple[str, str, str, str]] = []

    def walk(schema: dict[str, Any], prefix: str, required: bool = False) -> None:
        if "oneOf" in schema:  # [waves]: its kind, then every kind's keys once
            rows.append((f"{prefix}.kind", "string", "regular", _choices(schema)))
            seen: set[str] = {"kind"}
            for variant in schema["oneOf"]:
                for key, child in variant["properties"].items():
                    if key not in seen:
                        seen.add(key)
                        walk(child, f"{prefix}.{key}", key in variant.get("required", ()))
            return
        if schema.get("type") == "object" and "properties" in schema:
            for key, child in schema["properties"].items():
                walk(child, f"{prefix}.{key}" if prefix else key, key in schema.get("required", ()))
            return
        if schema.get("type") == "array" and isinstance(schema.get("items"), dict) and "properties" in schema["items"]:
            walk(schema["items"], f"{prefix}[]")
            return
        if "anyOf" in schema:
            rows.append((prefix, "string or table", repr(schema["anyOf"][0]["enum"][0]), ""))
            walk(schema["anyOf"][1], prefix)
            return
        rows.append((prefix, _kind(schema), "required" if required else _default(schema), _detail(schema)))

    walk(case_json_schema()["else"], "")
    widths = [max(len(row[column]) for row in rows) for column in range(3)]
    return "\n".join(
        "  ".join([row[0].ljust(widths[0]), row[1].ljust(widths[1]), row[2].ljust(widths[2]), row[3]]).rstrip()
        for row in rows
    )


def _choices(schema: dict[str, Any]) -> str:
    return "one of " + ", ".join(variant["properties"]["kind"]["const"] for variant in schema["oneOf"])


def _kind(schema: dict[str, Any]) -> str:
    if "enum" in schema:
        return "string"
    return str(schema.get("type", "value"))


def _default(schema: dict[str, Any]) -> str:
    if "default" not in schema:
        return "-"
    value = schema["default"]
    if isinstance(value, list) and value and isinstance(value[0], list):
        return "zeros"
    if value == "":
        return '""'
    return str(value).lower() if isinstance(value, bool) else str(value)


def _detail(schema: dict[str, Any]) -> str:
    parts = []
    if "enum" in schema:
        parts.append("one of " + ", ".join(schema["enum"]))
    for key, symbol in (("exclusiveMinimum", ">"), ("minimum", ">="), ("exclusiveMaximum", "<"), ("maximum", "<=")):
        if key in schema:
            parts.append(f"{symbol} {schema[key]:g}")
    if "description" in schema:
        parts.append(schema["description"])
    return "; ".join(parts)


def handle(args: argparse.Namespace) -> int:
    if args.topic == "where":
        print(where_text())
    elif args.topic == "keys":
        print(keys_text())
    else:
        from spardyn.cases.json_schema import case_json_schema_text

        emit_text(case_json_schema_text(), args.out)
    return 0
