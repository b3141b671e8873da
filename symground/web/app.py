"""The teaching page's web application (Flask). Every request must carry the sitting's token
(in the URL's ``token``, the cookie the page sets, or an ``X-Token`` header): without it 401,
with a wrong one 403. Errors are JSON ``{"error": message}`` with a 4xx status, never a
traceback.

Routes: ``/`` the page, ``/assets/...`` its script and style, ``/api/state`` (GET),
``/api/answer`` (POST ``{"question": key, "answer": "yes" | "no" | "skip"}``), ``/api/undo``
(POST ``{"records": n}``: undo only if the session holds n records), ``/files/NAME`` a file of
the session's folder (the questions' pictures; nothing outside it)."""

from __future__ import annotations

import secrets
import sys
from pathlib import Path

from flask import Flask, jsonify, request, send_from_directory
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


def create_app(sitting: Sitting, token: str) -> Flask:
    """The application serving ``sitting`` to requests that carry ``token``."""
    app = Flask(__name__, static_folder=str(ASSETS), static_url_path="/assets")
    app.url_map.merge_slashes = False  # "/files//etc/x" is refused, not redirected

    @app.before_request
    def check_token():
        given = (request.args.get("token") or request.headers.get("X-Token")
                 or request.cookies.get(TOKEN_COOKIE))
        if not given:
            raise Unauthorized("this page needs its token: open the URL that "
                               "'python -m symground teach --web' printed (…/?token=…)")
        if not secrets.compare_digest(given, token):
            raise Forbidden("wrong token: open the URL that the server printed")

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

    @app.get("/files/<path:name>")
    def files(name: str):
        try:  # werkzeug's safe join: nothing outside the folder
            return send_from_directory(sitting.session.directory, name)
        except NotFound:
            raise NotFound(f"no file {name!r} in the session's folder") from None

    @app.errorhandler(HTTPException)
    def http_error(e: HTTPException):
        return jsonify(error=e.description), e.code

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

    return app


def _json_object() -> dict:
    body = request.get_json(silent=True)
    if not isinstance(body, dict):
        raise BadRequest("expected a JSON object (Content-Type: application/json)")
    return body



