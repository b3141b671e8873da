"""The cleanup's configuration: one frozen dataclass of four sections (the symbol of stage 1,
the experience of stage 2, the rule learner, the planner of stage 3), each setting with its
flag, default and help in one place (:mod:`cliargs.settings`), and the conditions it
compares."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import NamedTuple

from cliargs import (
    ConfigError,
    int_list,
    name_list,
    number,
    plural,
    positive_float,
    positive_int,
    probability,
)
from cliargs.settings import fixed, section, setting
from nidrules.outcome_learning import CRITERIA
from prada.exploration import EXPLORATIONS, RexSettings

from ...cleanup.domain import DISCOUNT
from ...cleanup.perception import COLOURS
from ...cleanup.stages import (
    EXPLORER_ALPHA,
    QUESTION_GROUNDINGS,
    STAGE2_ALPHA,
    STARTS,
    PlannerSettings,
)
from ...grounding.features import FEATURE_SETS

# beside stage 1's groundings: a symbol a person taught (python -m symground teach), which
# the run takes as it is (its session, answers and the symbol itself)
GROUNDINGS = (*QUESTION_GROUNDINGS, "taught")
QUESTIONLESS = ("oracle", "taught")  # groundings that ask no questions in a run
MAX_OBJECTS = 6  # balls and boxes that fit on the table beside the trays
# what a condition with a learned symbol may take from the oracle instead, one stage at a time
ABLATIONS = ("oracle-rules", "oracle-state")


@dataclass(frozen=True)
class SymbolSettings:
    """Stage 1: how ``inside(X, T)`` is grounded, from how many questions about which
    scenes."""

    grounding: tuple[str, ...] = setting(
        ("active", "passive", "oracle"), type=name_list(GROUNDINGS, "groundings"),
        help="groundings of inside to compare: active (the global criterion, Eq. 5.4), "
             "active-local (the thesis's local criterion, Eq. 5.5), passive (random "
             "questions), oracle, active-built and passive-built (the robot builds each "
             "question's scene first), taught (the symbol a person taught, --taught)")
    questions: tuple[int, ...] = setting((5,), type=int_list, help="question budgets Q")
    features: str = setting(
        "mirrored-pairs", choices=FEATURE_SETS,
        help="what the symbol sees of an object and a tray: objects-pairs (both objects' "
             "features and the pair's), pairs (the pair's: Sec. 5.6.1's relation features), "
             "mirrored-pairs (the pair's, the horizontal offset in absolute value)")
    pool: int = setting(60, type=positive_int, help="scenes of the question pool")
    test: int = setting(40, type=positive_int, help="held-out scenes measuring the symbol")
    taught: str | None = setting(
        None, metavar="DIR", identity=False,
        help="with --grounding taught: the session folder of 'python -m symground teach "
             "--symbol inside' whose symbol the robot perceives with")
    # the taught symbol itself (its answers and GroundedSymbol.to_dict()): runs resume only
    # with the same symbol, wherever its session's folder is
    taught_symbol: dict | None = fixed(None)

    def __post_init__(self) -> None:
        if "taught" in self.grounding and self.taught_symbol is None:
            raise ConfigError("--grounding taught needs --taught DIR, a teaching session of "
                              "inside")
        if "taught" not in self.grounding and self.taught is not None:
            raise ConfigError("--taught is for --grounding taught")

    @property
    def asks(self) -> bool:
        """Whether some grounding asks questions about the pool (the oracle needs none)."""
        return any(g != "oracle" for g in self.grounding)


# every change surprises the default rule: the perceived changes of the physical world are not
# noise outcomes (docs/RESULTS.md)
CLEANUP_REX = RexSettings(surprise_level=1.0)


@dataclass(frozen=True)
class ExperienceSettings:
    """Stage 2: the primitives the robot explores with, in episodes from fresh scenes, and
    the held-out primitives its rules are measured on."""

    exploration: tuple[str, ...] = setting(
        ("random",), type=name_list(EXPLORATIONS, "explorations"),
        help="explorations of stage 2 to compare, each for every grounding on the same seeds: "
             "random (random primitives), rex (relational E3: direct and planned exploration "
             "of unknown rule contexts, else the least known action; prada.exploration)")
    explore: int = setting(100, type=positive_int, help="exploration primitives of stage 2")
    rex_explore: int | None = setting(
        None, type=positive_int,
        help="rex's primitives of stage 2 (default: --explore), to compare rex with fewer "
             "primitives against random ones")
    episode: int = setting(5, type=positive_int,
                           help="primitives per exploration episode, each from a fresh scene")
    scenes: int | None = setting(
        None, type=positive_int,
        help="distinct start scenes of stage 2, taken in turn (default: one per episode, "
             "explore / episode)")
    start_in_tray: float = setting(
        0.25, type=probability,
        help="stage 2's start scenes: probability that an object starts in a tray")
    start_held: float = setting(
        0.25, type=probability,
        help="stage 2's start scenes: probability that one object starts in the hand")
    heldout: int = setting(20, type=positive_int,
                           help="further random primitives measuring the learned rules")
    rex_alpha: float = setting(
        EXPLORER_ALPHA, type=positive_float,
        help="rex: the penalty per literal of the rules it relearns while it explores (stage "
             "2's rules, learned from the whole exploration, use --alpha)")
    rex: RexSettings = section(lambda: CLEANUP_REX, prefix="rex")

    def __post_init__(self) -> None:
        if "rex" not in self.exploration:
            unused = [flag for flag, given in (
                ("--rex-explore", self.rex_explore is not None),
                ("--rex-alpha", self.rex_alpha != EXPLORER_ALPHA)) if given]
            unused += [f"--rex-{f.name.replace('_', '-')}" for f in fields(RexSettings)
                       if getattr(self.rex, f.name) != getattr(CLEANUP_REX, f.name)]
            if unused:
                raise ConfigError(f"{', '.join(unused)}: for --exploration rex (the "
                                  f"explorations are {', '.join(self.exploration)})")
        budgets = {("--rex-explore" if e == "rex" and self.rex_explore else "--explore",
                    self.budget(e)) for e in self.exploration}
        for flag, budget in sorted(budgets):
            episodes = math.ceil(budget / self.episode)
            if self.scenes is not None and self.scenes > episodes:
                raise ConfigError(f"--scenes {self.scenes} is more than the "
                                  f"{plural(episodes, 'episode')} of stage 2 ({flag} {budget} / "
                                  f"--episode {self.episode}): each episode starts from one "
                                  "scene")

    def budget(self, exploration: str) -> int:
        """Stage 2's primitives for an exploration: ``rex_explore`` for rex when given (to
        compare rex with fewer primitives against random with ``explore``), else
        ``explore``."""
        if exploration == "rex" and self.rex_explore:
            return self.rex_explore
        return self.explore

    def shape(self, primitives: int, one_scene_each: bool = False) -> tuple[int, int]:
        """(episodes, distinct start scenes) of ``primitives`` exploration primitives
        (``one_scene_each``: a fresh scene per episode, as the held-out primitives take)."""
        episodes = math.ceil(primitives / self.episode)
        return episodes, (None if one_scene_each else self.scenes) or episodes


@dataclass(frozen=True)
class LearnerSettings:
    """Stage 2's rule learner (``nidrules.learning``)."""

    alpha: float = setting(STAGE2_ALPHA, type=positive_float,
                           help="the rule learner's penalty per literal in stage 2 (libPRADA's "
                                "default is 0.5; see learn_model)")
    criterion: str = setting("likelihood", choices=CRITERIA,
                             help="the rule learner's score of stage 2: Pasula's likelihood, "
                                  "or the leave-one-out likelihood (nidrules.learning)")


@dataclass(frozen=True)
class CleanupConfig:
    """Everything that decides a cleanup run's results: the world (objects, colours), the
    stages' sections, and stage 3's steps, starts and discount."""

    objects: int = setting(3, type=number(int, 1, MAX_OBJECTS),
                           help="balls and boxes on the table")
    colours: str = setting("trays", choices=COLOURS,
                           help="whose colours the robot's symbolic state carries: all "
                                "objects', or the trays' only (the task is colour-free)")
    steps: int = setting(10, type=positive_int, help="planned primitives of stage 3")
    start: tuple[str, ...] = setting(
        ("state",), type=name_list(STARTS, "starts"),
        help="what PRADA plans from: state (thresholded), probabilities, or both")
    ablation: tuple[str, ...] = setting(
        (), type=name_list(ABLATIONS, "ablations"),
        help="also run every condition with a learned symbol with rules learned from the "
             "oracle's percepts of the same exploration (oracle-rules: what the misperceived "
             "transitions cost stage 2) or planning from the oracle's state (oracle-state: "
             "what perceiving through the symbol costs stage 3), each a condition of its own")
    discount: float = fixed(DISCOUNT)
    pictures: bool = fixed(True)  # run 0's episode pictures and films
    symbol: SymbolSettings = section(SymbolSettings)
    experience: ExperienceSettings = section(ExperienceSettings)
    learner: LearnerSettings = section(LearnerSettings)
    planner: PlannerSettings = section(PlannerSettings)

    def conditions(self, ablations: bool = True) -> list[Condition]:
        """Every exploration for every (grounding, questions) pair, each (with ``ablations``)
        followed by its ablations when it perceives through a learned symbol; the oracle and
        taught groundings ask no questions."""
        groundings = self.symbol.grounding
        pairs = [(g, q) for g in groundings if g not in QUESTIONLESS
                 for q in self.symbol.questions]
        pairs += [(g, None) for g in QUESTIONLESS if g in groundings]
        out = []
        for e in self.experience.exploration:
            for g, q in pairs:
                out.append(Condition(g, q, e))
                if ablations and g != "oracle":
                    out += [Condition(g, q, e, a) for a in self.ablation]
        return out

    def most_return(self) -> float:
        """The largest possible return: every object tidy from the first step on."""
        return self.objects * sum(self.discount ** t for t in range(self.steps))


class Condition(NamedTuple):
    """A grounding of ``inside``, its question budget (``None``: the oracle and a taught
    symbol ask none), the exploration of stage 2, and an ablation (``""``: none)."""

    grounding: str
    questions: int | None
    exploration: str = "random"
    ablation: str = ""

    @property
    def name(self) -> str:
        """``active Q=5``, ``oracle``; another exploration than random, and an ablation, are
        named after them (``oracle rex``, ``active Q=5 oracle-rules``)."""
        return condition_name(*self)

    @property
    def ablated(self) -> Condition:
        """The condition without its ablation."""
        return self._replace(ablation="")


def condition_name(grounding: str, questions: int | None, exploration: str = "random",
                   ablation: str = "") -> str:
    """The name of a condition (:attr:`Condition.name`)."""
    name = grounding if questions is None else f"{grounding} Q={questions}"
    name = name if exploration == "random" else f"{name} {exploration}"
    return f"{name} {ablation}" if ablation else name
