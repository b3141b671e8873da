"""docs/RESULTS.md opens with a table of the headline figures, each row linking to its section
further down. These tests catch the change that rots it silently: a heading renamed, merged or
removed (or a link typed with the heading's punctuation left in) while the table still points
at the old anchor, which GitHub renders as a link that goes nowhere; and a row whose command
names a module that no longer exists."""

import importlib.util
import re
from pathlib import Path

RESULTS = Path(__file__).parents[1] / "docs" / "RESULTS.md"
LINK = re.compile(r"\]\(#([^)]*)\)")
MODULE = re.compile(r"python -m ([A-Za-z_][\w.]*)")


def github_anchor(heading: str) -> str:
    """The anchor GitHub gives a heading: its text without inline markup, lowercased, every
    character but letters, digits, spaces, hyphens and underscores dropped, each space a
    hyphen."""
    text = heading.replace("`", "").replace("*", "").strip().lower()
    text = "".join(c for c in text if c.isalnum() or c in " -_")
    return text.replace(" ", "-")


def anchors(markdown: str) -> set[str]:
    """Every heading's anchor, outside fenced code; a repeated one gets GitHub's -1, -2."""
    found, seen, fenced = set(), {}, False
    for line in markdown.splitlines():
        if line.lstrip().startswith("```"):
            fenced = not fenced
            continue
        heading = re.match(r"#{1,6}\s+(.*?)\s*#*\s*$", line)
        if fenced or not heading:
            continue
        anchor = github_anchor(heading.group(1))
        n = seen.get(anchor, 0)
        seen[anchor] = n + 1
        found.add(anchor if n == 0 else f"{anchor}-{n}")
    return found


def headline_rows(markdown: str) -> list[str]:
    """The rows of the table the file opens with (before its first section)."""
    top = markdown.split("\n## ", 1)[0]
    rows = [line for line in top.splitlines() if line.startswith("|")]
    return rows[2:]  # past the header and its rule


def test_github_anchor_as_github_renders_it():
    assert github_anchor("A taught `inside` in the cleanup (issue 25)") == \
        "a-taught-inside-in-the-cleanup-issue-25"
    assert github_anchor("Joint dependency exploration (issues 8 and 16, thesis Sec. "
                         "6.4.2-6.4.3, Fig. 6.9)") == \
        "joint-dependency-exploration-issues-8-and-16-thesis-sec-642-643-fig-69"
    assert anchors("## claims\n```\n# not a heading\n```\n### claims\n") == \
        {"claims", "claims-1"}


def test_every_headline_row_links_to_a_heading_of_the_file():
    text = RESULTS.read_text(encoding="utf-8")
    rows = headline_rows(text)
    assert len(rows) >= 15, "the headline table is missing or lost its rows"
    targets = anchors(text)
    for row in rows:
        links = LINK.findall(row)
        assert links, f"a headline row links to no section: {row[:80]}"
        for link in links:
            assert link in targets, f"the headline links to #{link}, which no heading has"


def test_every_headline_command_names_a_module_that_exists():
    for row in headline_rows(RESULTS.read_text(encoding="utf-8")):
        for module in MODULE.findall(row):
            assert importlib.util.find_spec(module) is not None, \
                f"a headline command runs {module}, which does not exist"
