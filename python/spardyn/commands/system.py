"""``spardyn info`` and ``spardyn validate``: the system's mass, lines and periods in still
water, and the shipped OC3-Hywind case against published numbers."""

from __future__ import annotations

import argparse
from typing import Any

from spardyn.commands._common import add_case_options, load, print_json


def register(commands: Any) -> None:
    info = commands.add_parser(
        "info", help="the system's mass, CG and inertia; the lines and periods in still water"
    )
    add_case_options(info)
    info.add_argument("--json", action="store_true", help="print it as one JSON object")
    info.set_defaults(handler=_info)

    validate = commands.add_parser("validate", help="a shipped case against published numbers (OC3-Hywind vs FAST)")
    validate.add_argument("name", choices=("oc3-hywind",), help="the validation to run")
    validate.add_argument("--json", action="store_true", help="print it as one JSON object")
    validate.set_defaults(handler=_validate)


def _info(args: argparse.Namespace) -> int:
    case = load(args)
    from spardyn.structure import info, info_text

    state = info(case)
    if args.json:
        print_json({"case": case.name, **state})
    else:
        print(info_text(case.name, state))
    return 0


def _validate(args: argparse.Namespace) -> int:
    from spardyn import validation_oc3

    result = validation_oc3.check()
    if args.json:
        print_json(result.as_dict())
    else:
        print(validation_oc3.markdown(result.as_dict()), end="")
    return 0 if result.passed else 1
