"""libPRADA 1.2 completeness: every symbol type and range, every reward type, its file styles,
and files we write that libPRADA reads. Each test names the wrong implementation it catches."""

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from nidrules import (
    Aggregate,
    Atom,
    AvoidGoal,
    Conjunction,
    Count,
    Declaration,
    Difference,
    FileError,
    Goal,
    Literal,
    MaximizeGoal,
    RewardFunction,
    Signature,
    State,
    TransitiveClosure,
    format_goal,
    libprada,
    parse_document,
)
from nidrules.printer import format_derivation, format_signature

X, Y = "X", "Y"
PRIMITIVES = [Declaration("on", 2), Declaration("inhand", 1), Declaration("block", 1),
              Declaration("size", 1, "function"),
              Declaration("weight", 1, "function", range="reals"),
              Declaration("color", 1, "function", range="integer_set"),
              Declaration("shade", 1, "function", range="integer_set", levels=(0, 2, 4)),
              Declaration("grab", 1, "action"), Declaration("puton", 1, "action")]
DERIVED = [  # every derived type of libPRADA 1.2 (in dependency order)
    Conjunction(Atom("clear", (X,)), "forall", (Y,), (Literal(Atom("on", (Y, X)), False),)),
    Conjunction(Atom("free", ()), "exists", (X,), (Literal(Atom("block", (X,))),
                                                   Literal(Atom("inhand", (X,)), False))),
    TransitiveClosure(Atom("above", (X, Y)), "on"),
    Count(Atom("height", (X,)), (Y,), (Literal(Atom("above", (X, Y))),)),
    Aggregate(Atom("sum_height", ()), "sum", "height"),
    Aggregate(Atom("mean_size", ()), "avg", "size"),
    Aggregate(Atom("tallest", ()), "max", "height"),
    Aggregate(Atom("blocks", ()), "sum", "block"),
    Difference(Atom("rise", (X,)), Atom("size", (Y,)), Atom("size", (X,)),
               (Literal(Atom("on", (X, Y))),)),
    RewardFunction(Atom("bonus", ()), 2.5, (Literal(Atom("block", (X,))),
                                            Literal(Atom("inhand", (X,))))),
]


@st.composite
def domains(draw) -> Signature:
    """A libPRADA domain: the primitives and a dependency-closed subset of DERIVED."""
    chosen = [d for d in DERIVED if draw(st.booleans())]
    names = {d.name for d in chosen}
    needed = Signature({p.name: p for p in PRIMITIVES}, tuple(DERIVED)).needed(names)
    return Signature({p.name: p for p in PRIMITIVES},
                     tuple(d for d in DERIVED if d.name in needed))


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(domains())
def test_libprada_domains_convert_to_ours_and_back_without_loss(signature):
    """libPRADA text -> signature -> our text -> signature -> libPRADA text is the identity.
    Catches a reader that drops a symbol type or a range (integer_set levels, reals), and a
    printer of ours that cannot say one of them."""
    text = libprada.write_symbols(signature)
    read = libprada.read_symbols(text)
    assert read == signature
    ours = format_signature(read) + "\n"
    back = parse_document(ours).signature
    assert back == signature
    assert libprada.write_symbols(back) == text


def test_the_demo_symbol_file_reads():
    """libPRADA's planning demo ends its symbols with a sum (the issue's first failure);
    catches a reader that refuses 'sum' or misreads its head or base."""
    sig = libprada.read_symbols(
        "on 2 primitive binary\ntable 1 primitive binary\n"
        "above 2 transclosure binary  <-- + on\n"
        "height 1 count integers  <-- Num Y  above(X Y)\n"
        "sum_height 0 sum integers <-- Sum height\n")
    assert sig.derived[-1] == Aggregate(Atom("sum_height", ()), "sum", "height")
    tower = State([Atom("on", ("a", "b")), Atom("on", ("b", "t")), Atom("table", ("t",))])
    # height(a) = 2, height(b) = 1, height(t) = 0
    assert sig.view(tower).functions[("sum_height", ())] == 3.0


def test_derived_functions_mean_what_libprada_computes():
    """By hand on one state. Catches: a sum that skips zero-valued atoms' objects (wrong
    average), an average over defined values instead of all argument tuples (libPRADA divides
    by n^arity), a difference with its operands swapped (libPRADA's f(Y)-f(X) for
    'f(X) f(Y)'), a reward function that ignores its body."""
    sig = libprada.read_symbols(
        "on 2 primitive binary\nblock 1 primitive binary\nsize 1 primitive integers\n"
        "total 0 sum integers <-- Sum size\nmean 0 avg reals <-- Avg size\n"
        "top 0 max integers <-- Max size\nblocks 0 sum integers <-- Sum block\n"
        "rise 1 function_difference integers <-- size(X) size(Y) on(X Y)\n"
        "bonus 0 function_reward reals <-- Reward 5  on(X Y) block(Y)\n")
    s = State([Atom("on", ("a", "b")), Atom("block", ("a",))],
              {Atom("size", ("a",)): 1.0, Atom("size", ("b",)): 4.0}, ["a", "b", "t"])
    f = sig.view(s).functions
    assert f[("total", ())] == 5.0 and f[("mean", ())] == pytest.approx(5 / 3)
    assert f[("top", ())] == 4.0 and f[("blocks", ())] == 1.0
    assert f[("rise", ("a",))] == 3.0 and ("rise", ("b",)) not in f  # b is on nothing
    assert f[("bonus", ())] == 0.0  # b is no block
    s2 = State(s.atoms | {Atom("block", ("b",))}, s.functions, s.objects)
    assert sig.view(s2).functions[("bonus", ())] == 5.0


@pytest.mark.parametrize("line, where, message", [
    ("c 1 function_change integers <-- Change size", "s.dat:2:5", "function_change has no "
     "definition in libPRADA 1.2"),
    ("c 1 primitive bits", "s.dat:2:15", "unknown range 'bits'"),
    ("Big 1 primitive binary", "s.dat:2:1", "symbols start with a small letter"),
    ("c 1 count integers <-- Num Y  on(X Y) on(Y X)", "s.dat:2:24", "libPRADA counts one "
     "literal"),
    ("c 1 conjunction binary <-- on(X Q)", "s.dat:2:28", "unknown variable Q"),
    ("[", "s.dat:2:1", "argument type sections are not supported"),
])
def test_symbol_errors_are_placed_on_their_line(line, where, message):
    """Catches errors reported at the file (or line 1) instead of the line and column."""
    with pytest.raises(FileError) as info:
        libprada.read_symbols("on 2 primitive binary\n" + line + "\n", "s.dat")
    assert f"{where}: error: {message}" in info.value.format()


def test_identical_repeated_symbols_are_one_and_conflicting_ones_an_error():
    """libPRADA's Symbol::get returns a symbol given twice identically and halts on a
    different one; catches a reader that refuses both or takes the second silently."""
    sig = libprada.read_symbols("on 2 primitive binary\non 2 primitive binary\n")
    assert list(sig.declarations) == ["on"]
    with pytest.raises(FileError, match="s.dat:2:1: error: on is defined differently at "
                                         "line 1"):
        libprada.read_symbols("on 2 primitive binary\non 3 primitive binary\n", "s.dat")


SYMBOLS = ("on 2 primitive binary\ninhand 1 primitive binary\nblock 1 primitive binary\n"
           "grab 1 action binary\nputon 1 action binary\n"
           "clear 1 conjunction binary <-- All Y  -on(Y X)\n")


def test_rule_files_in_every_style_libprada_reads():
    """Comment lines anywhere, blank lines, tabs, CRLF, '-' for an empty context, digits as
    variables, no noise outcome (the rest is noise), probabilities rounded to three digits
    (libPRADA's own files) and no default rule (libPRADA generates 0.5/0.5). Catches a reader
    that takes a comment for a rule line, that refuses rounded probabilities or that gives a
    missing default rule other probabilities than libPRADA."""
    sig = libprada.read_symbols(SYMBOLS)
    text = ("# learned rules\r\n#rules = 2\r\n\r\nACTION:\r\n# the action\r\n\tgrab(0)\r\n"
            "CONTEXT:\r\n  block(0) clear(0) on(0 1)\r\nOUTCOMES:\r\n  0.333 inhand(0) -on(0 1)\r\n"
            "  0.333 <no-change>\r\n  0.333 <noise>\r\n\r\n"
            "ACTION:\n  puton(X)\nCONTEXT:\n  -\nOUTCOMES:\n  0.7 -inhand(X)\n")
    rules = libprada.read_rules(text, "r.dat", sig)
    grab, puton = rules.rules
    assert str(grab.action) == "grab(X)" and str(grab.context[2]) == "on(X, Y)"
    assert sum(o.probability for o in grab.outcomes) + grab.noise == pytest.approx(1.0)
    assert grab.noise == pytest.approx(0.334)
    assert puton.context == () and puton.noise == pytest.approx(0.3)
    assert rules.default.outcomes[0].probability == 0.5 and rules.default.noise == 0.5


def test_written_rules_are_what_libprada_reads():
    """The two reasons libPRADA halted on our files: negative literals among positive ones
    and objects numbered below 10. Catches a writer with either fault."""
    from nidrules import parse_rules

    rs = parse_rules("predicates: on/2, inhand/1, block/1\nactions: grab/1\n"
                     "rule grab(X) not inhand(X), on(X, Y), not block(Y), block(X) "
                     "-> 0.9: inhand(X)\n   0.1: noise\n")
    context = libprada.write_rules(rs).split("CONTEXT:\n")[-1].splitlines()[0]
    assert context == "  on(X Y) block(X) -inhand(X) -block(Y)"
    state = State([Atom("on", (str(i), str(i + 1))) for i in range(1, 8)])
    line = libprada.write_state(state).splitlines()[-1]
    assert min(int(n) for n in line.replace("on(", " ").replace(")", " ").split()) == 60
    with pytest.raises(ValueError, match="libPRADA refuses the deictic variable Y"):
        libprada.write_rules(parse_rules("rule grab(X) not on(X, Y) -> 1: no change"))
    with pytest.raises(ValueError, match="libPRADA has no '!='"):
        libprada.write_rules(parse_rules("functions: size/1\nactions: grab/1\n"
                                         "rule grab(X) size(X) != 1 -> 1: no change"))


def test_many_objects_are_numbered_from_10_and_too_many_are_refused():
    """Catches a numbering that runs past libPRADA's 99 or starts below 10."""
    state = State([Atom("block", (f"o{i}",)) for i in range(60)])
    ids = [int(a.split("(")[1].rstrip(")")) for a in
           libprada.write_state(state).splitlines()[-1].split()]
    assert min(ids) == 10 and max(ids) == 69
    with pytest.raises(ValueError, match="too many"):
        libprada.write_state(State([Atom("block", (f"o{i}",)) for i in range(91)]))


def test_states_with_function_values_and_object_lists():
    """libPRADA's state with values (size(65)=1) and its optional object list: catches a
    reader that drops objects no atom names, or takes a second line libPRADA ignores."""
    sig = libprada.read_symbols("on 2 primitive binary\nsize 1 primitive integers\n")
    s = libprada.read_state("[60 61 62] on(60 61) size(61)=2\n", signature=sig)
    assert s.objects == {"60", "61", "62"} and s.functions[Atom("size", ("61",))] == 2.0
    with pytest.raises(FileError, match="st.dat:2:1: error: a libPRADA state is one line"):
        libprada.read_state("on(60 61)\non(61 60)\n", "st.dat", sig)


def test_both_data_forms():
    """read_SASAS and read_SAS_SAS (rewards, trailing comments after actions): catches a
    reader that takes a reward line for a state or a transition's post-state for an action."""
    sig = libprada.read_symbols(SYMBOLS)
    sasas = libprada.read_data("block(60) on(60 61)\ngrab(60)\nblock(60) inhand(60)\n",
                               signature=sig)
    sas_sas = libprada.read_data(
        "#0\nblock(60) on(60 61)\ngrab(60)  # pick it\nblock(60) inhand(60)\n-0.01\n\n"
        "#1\nblock(60) inhand(60)\nputon(61)\nblock(60) on(60 61)\n1.0\n", signature=sig)
    assert sasas.transitions() == sas_sas.transitions()[:1]
    assert [str(t.action) for t in sas_sas.transitions()] == ["grab(60)", "puton(61)"]
    again = libprada.read_data(libprada.write_data(sas_sas), signature=sig)
    assert again.transitions() == sas_sas.transitions()


OBJECTS = ["a", "b", "t"]


@st.composite
def goals(draw):
    """One reward of every libPRADA type, or a conjunction of some."""
    def literal():
        return Literal(Atom("on", tuple(draw(st.permutations(OBJECTS))[:2])), draw(st.booleans()))

    kinds = draw(st.lists(st.sampled_from(["all", "any", "maximize", "avoid"]), min_size=1,
                          max_size=3))
    out = []
    for kind in kinds:
        if kind == "maximize":
            out.append(MaximizeGoal(Atom("sum_height", ())))
        elif kind == "avoid":
            out.append(AvoidGoal(tuple(State([Atom("on", ("a", "b"))] if draw(st.booleans())
                                             else [], {}) for _ in range(draw(
                                                 st.integers(1, 2))))))
        else:
            items = tuple(dict.fromkeys(literal() for _ in range(draw(st.integers(1, 3)))))
            if kind == "all":  # a literal beside its negation can never hold: refused
                items = tuple(x for k, x in enumerate(items) if x.negate() not in items[:k])
            out.append(Goal(items, kind))
    return out


@settings(max_examples=60, suppress_health_check=[HealthCheck.too_slow])
@given(goals())
def test_rewards_round_trip_through_libprada_and_ours(gs):
    """Every reward type, alone or in a conjunction, comes back from libPRADA's file and from
    ours. Catches a reader that loses a literal's sign, a type, or a conjunction's parts."""
    sig = libprada.read_symbols("on 2 primitive binary\nheight 1 count integers <-- Num Y  "
                                "on(X Y)\nsum_height 0 sum integers <-- Sum height\n")
    text = libprada.write_reward(gs, OBJECTS)
    back = libprada.read_reward(text, "reward.dat", sig)
    assert [_plain(g) for g in back] == [_plain(g) for g in gs]
    ours = parse_document(format_goal(gs), signature=sig).goals
    assert [_plain(g) for g in ours] == [_plain(g) for g in gs]


def _plain(goal):
    """A goal compared by meaning: avoided states by their atoms and values."""
    if isinstance(goal, AvoidGoal):
        return ("avoid", tuple((s.atoms, tuple(sorted(s.functions.items())))
                               for s in goal.states))
    return goal


def test_reward_files_as_libprada_writes_and_reads_them():
    """Type 1 with libPRADA's count line, 2 with its trailing type line, 3 with its repeated
    type, 4 (one of), and the type-0 literal on the type's line. Catches a reader that takes
    the writer's extra lines for literals."""
    sig = libprada.read_symbols("on 2 primitive binary\ntotal 0 sum integers <-- Sum on\n")
    (g,) = libprada.read_reward("1\n# LiteralListReward\n2\non(60 61)\n-on(61 60)\n", "r", sig)
    assert g == Goal((Literal(Atom("on", ("60", "61"))),
                      Literal(Atom("on", ("61", "60")), False)))
    assert libprada.read_reward("2\n# MaximizeReward\ntotal()=1\n2\n", "r", sig) == [
        MaximizeGoal(Atom("total", ()))]
    (avoid,) = libprada.read_reward("3\n3\non(60 61)\n--\n", "r", sig)
    assert [s.atoms for s in avoid.states] == [{Atom("on", ("60", "61"))}, frozenset()]
    (any_of,) = libprada.read_reward("4\n2\non(60 61)\non(61 60)\n", "r", sig)
    assert any_of.kind == "any" and len(any_of.items) == 2
    assert libprada.read_reward("0 on(60 61)\n", "r", sig)[0].items[0].positive
    with pytest.raises(FileError, match="r:1:1: error: expected a reward type"):
        libprada.read_reward("7\non(60 61)\n", "r", sig)
    with pytest.raises(ValueError, match="no reward that counts"):
        libprada.write_reward([Goal((Literal(Atom("on", ("a", "b"))),), "sum")], OBJECTS)


def test_every_derived_type_prints_in_our_language():
    """Catches a printer that writes a derived symbol our parser reads differently."""
    sig = Signature({p.name: p for p in PRIMITIVES}, tuple(DERIVED))
    for d in DERIVED:
        text = format_signature(sig) + "\n"
        assert format_derivation(d) in text
    assert parse_document(format_signature(sig) + "\n").signature == sig
