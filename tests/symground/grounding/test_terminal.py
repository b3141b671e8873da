"""The terminal teacher: answers, skips, an undo that asks the question again, and a quit."""

import io

from symground.grounding.session import TeachingSession
from symground.grounding.terminal import teach_in_terminal
from tests.teaching import answers


def _replies(*texts, prompts: list | None = None):
    given = iter(texts)

    def reply(prompt: str) -> str:
        if prompts is not None:
            prompts.append(prompt)
        return next(given)
    return reply


def test_undo_takes_back_the_last_answer_and_asks_its_question_again(tmp_path, pool):
    """Catches a terminal with no undo (u was an invalid answer), an undo that is kept in
    memory but not in the files, and a sitting that counts an undone answer among its
    questions (it would stop one short)."""
    folder = tmp_path / "s"
    session = TeachingSession.open(folder, "on", None, pool, None, 0)
    out, prompts = io.StringIO(), []
    teach_in_terminal(session, "global", 2, _replies("y", "u", "n", "s", prompts=prompts), out)
    text = out.getvalue()
    assert "Took back on(" in text and ": yes; it will be asked again" in text
    assert answers(folder) == [False, None]
    assert len(prompts) == 4 and prompts[0] == prompts[2] != prompts[1]  # asked again
    assert TeachingSession.open(folder, "on", None, None, None, None).symbol().n_examples == 1


def test_undo_with_nothing_to_undo_says_so_and_quit_stops(tmp_path, pool):
    """Catches an undo on an empty session that fails or writes, and a quit that is taken
    as an answer."""
    folder = tmp_path / "s"
    session = TeachingSession.open(folder, "on", None, pool, None, 0)
    out = io.StringIO()
    teach_in_terminal(session, "global", 3, _replies("u", "y", "q"), out)
    assert "There is no answer to undo." in out.getvalue()
    assert answers(folder) == [True]
