"""Teaching a symbol in the terminal: each question drawn as a picture in the session's folder,
answered y(es), n(o), s(kip), u(ndo) or q(uit). The files are the session's, changed only
under its lock, so the terminal and a browser can teach one session by turns."""

from __future__ import annotations

from collections.abc import Callable
from typing import TextIO

from cliargs import plural

from .session import ANSWER_WORDS, TeachingSession, atom_text, describe

MAX_INVALID_ANSWERS = 5
REPLIES = {"y": True, "yes": True, "n": False, "no": False, "s": None, "skip": None,
           "u": "undo", "undo": "undo", "q": "quit", "quit": "quit"}


def teach_in_terminal(session: TeachingSession, strategy_name: str, queries: int,
                      input_fn: Callable[[str], str], output: TextIO) -> int:
    """Ask up to ``queries`` questions (answers and skips given in this sitting, less those
    undone). An answer to a question that another teacher of the session answered meanwhile
    is dropped, and the next question is asked."""
    strategy = session.strategy(strategy_name)
    start = len(session.answers)
    print(f"Teaching {session.symbol_name} ({plural(len(session.answered), 'answer')} so "
          "far). Answer y(es), n(o), s(kip), u(ndo the last answer) or q(uit).", file=output)
    while len(session.answers) - start < queries:
        with session.locked():
            question = session.next_question(strategy)
        if question is None:
            print("Every grounding of the pool has been asked.", file=output)
            break
        scene = session.scenes[question.scene]
        png = session.picture(question)
        print(f"\nQuestion {len(session.answers) + 1}: the scene is drawn in {png}",
              file=output)
        for name in question.grounding:
            print(f"  {describe(scene, name)}", file=output)
        print(f"  {session.words(question)}", file=output)
        reply = _ask(f"Is {session.atom(question)} true? [y/n/s/u/q] ", input_fn, output)
        if reply == "quit":
            break
        with session.locked():
            if reply == "undo":
                _undo(session, output)
            elif question != session.next_question(strategy):
                print("The session was answered elsewhere meanwhile; this answer is not "
                      "kept.", file=output)
            else:
                session.record(question, reply)
    positives = sum(a["answer"] for a in session.answered)
    print(f"\n{plural(len(session.answered), 'answer')} ({positives} yes); the symbol is "
          f"saved in {session.symbol_path}", file=output)
    return 0


def _undo(session: TeachingSession, output: TextIO) -> None:
    """Take back the session's last answer, saying which (call under its lock)."""
    last = session.undo()
    if last is None:
        print("There is no answer to undo.", file=output)
        return
    print(f"Took back {atom_text(session.symbol_name, last['grounding'])}: "
          f"{ANSWER_WORDS[last['answer']]}; it will be asked again.", file=output)


def _ask(prompt: str, input_fn: Callable[[str], str], output: TextIO) -> bool | None | str:
    """True, False, None (skip), "undo" or "quit" (also at the end of the input, or after
    ``MAX_INVALID_ANSWERS`` answers that are none of these)."""
    for _ in range(MAX_INVALID_ANSWERS):
        try:
            text = input_fn(prompt).strip().lower()
        except EOFError:
            return "quit"
        if text in REPLIES:
            return REPLIES[text]
        print("Please answer y, n, s, u or q.", file=output)
    return "quit"
