"""Run 0's film: the hand moving, and captions that say what each step did."""

import numpy as np

from nidrules import parse_rules
from symground.cleanup.domain import signature
from symground.cleanup.perception import Perception
from symground.cleanup.stages import clean_up
from symground.experiments.cleanup.film import EpisodeFilm
from tests.cleanup_cases import KNOWN_SCATTERED, RULES
from worlds.hand import HandParams, ManipulationWorld


def test_the_film_shows_the_hand_moving_and_says_what_each_step_did():
    """Catches a GIF of stills only (no frames while the hand travels) and captions that say
    "failed" when the robot believes it is done."""
    from symground.cleanup.stages import outcome_caption

    rules = parse_rules(RULES, signature=signature())
    film = EpisodeFilm()
    with ManipulationWorld(np.random.default_rng(0), HandParams(slip_probability=0.0,
                                                                ball_slip_extra=0.0)) as world:
        rows = clean_up(world, KNOWN_SCATTERED, rules, Perception.oracle(), 5,
                        np.random.default_rng(0), observer=film)
    assert len(film.stills) == 6 and len(film.frames) == len(film.seconds)
    moving = [s for s in film.seconds if s == film.shown]
    assert len(moving) > 10 * sum(r["action"] != "" for r in rows)  # >= 5 fps while acting
    assert rows[-1]["action"] == "" and rows[-1]["tidy"] == 2
    assert outcome_caption(rows[-1]) == "5. nothing left to do\n(believes 2 tidy): 2 tidy"
    assert outcome_caption(dict(rows[-1], believed=1)).startswith(
        "5. no rewarding plan found\n(believes 1 tidy)")
    assert outcome_caption(rows[0]) == f"1. {rows[0]['action']}\nok: 0 tidy"
