"""Reading back what a conversion wrote."""

from nidrules import parse_document


def load_text(text: str):
    return parse_document(text, "<converted>")
