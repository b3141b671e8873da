"""Grounding a rule set: static atoms prune ground rules without changing the prediction."""

import numpy as np

from prada import Frontier, GroundModel


def test_static_atoms_prune_ground_rules_without_changing_the_prediction(robot, robot_state):
    # catches pruning that drops a ground rule that can apply, or that freezes a predicate a
    # rule changes: every action's predicted marginals stay the same, with fewer rules
    from prada.ground import static_atoms

    static = static_atoms(robot, robot_state)
    assert static and {a.predicate for a in static} <= {"table", "cube", "ball"}
    full = GroundModel(robot, robot_state.sorted_objects())
    pruned = GroundModel(robot, robot_state.sorted_objects(), static=static)
    assert sum(g.n_rules for g in pruned.ground_rules) < sum(g.n_rules for g in full.ground_rules)
    for model in (full, pruned):
        model.frontier = Frontier(model)
    P = full.marginals(robot_state)[None, :]
    for a in full.actions:
        steps = []
        for model in (full, pruned):
            f = model.frontier
            u = f.coverage(model.complete(P))
            steps.append(f.step(P, u, np.array([model.action_index[a]]))[0])
        assert np.allclose(steps[0], steps[1], atol=1e-12), a
    # uncertain static atoms are not constants
    probs = {atom: 1.0 for atom in robot_state.atoms}
    probs[next(iter(static))] = 0.5
    assert static_atoms(robot, probs) is None
