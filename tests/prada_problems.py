"""Planning problems that several PRADA tests share: pushing blocks until they are done
(libPRADA's plan values by hand), and the shipped tower domain."""

from nidrules.examples import example_path

PUSH = """predicates: done/1
actions: push/1
rule push(X) not done(X) -> 0.5: done(X)
                            0.5: no change
"""

TOWER = example_path("tower.nid").read_text()
