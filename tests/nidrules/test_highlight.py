"""The Pygments lexer for the rule language: registered under ``nid``, no error tokens on any
shipped file or README block, and the roles of the language's words."""

import re
import subprocess
import sys
from pathlib import Path

import pytest
from pygments.lexers import get_lexer_by_name, get_lexer_for_filename
from pygments.token import Error, Keyword, Name, Operator

from nidrules.examples import example_path
from nidrules.highlight import NidLexer

README = Path(__file__).resolve().parents[2] / "README.md"
EXAMPLES = sorted(example_path("robot.nid").parent.glob("*.nid"))


def test_the_entry_point_finds_the_lexer_by_name_and_file_name():
    # fails if the pygments.lexers entry point is missing from pyproject.toml
    assert isinstance(get_lexer_by_name("nid"), NidLexer)
    assert isinstance(get_lexer_for_filename("robot.nid"), NidLexer)
    out = subprocess.run([sys.executable, "-m", "pygments", "-l", "nid", "-f", "html",
                          str(example_path("pickup.nid"))], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert '<span class="k' in out.stdout  # a keyword class, so the text was lexed as nid


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_no_error_tokens_and_the_text_is_kept(path):
    # fails for a lexer that does not know a character of the language (e.g. '→' or '{')
    text = path.read_text(encoding="utf-8")
    tokens = list(NidLexer().get_tokens(text))
    assert [v for t, v in tokens if t in Error] == []
    assert "".join(v for _, v in tokens) == text


def _blocks() -> list[tuple[str, str]]:
    """(language, text) of every fenced block of the README, fences paired in order."""
    lines = README.read_text(encoding="utf-8").split("\n")
    fences = [i for i, line in enumerate(lines) if line.startswith("```")]
    pairs = zip(fences[::2], fences[1::2], strict=True)
    return [(lines[a][3:], "\n".join(lines[a + 1:b])) for a, b in pairs]


def test_the_readme_marks_its_rule_examples_as_nid_and_they_lex_cleanly():
    blocks = _blocks()
    unmarked = [b for lang, b in blocks if lang != "nid" and
                re.search(r"^\s*(rule|derived) ", b, re.M)]
    assert unmarked == []  # fails if a rule example is left as a plain block
    marked = [b for lang, b in blocks if lang == "nid"]
    assert len(marked) >= 3
    for block in marked:
        assert [v for t, v in NidLexer().get_tokens(block) if t in Error] == []


def test_each_word_gets_its_role():
    # fails for a lexer that colours variables as plain names, misses 'no change', or takes
    # a symbol named like a definition word (max(X)) for the keyword
    text = "rule grab(X): {Y: on(X, Y)}\n  max(X)\n  -> 0.9: ¬on(X, Y)\n     0.1: no change\n"
    tokens = [(t, v) for t, v in NidLexer().get_tokens(text) if v.strip()]
    role = dict((v, t) for t, v in tokens)
    assert role["rule"] in Keyword.Declaration
    assert role["grab"] in Name.Function and role["max"] in Name.Function
    assert role["X"] in Name.Variable and role["Y"] in Name.Variable
    assert role["->"] in Operator
    assert role["no"] in Name.Constant and role["change"] in Name.Constant
    assert role["¬"] in Keyword
