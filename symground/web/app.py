"""The teaching page's web application (Flask). Every request must carry the sitting's token
(in the URL's ``token``, else an ``X-Token`` header, else the cookie the page sets; the first
one given decides): without it 401, with a wrong one 403. Errors are JSON
``{"error": message}`` with a 4xx status (a page a person can read where a browser asks for
one), never a traceback, and never repeat what the request sent. Bodies are at most
``MAX_BODY`` bytes (413).

Routes: ``/`` the page, ``/assets/...`` its script and style, ``/api/state`` (GET),
``/api/answer`` (POST ``{"question": key, "answer": "yes" | "no" | "skip"}``), ``/api/undo``
(POST ``{"records": n}``: undo only if the session holds n records), ``/api/change`` (POST
``{"record": i, "question": key, "answer": ...}``: change the answer of an earlier record,
0 the first), ``/answers.csv`` the answers as CSV, ``/files/NAME`` a file of the session's
folder (the questions' pictures; nothing outside it, symbolic links resolved)."""

from __future__ import annotations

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
    Unauthorized,
)

from cliargs import ConfigError, FileError

from ..grounding.session import SessionError
from .sitting import QuestionConflict, Sitting, UnknownQuestion

ASSETS = Path(__file__).with_name("assets")
TOKEN_COOKIE = "symground_token"
MAX_BODY = 64 * 1024  # bytes of a request's body: an answer is a few dozen
ERROR_PAGE = """<!doctype html><html lang="en"><head><meta charset="utf-8">
<title>{{ title }}</title><link rel="stylesheet" href="/assets/teach.css"></head>
<body><main><h1>{{ title }}</h1><p>{{ message }}</p></main></body></html>"""


def create_app(sitting: Sitting, token: str) -> Flask:
    """The application serving ``sitting`` to requests that carry ``token``."""
    app = Flask(__name__, static_folder=str(ASSETS), static_url_path="/assets")
    app.url_map.merge_slashes = False  # "/files//etc/x" is refused, not redirected
    app.config["MAX_CONTENT_LENGTH"] = MAX_BODY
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
        records = _json_object().get("records")
        if records is not None and (not isinstance(records, int) or isinstance(records, bool)):
            raise BadRequest('expected {"records": N}, the number of records the page shows')
        return jsonify(sitting.undo(records))

    @app.post("/api/change")
    def change():
        body = _json_object()
        record, key, reply = body.get("record"), body.get("question"), body.get("answer")
        if (not isinstance(record, int) or isinstance(record, bool)
                or not isinstance(key, str) or not isinstance(reply, str)):
            raise BadRequest('expected {"record": N, "question": "SCENE:OBJECTS", "answer": '
                             '"yes", "no" or "skip"}')
        return jsonify(sitting.change(record, key, reply))

    @app.get("/answers.csv")
    def answers_csv():
        name = f"{sitting.session.symbol_name}-answers.csv"
        return Response(sitting.answers_csv(), mimetype="text/csv", headers={
            "Content-Disposition": f"attachment; filename={name}"})

    @app.get("/files/<path:name>")
    def files(name: str):
        path = (folder / name).resolve()  # a symbolic link is followed, then checked
        if not (path.is_relative_to(folder) and path.is_file()):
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


def _json_object() -> dict:
    try:
        body = request.get_json(silent=True)
    except RecursionError:  # nested deeper than the JSON parser goes
        body = None
    if not isinstance(body, dict):
        raise BadRequest("expected a JSON object (Content-Type: application/json)")
    return body
