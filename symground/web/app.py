"""The teaching page's web application (Flask). Every request must carry the sitting's token
(in the URL's ``token``, else an ``X-Token`` header, else the cookie the page sets; the first
one given decides): without it 401, with a wrong one 403. Errors are JSON
``{"error": message}`` with a 4xx status (a page a person can read where a browser asks for
one), never a traceback, and never repeat what the request sent. Bodies are at most
``MAX_BODY`` bytes (413), however they come.

Routes: ``/`` the page, ``/assets/...`` its script and style, ``/api/state`` (GET),
``/api/answer`` (POST ``{"question": key, "answer": "yes" | "no" | "skip"}``), ``/api/undo``
(POST ``{"records": n, "revision": r}``: undo only if the session holds n records, and its
answers are still those of the revision the page showed), ``/api/change`` (POST
``{"record": i, "question": key, "answer": ..., "revision": r}``: change the answer of an
earlier record, 0 the first), ``/answers.csv`` the answers as CSV, ``/files/NAME`` a file of
the session's folder (the questions' pictures; nothing outside it, symbolic links
resolved)."""

from __future__ import annotations

import json
import secrets
import sys
from pathlib import Path

from flask import (
    Flask,
    Response,
    jsonify,
    render_template_string,
    request,
    send_file,
    send_from_directory,
)
from werkzeug.exceptions import (
    BadRequest,
    Forbidden,
    HTTPException,
    NotFound,
    RequestEntityTooLarge,
    Unauthorized,
)

from cliargs import ConfigError, FileError

from ..grounding.session import SessionError
from .sitting import QuestionConflict, Sitting, UnknownQuestion

ASSETS = Path(__file__).with_name("assets")
TOKEN_COOKIE = "symground_token"
MAX_BODY = 64 * 1024  # bytes of a request's body: an answer is a few dozen
ERROR_PAGE = """<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>{{ title }}</title><style>body { font-family: system-ui, sans-serif; max-width: 40rem;
margin: 3rem auto; padding: 0 1rem; color: #222; } h1 { font-size: 1.4rem; }</style></head>
<body><h1>{{ title }}</h1><p>{{ message }}</p></body></html>"""


def create_app(sitting: Sitting, token: str) -> Flask:
    """The application serving ``sitting`` to requests that carry ``token``."""
    app = Flask(__name__, static_folder=str(ASSETS), static_url_path="/assets")
    app.url_map.merge_slashes = False  # "/files//etc/x" is refused, not redirected
    _check_the_token(app, token)
    _add_routes(app, sitting, token)
    _add_error_handlers(app)
    return app


def _check_the_token(app: Flask, token: str) -> None:
    @app.before_request
    def check_token():
        given = (request.args.get("token") or request.headers.get("X-Token")
                 or request.cookies.get(TOKEN_COOKIE))
        if not given:
            raise Unauthorized("This page needs its token: open the address that "
                               "'python -m symground teach --web' printed (…/?token=…).")
        if not secrets.compare_digest(given.encode(), token.encode()):
            raise Forbidden("Wrong token: this address is not the one the server printed "
                            "(it prints a new token each time it starts, unless you keep one "
                            "with --token). Open the address it printed last.")


def _add_routes(app: Flask, sitting: Sitting, token: str) -> None:
    folder = Path(sitting.session.directory).resolve()  # not Flask's root: the package's

    @app.get("/")
    def page():
        response = send_from_directory(ASSETS, "teach.html")
        response.set_cookie(TOKEN_COOKIE, token, httponly=True, samesite="Strict")
        response.headers["Cache-Control"] = "no-store"
        return response

    @app.get("/api/state")
    def state():
        return jsonify(sitting.state())

    @app.post("/api/answer")
    def answer():
        body = _json_object()
        key, reply = body.get("question"), body.get("answer")
        if not isinstance(key, str) or not isinstance(reply, str):
            raise BadRequest('expected {"question": "SCENE:OBJECTS", "answer": "yes", "no" '
                             'or "skip"}')
        return jsonify(sitting.answer(key, reply))

    @app.post("/api/undo")
    def undo():
        body = _json_object()
        records, revision = body.get("records"), body.get("revision")
        if not (_optional(records, int) and _optional(revision, str)):
            raise BadRequest('expected {"records": N, "revision": "..."} as the page shows '
                             'them (either may be left out)')
        return jsonify(sitting.undo(records, revision))

    @app.post("/api/change")
    def change():
        body = _json_object()
        record, key, reply = body.get("record"), body.get("question"), body.get("answer")
        revision = body.get("revision")
        if not (_optional(record, int) and record is not None and isinstance(key, str)
                and isinstance(reply, str) and _optional(revision, str)):
            raise BadRequest('expected {"record": N, "question": "SCENE:OBJECTS", "answer": '
                             '"yes", "no" or "skip", "revision": "..." (may be left out)}')
        return jsonify(sitting.change(record, key, reply, revision))

    @app.get("/answers.csv")
    def answers_csv():
        name = f"{sitting.session.symbol_name}-answers.csv"
        return Response(sitting.answers_csv(), mimetype="text/csv", headers={
            "Content-Disposition": f"attachment; filename={name}"})

    @app.get("/files/<path:name>")
    def files(name: str):
        try:  # a symbolic link is followed, then checked
            path = (folder / name).resolve()
            inside = path.is_relative_to(folder) and path.is_file()
        except (OSError, ValueError):  # a name too long, or with a NUL, is no file here
            inside = False
        if not inside:
            raise NotFound("no such file in the session's folder")
        return send_file(path)


def _add_error_handlers(app: Flask) -> None:
    @app.errorhandler(HTTPException)
    def http_error(e: HTTPException):
        if request.path.startswith("/api/") or not request.accept_mimetypes.accept_html:
            return jsonify(error=e.description), e.code
        page = render_template_string(ERROR_PAGE, title=f"{e.code} {e.name}",
                                      message=e.description)
        return page, e.code

    @app.errorhandler(QuestionConflict)
    def conflict(e: QuestionConflict):
        return jsonify(error=str(e), state=e.state), 409

    @app.errorhandler(UnknownQuestion)
    def unknown(e: UnknownQuestion):
        return jsonify(error=str(e)), 404

    @app.errorhandler(ConfigError)
    def bad_value(e: ConfigError):  # a value the request sent; any other error is a bug
        if isinstance(e, FileError):  # the session's files were changed by hand
            return jsonify(error=e.format()), 409
        return jsonify(error=str(e)), 400

    @app.errorhandler(SessionError)
    def session_error(e: SessionError):
        return jsonify(error=str(e)), 409

    @app.errorhandler(Exception)
    def failure(e: Exception):  # a bug: said in one line, on the page and the terminal
        print(f"error: {type(e).__name__}: {e}", file=sys.stderr)
        return jsonify(error=f"the server failed: {type(e).__name__}: {e}"), 500


def _optional(value, kind: type) -> bool:
    """Whether ``value`` is left out or of ``kind`` (a bool is no int here)."""
    return value is None or (isinstance(value, kind) and not isinstance(value, bool))


def _json_object() -> dict:
    """The request's body as a JSON object: at most ``MAX_BODY`` bytes, whether its length is
    given or it comes in chunks (413), and a JSON object (400)."""
    too_large = RequestEntityTooLarge(f"a request's body is at most {MAX_BODY // 1024} KiB "
                                      "(an answer takes a few dozen bytes)")
    if (request.content_length or 0) > MAX_BODY:
        raise too_large
    data = request.stream.read(MAX_BODY + 1)
    if len(data) > MAX_BODY:
        raise too_large
    try:
        body = json.loads(data) if request.is_json else None
    except (ValueError, RecursionError):  # not JSON, or nested deeper than the parser goes
        body = None
    if not isinstance(body, dict):
        raise BadRequest("expected a JSON object (Content-Type: application/json)")
    return body
