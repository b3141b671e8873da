"""Configurations whose fields declare their options (cliargs.settings): one spelling from the
flag to the field, one default, the JSON that identifies a run, and changes by path."""

from dataclasses import dataclass

import pytest

from cliargs import ConfigError, Parser, int_list, name_list, positive_int
from cliargs.settings import (
    add_options,
    fixed,
    from_args,
    from_dict,
    identity,
    replaced,
    section,
    setting,
    to_dict,
)


@dataclass(frozen=True)
class Planner:  # another package's settings, taken in with a prefix
    horizon: int = setting(4, type=positive_int, help="planning horizon")
    samples: int = setting(100, type=positive_int, help="sampled sequences")


@dataclass(frozen=True)
class Stage:
    budgets: tuple[int, ...] = setting((5,), type=int_list, help="question budgets")
    kinds: tuple[str, ...] = setting(("a", "b"), type=name_list(("a", "b", "c"), "kinds"),
                                     help="what to compare")
    extra: tuple[str, ...] = setting((), type=name_list(("x", "y"), "extras"), help="extras")
    planner: Planner = section(lambda: Planner(samples=300), prefix="plan")


@dataclass(frozen=True)
class Config:
    name: str = setting(help="required: it has no default")
    steps: int = setting(10, type=positive_int, help="steps")
    quiet: bool = setting(False, help="a switch")
    note: str | None = setting(None, identity=False, help="never changes a result")
    pictures: bool = fixed(True)
    stage: Stage = section(Stage)


def parser() -> Parser:
    p = Parser(prog="test")
    add_options(p, Config)
    return p


def test_each_flag_is_its_field_and_a_section_of_another_package_takes_its_prefix():
    """Catches a flag spelled otherwise than its field (``--stage-budgets`` for ``budgets``),
    a nested settings object whose options lose their prefix (``--horizon`` would clash with
    a planner of the experiment's own), and a default read from the class rather than from
    the section's own default (``samples`` 300 here, not 100)."""
    args = parser().parse_args(["--name", "n", "--budgets", "10,3", "--kinds", "c",
                                "--plan-horizon", "6", "--quiet"])
    config = from_args(Config, args)
    assert config == Config(name="n", quiet=True, stage=Stage(
        budgets=(3, 10), kinds=("c",), planner=Planner(horizon=6, samples=300)))
    assert from_args(Config, parser().parse_args(["--name", "n"])).stage == Stage()
    help_text = parser().format_help()
    assert "--plan-samples PLAN_SAMPLES" in help_text and "(default: 300)" in help_text
    assert "--samples" not in help_text.replace("--plan-samples", "")


def test_a_field_without_default_is_a_required_option_and_bad_values_are_refused(capsys):
    """Catches a required setting that silently takes None, and a list option whose type is
    not applied to its text."""
    with pytest.raises(SystemExit):
        parser().parse_args([])
    assert "the following arguments are required: --name" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        parser().parse_args(["--name", "n", "--kinds", "d"])
    assert "unknown kinds d" in capsys.readouterr().err


def test_an_empty_list_default_parses_to_an_empty_tuple():
    """Catches an empty list default handed to its type as text ("(none given)")."""
    assert from_args(Config, parser().parse_args(["--name", "n"])).stage.extra == ()


def test_the_json_round_trips_and_the_identity_leaves_out_what_changes_no_result():
    """Catches tuples that come back as lists (a resumed run would compare unequal), a
    section that comes back as a dict, and an identity that keeps a field marked
    ``identity=False``."""
    config = Config(name="n", note="mine", stage=Stage(budgets=(3,)))
    data = to_dict(config)
    assert data["stage"]["planner"] == {"horizon": 4, "samples": 300}
    assert data["stage"]["budgets"] == [3]
    assert from_dict(Config, data) == config
    assert "note" not in identity(config) and identity(config)["pictures"] is True
    with pytest.raises(ConfigError, match="unknown settings colour"):
        from_dict(Config, dict(data, colour="red"))


def test_settings_change_by_their_paths():
    """Catches a change applied to the wrong section, and an unknown path accepted."""
    config = replaced(Config(name="n"), {"steps": 3, "stage.planner.horizon": 7,
                                         "stage.kinds": ("a",)})
    assert (config.steps, config.stage.planner.horizon, config.stage.kinds) == (3, 7, ("a",))
    assert config.stage.planner.samples == 300
    with pytest.raises(ConfigError, match="no setting 'stages'"):
        replaced(config, {"stages.kinds": ()})


@dataclass(frozen=True)
class Tuned:
    rate: float = setting(0.5, type=float, help="a rate")
    mode: str = fixed("plain")


@dataclass(frozen=True)
class Holder:
    on: bool = setting(True, help="a switch that is on by default")
    tuned: Tuned = section(lambda: Tuned(mode="tuned"))


def test_a_section_keeps_what_its_default_made_and_a_true_switch_can_be_turned_off():
    """Catches a section rebuilt from its class (the factory's ``mode="tuned"`` lost), and a
    switch that defaults to true taken as an option with a value ("--on False" is truthy)."""
    p = Parser(prog="test")
    add_options(p, Holder())
    assert from_args(Holder, p.parse_args([])) == Holder(on=True, tuned=Tuned(mode="tuned"))
    assert from_args(Holder, p.parse_args(["--no-on", "--rate", "0.2"])) == Holder(
        on=False, tuned=Tuned(rate=0.2, mode="tuned"))


def test_a_setting_that_is_no_text_must_say_how_to_parse_it():
    """Catches an int setting without ``type=`` that parses to the text "5"."""
    @dataclass(frozen=True)
    class Careless:
        n: int = setting(5, help="a count")

    with pytest.raises(TypeError, match="n: a <class 'int'> setting needs a type="):
        add_options(Parser(prog="test"), Careless())


def test_given_values_reach_into_sections():
    """Catches a resolved value (``**{"stage.planner.horizon": 9}``) that is dropped or set
    on the wrong section."""
    config = from_args(Config, parser().parse_args(["--name", "n"]),
                       **{"stage.planner.horizon": 9})
    assert config.stage.planner.horizon == 9 and config.stage.planner.samples == 300
