"""libPRADA 1.2's reward files: the reward type's number, then its content.

====  ==========================  ============================================================
type  libPRADA's reward           content
====  ==========================  ============================================================
0     a literal                   one literal (``on(66 69)``, ``-inhand(66)``)
1     a literal list              literals, one a line (after an optional count line, which
                                  libPRADA writes and its own reader does not take)
2     maximize a function         a function atom (``sum_height()``, ``=value`` ignored)
3     not these states            state lines (after libPRADA's written ``3`` line)
4     one of a literal list       a count line and literals, one a line
5     a conjunction of rewards    blocks of a type line, a count line and that many lines
====  ==========================  ============================================================

libPRADA 1.2 reads types 0 and 1 (its reader does not implement 2 and stops on 3, 4 and 5);
files of types 2 to 5 are written as its writers write them, and type 5 (which it cannot
write) in the block form above. Rewards read as our goals (:mod:`nidrules.goals`): a list of
goals, several for a conjunction.
"""

from __future__ import annotations

from cliargs import ConfigError, Diagnostic, FileError

from ..goals import AnyGoal, AvoidGoal, Goal, MaximizeGoal
from ..logic import Comparison, Literal, State
from ..signature import Signature
from .common import Reader, numbering, objects_comment, write_atom, write_items
from .states import _StateReader, state_line

TYPES = {0: "a literal", 1: "a literal list", 2: "maximize a function",
         3: "not these states", 4: "one of a literal list", 5: "a conjunction of rewards"}


class _RewardReader(_StateReader):
    def goal(self, kind: int, lines: list[tuple[int, str]], signature: Signature | None,
             at: int) -> AnyGoal | None:
        """The goal of one reward's content lines (``at``: the type's line, for messages);
        ``None`` when a line is wrong."""
        n0 = len(self.errors)
        goal = self._goal(kind, lines, signature, at)
        return goal if len(self.errors) == n0 else None

    def _goal(self, kind: int, lines: list[tuple[int, str]], signature: Signature | None,
              at: int) -> AnyGoal | None:
        if kind == 3:
            if lines and lines[0][1].strip() == "3":
                lines = lines[1:]  # libPRADA's writer repeats the type
            states = [self.state(n, line, signature) for n, line in lines]
            if self.errors:
                return None
            return AvoidGoal(tuple(State(a, f) for a, f, _ in states))
        if kind in (1, 4) and lines and lines[0][1].strip().isdigit():
            count = int(lines[0][1])
            lines = lines[1:]
            if count != len(lines):
                self.error(at, 1, f"the reward announces {count} literals and lists "
                                  f"{len(lines)}")
        if kind == 2 and len(lines) > 1 and lines[-1][1].strip() == "2":
            lines = lines[:-1]  # libPRADA's writer repeats the type
        tokens = [(n, t) for n, line in lines for t in self.literals(n, line, True)]
        if kind == 2:
            if len(tokens) != 1:
                self.error(at, 1, f"reward type 2 maximizes one function, found "
                                  f"{len(tokens)} literals")
                return None
            n, token = tokens[0]
            atom = token.item.function if isinstance(token.item, Comparison) else token.item.atom
            self.check(n, token.column, atom.predicate, len(atom.args), "function", signature)
            return None if self.errors else MaximizeGoal(atom)
        if kind == 0 and len(tokens) != 1:
            self.error(at, 1, f"reward type 0 takes one literal, found {len(tokens)}")
        if not tokens:
            self.error(at, 1, "the reward names no literal")
        for n, t in tokens:
            atom = t.item.atom if isinstance(t.item, Literal) else t.item.function
            kind_of = "predicate" if isinstance(t.item, Literal) else "function"
            self.check(n, t.column, atom.predicate, len(atom.args), kind_of, signature)
        if self.errors:
            return None
        return Goal(tuple(t.item for _, t in tokens), "any" if kind == 4 else "all")

    def check(self, n: int, column: int, name: str, arity: int, kind: str,
              signature: Signature | None) -> None:
        if signature is None:
            return
        decl = signature.symbol(name)
        if decl is None:
            self.error(n, column, f"undeclared {kind} {name}")
        elif decl.kind != kind or decl.arity != arity:
            self.error(n, column, f"{name} is a {decl.kind} of {decl.arity} arguments")


def _type(reader: Reader, n: int, word: str) -> int | None:
    if not word.isdigit() or int(word) not in TYPES:
        types = ", ".join(f"{k} {v}" for k, v in TYPES.items())
        reader.error(n, 1, f"expected a reward type ({types}), found '{word}'")
        return None
    return int(word)


def read_reward(text: str, path: str = "reward.dat",
                signature: Signature | None = None) -> list[AnyGoal]:
    """A libPRADA reward file as goals (several for a conjunction of rewards)."""
    reader = _RewardReader(text, path)
    lines = list(reader.lines())
    if not lines:
        raise FileError([Diagnostic(path, 0, 0, "the reward file is empty")])
    n, first = lines[0]
    word, _, rest = first.strip().partition(" ")
    kind = _type(reader, n, word)
    reader.raise_errors()
    body = ([(n, " " * (len(first) - len(rest)) + rest)] if rest.strip() else []) + lines[1:]
    if kind != 5:
        goals = [reader.goal(kind, body, signature, n)]
    else:
        goals = []
        i = 0
        while i < len(body):
            m, line = body[i]
            part = _type(reader, m, line.strip())
            count_line = body[i + 1] if i + 1 < len(body) else (m, "")
            if part is None or not count_line[1].strip().isdigit():
                reader.error(count_line[0], 1, "a conjunction's reward is its type, a count "
                                               "line and that many lines")
                break
            count = int(count_line[1])
            goals.append(reader.goal(part, body[i + 2:i + 2 + count], signature, m))
            i += 2 + count
    reader.raise_errors()
    return goals


# ---- writing ---------------------------------------------------------------------------------


def write_reward(goals: list[AnyGoal], objects) -> str:
    """A libPRADA reward file for goals over ``objects`` (numbered as their state's)."""
    mapping = numbering(objects)
    blocks = [_block(g, mapping) for g in goals]
    if len(blocks) == 1:
        kind, lines = blocks[0]
        body = [str(kind)] + ([str(len(lines))] if kind == 4 else []) + lines
    else:
        body = ["5"] + [line for kind, lines in blocks
                        for line in [str(kind), str(len(lines)), *lines]]
    return "\n".join(objects_comment(mapping) + body) + "\n"


def _block(goal: AnyGoal, mapping) -> tuple[int, list[str]]:
    if isinstance(goal, MaximizeGoal):
        return 2, [write_atom(goal.function, mapping)]
    if isinstance(goal, AvoidGoal):
        return 3, [state_line(s, mapping) for s in goal.states]
    if goal.kind == "sum":
        raise ConfigError("libPRADA has no reward that counts the literals that hold; define "
                         "a count or a sum symbol and maximize it (goal maximize: ...)")
    lines = [write_items((i,), mapping) for i in goal.items]
    if goal.kind == "any":
        return 4, lines
    return (0 if len(lines) == 1 else 1), lines
