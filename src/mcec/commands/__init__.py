"""Subcommands of the ``mcec`` CLI."""
