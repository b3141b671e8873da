"""Serving a sitting: werkzeug's threaded server on one address, the URL with a fresh random
token printed first on standard output (as Jupyter does), the browser opened unless told not
to. Ctrl-C and SIGTERM stop it: they raise in the main thread, which waits in
``serve_forever`` (``cliargs.run_command`` turns them into the exit statuses 130 and 143)."""

from __future__ import annotations

import logging
import secrets
import socket
import socketserver
import sys
import threading
import webbrowser
from typing import TextIO

from werkzeug.serving import make_server

from cliargs import ConfigError

from .app import create_app
from .sitting import Sitting

LOOPBACK = ("127.0.0.1", "localhost", "::1")


def url_host(host: str) -> str:
    """The host as a URL writes it (an IPv6 address in brackets)."""
    return f"[{host}]" if ":" in host else host


def serve(sitting: Sitting, host: str, port: int, open_browser: bool, out: TextIO) -> None:
    """Serve ``sitting`` on ``host``:``port`` (0: a free port) until interrupted."""
    token = secrets.token_urlsafe(24)
    logging.getLogger("werkzeug").setLevel(logging.WARNING)  # no line per request
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    try:  # bound here: werkzeug would exit on a busy port
        listening = socket.create_server((host, port), family=family)
    except OSError as e:
        raise ConfigError(f"--host {host} --port {port}: cannot listen there "
                         f"({e.strerror or e}); choose another --port (0: any free port)"
                         ) from None
    port = listening.getsockname()[1]
    with listening:  # werkzeug listens on a duplicate of its descriptor
        server = make_server(host, port, create_app(sitting, token), threaded=True,
                             fd=listening.fileno())
    url = f"http://{url_host(host)}:{port}/?token={token}"
    print(url, file=out, flush=True)
    print(f"Teaching {sitting.session.symbol_name} in the browser: open the address above. "
          f"Answers are saved in {sitting.session.directory} as they come; stop with Ctrl-C.",
          file=out, flush=True)
    if host not in LOOPBACK:
        print(f"note: listening on {host}: whoever reaches this machine there and has the "
              "address above can answer", file=sys.stderr, flush=True)
    if open_browser:  # webbrowser may wait for the browser it starts
        threading.Thread(target=webbrowser.open, args=(url,), daemon=True).start()
    try:
        # the standard library's loop, not werkzeug's override, which swallows Ctrl-C and
        # so SIGTERM (cliargs raises it as an interrupt): the command exits 130 or 143
        socketserver.BaseServer.serve_forever(server, poll_interval=0.2)
    finally:
        server.server_close()
