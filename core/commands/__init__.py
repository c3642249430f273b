"""One module per ``automate`` subcommand; see :mod:`core.cli`."""
