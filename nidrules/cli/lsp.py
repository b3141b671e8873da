"""``nidrules lsp``: the language server for .nid files (the optional ``lsp`` extra)."""

from __future__ import annotations

import argparse

from cliargs import ConfigError


def add_lsp(sub) -> None:
    p = sub.add_parser("lsp", help="a language server for .nid files (stdio; needs the lsp "
                                   "extra)")
    p.set_defaults(run=cmd_lsp)


def cmd_lsp(args: argparse.Namespace) -> int:
    """Serve the language server protocol over standard input and output."""
    try:
        from ..lsp.server import main as serve
    except ImportError as e:  # the optional extra is missing
        raise ConfigError(f"the language server needs pygls ({e.name} is missing): "
                          "pip install 'exploration-toolkit[lsp]'") from None
    return serve()
