"""Pass 2 of reading the rule language: items with positions to checked values.

The signature is resolved first (:mod:`.declarations`: declared in the file's header, or
inferred from use when a file has no header; declarations given from elsewhere, e.g. a
domain file, count as the file's own), then every item is checked against it
(:mod:`.items`: rules, states, actions, goals) and the immutable values of a
:class:`Document` are built (:mod:`.document`). Every check shares the file's diagnostics
(:mod:`.report`) and the terms, atoms and literals as written (:mod:`.terms`). Every problem
is collected, so a file's errors are reported at once.
"""

from .document import Document, ItemComments, check_document
from .items import check_action

__all__ = ["Document", "ItemComments", "check_action", "check_document"]
