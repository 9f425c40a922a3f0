"""The ``spardyn`` command's subcommands, one module a group: each ``register(commands)`` adds
its parsers to the subparsers ``commands`` and sets their ``handler`` (``args -> status``).
:mod:`spardyn.cli` builds the parser from them and runs the handler; these modules are the only
ones besides it that print."""
