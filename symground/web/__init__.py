"""Teaching a symbol in a browser: ``python -m symground teach --web`` serves a local page
(Flask) that asks the session's questions with pictures framed on the objects in question and
shows the learning picture after each answer. The session and its files are the terminal
teacher's (:mod:`symground.grounding.session`); this package only serves them.

``sitting`` holds what a browser sees and does (state, answer, skip, undo, an earlier answer
changed, the answers as CSV), ``app`` the web application (routes, the token, errors as JSON
or, for a person's browser, a page), ``server`` the listening (the host and port checked
first) and stopping, and ``assets/`` the page, its script and its style (shipped as package
data: no CDN).
"""

from .app import create_app
from .server import serve
from .sitting import QuestionConflict, Sitting, UnknownQuestion

__all__ = ["QuestionConflict", "Sitting", "UnknownQuestion", "create_app", "serve"]
