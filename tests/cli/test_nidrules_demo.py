"""``python -m nidrules demo``: which outcomes are noise."""

from nidrules.cli import main


def test_the_demo_says_which_outcomes_are_noise(capsys):
    """Catches 'P = 1e-11: inhand(d)' printed as if a rule's outcome led there."""
    import re

    assert main(["demo", "--steps", "40", "--seed", "0"]) == 0
    steps = [line for line in capsys.readouterr().out.splitlines()
             if re.match(r"\s*\d+\. ", line)]
    assert len(steps) == 40
    probabilities = [float(re.search(r"P = (\S+):", line).group(1)) for line in steps]
    noise = [p for p, line in zip(probabilities, steps, strict=True) if "(noise" in line]
    assert noise and all(p < 1e-9 for p in noise)
    assert all("(noise" in line for p, line in zip(probabilities, steps, strict=True)
               if p < 1e-9)
