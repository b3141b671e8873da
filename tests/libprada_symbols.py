"""libPRADA symbols that the tests of its files share: a blocks domain's ``symbols.dat``, and
every primitive range and derived type of libPRADA 1.2."""

from nidrules import (
    Aggregate,
    Atom,
    Conjunction,
    Count,
    Declaration,
    Difference,
    Literal,
    RewardFunction,
    TransitiveClosure,
)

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

SYMBOLS = ("on 2 primitive binary\ninhand 1 primitive binary\nblock 1 primitive binary\n"
           "grab 1 action binary\nputon 1 action binary\n"
           "clear 1 conjunction binary <-- All Y  -on(Y X)\n")
