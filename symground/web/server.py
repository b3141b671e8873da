"""Serving a sitting: werkzeug's threaded server on one address, the address to open (with the
sitting's token) printed first on standard output, as Jupyter does, and the browser opened
unless told not to. Ctrl-C and SIGTERM stop it: they raise in the main thread, which waits in
``serve_forever`` (``cliargs.run_command`` turns them into the exit statuses 130 and 143)."""

from __future__ import annotations

import errno
import logging
import re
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
EVERY_NETWORK = {"0.0.0.0": "127.0.0.1", "::": "::1", "": "127.0.0.1"}  # -> where to open
TOKEN_PATTERN = re.compile(r"[A-Za-z0-9_-]{16,256}")
HOST_HINT = ("127.0.0.1 (this machine only), 0.0.0.0 or :: (every network), or an address "
             "of this machine")


def url_host(host: str) -> str:
    """The host as a URL writes it (an IPv6 address in brackets)."""
    return f"[{host}]" if ":" in host else host


def checked_token(token: str, where: str) -> str:
    """A token a person chose (``where``: the option or variable it came from): URL-safe
    characters, 16 to 256 of them, so that it cannot be guessed and needs no quoting."""
    if not TOKEN_PATTERN.fullmatch(token):
        raise ConfigError(f"{where}: expected 16 to 256 letters, digits, '-' or '_' "
                          f"(got {len(token)} characters); e.g. python -c 'import secrets; "
                          "print(secrets.token_urlsafe(24))'")
    return token


def listen(host: str, port: int) -> socket.socket:
    """A socket listening on ``host``:``port`` (0: a free port), both IPv6 and IPv4 for
    ``::``; a host or port it cannot have is a :class:`ConfigError` that names which."""
    family = socket.AF_INET6 if ":" in host else socket.AF_INET
    try:
        return socket.create_server((host, port), family=family,
                                    dualstack_ipv6=host == "::" and socket.has_dualstack_ipv6())
    except OSError as e:  # create_server re-raises a failed name lookup (errno < 0) as such
        if isinstance(e, socket.gaierror) or (e.errno or 0) < 0:
            raise ConfigError(f"--host {host}: no such address or host name; use "
                              f"{HOST_HINT}") from None
        if e.errno in (errno.EADDRNOTAVAIL, errno.EINVAL):  # EINVAL: e.g. ::ffff:1.2.3.4
            raise ConfigError(f"--host {host}: not an address of this machine; use "
                              f"{HOST_HINT}") from None
        if e.errno == errno.EACCES:
            raise ConfigError(f"--port {port}: only the administrator may listen on ports "
                              "below 1024; choose another --port (0: any free port)") from None
        if e.errno == errno.EADDRINUSE:
            raise ConfigError(f"--port {port}: in use on {host}; choose another --port (0: "
                              "any free port)") from None
        raise ConfigError(f"--host {host} --port {port}: cannot listen there "
                          f"({e.strerror or e})") from None


def serve(sitting: Sitting, listening: socket.socket, token: str | None, open_browser: bool,
          out: TextIO) -> None:
    """Serve ``sitting`` on the ``listening`` socket until interrupted, to requests that
    carry ``token`` (``None``: a fresh random one)."""
    token = token or secrets.token_urlsafe(24)
    logging.getLogger("werkzeug").setLevel(logging.WARNING)  # no line per request
    host, port = listening.getsockname()[:2]
    with listening:  # werkzeug listens on a duplicate of its descriptor
        server = make_server(host, port, create_app(sitting, token), threaded=True,
                             fd=listening.fileno())
    url = f"http://{url_host(EVERY_NETWORK.get(host, host))}:{port}/?token={token}"
    print(url, file=out, flush=True)
    print(f"Teaching {sitting.session.symbol_name} in the browser: open the address above. "
          f"Answers are saved in {sitting.session.directory} as they come; stop with Ctrl-C.",
          file=out, flush=True)
    if host in EVERY_NETWORK:
        print(f"note: listening on every network ({host}): from another machine, open "
              f"http://{socket.gethostname()}:{port}/?token={token} (or this machine's "
              "address in place of its name); whoever has the address can answer",
              file=sys.stderr, flush=True)
    elif host not in LOOPBACK:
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
