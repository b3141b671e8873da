"""``python -m nidrules lsp``: a language server (pygls) for ``.nid`` files over stdio.

Diagnostics as you type (the messages and positions of ``check``), formatting (``fmt``),
hover on a symbol (its declaration, or a derived symbol's definition), go to the definition
of a derived symbol (or a declaration), completion of declared symbols and keywords. The
client may pass ``{"domain": "rules.nid"}`` as initialization options: the file whose
declarations state, data and goal files are read against, as ``check --domain``.
"""

from __future__ import annotations

from lsprotocol import types as lsp
from pygls.lsp.server import LanguageServer
from pygls.uris import to_fs_path

from cliargs import Diagnostic

from . import analysis

server = LanguageServer("nidrules", "0.1.0")
SETTINGS: dict[str, str | None] = {"domain": None}


def _path(uri: str) -> str:
    return to_fs_path(uri) or uri


def _range(d: Diagnostic) -> lsp.Range:
    line, col = max(d.line - 1, 0), max(d.column - 1, 0)
    return lsp.Range(lsp.Position(line, col), lsp.Position(line, col + 1))


def _publish(ls: LanguageServer, uri: str) -> None:
    doc = ls.workspace.get_text_document(uri)
    signature = analysis.domain_signature(SETTINGS["domain"])
    found = analysis.diagnostics(doc.source, _path(uri), signature)
    ls.text_document_publish_diagnostics(lsp.PublishDiagnosticsParams(uri=uri, diagnostics=[
        lsp.Diagnostic(_range(d), d.message, severity=lsp.DiagnosticSeverity.Error,
                       source="nidrules") for d in found]))


@server.feature(lsp.INITIALIZE)
def initialize(ls: LanguageServer, params: lsp.InitializeParams) -> None:
    options = params.initialization_options or {}
    SETTINGS["domain"] = options.get("domain") if isinstance(options, dict) else None


@server.feature(lsp.TEXT_DOCUMENT_DID_OPEN)
def did_open(ls: LanguageServer, params: lsp.DidOpenTextDocumentParams) -> None:
    _publish(ls, params.text_document.uri)


@server.feature(lsp.TEXT_DOCUMENT_DID_CHANGE)
def did_change(ls: LanguageServer, params: lsp.DidChangeTextDocumentParams) -> None:
    _publish(ls, params.text_document.uri)


@server.feature(lsp.TEXT_DOCUMENT_FORMATTING)
def formatting(ls: LanguageServer, params: lsp.DocumentFormattingParams):
    doc = ls.workspace.get_text_document(params.text_document.uri)
    signature = analysis.domain_signature(SETTINGS["domain"])
    canonical = analysis.formatted(doc.source, _path(doc.uri), signature)
    if canonical is None or canonical == doc.source:
        return []
    end = lsp.Position(len(doc.lines), 0)
    return [lsp.TextEdit(lsp.Range(lsp.Position(0, 0), end), canonical)]


def _symbol_at(ls: LanguageServer, params) -> analysis.Symbol | None:
    doc = ls.workspace.get_text_document(params.text_document.uri)
    word = analysis.word_at(doc.source, params.position.line + 1,
                            params.position.character + 1)
    if word is None:
        return None
    return analysis.known_symbols(doc.source, _path(doc.uri), SETTINGS["domain"]).get(word)


@server.feature(lsp.TEXT_DOCUMENT_HOVER)
def hover(ls: LanguageServer, params: lsp.HoverParams) -> lsp.Hover | None:
    symbol = _symbol_at(ls, params)
    if symbol is None:
        return None
    return lsp.Hover(lsp.MarkupContent(lsp.MarkupKind.Markdown,
                                       f"```nid\n{symbol.text}\n```"))


@server.feature(lsp.TEXT_DOCUMENT_DEFINITION)
def definition(ls: LanguageServer, params: lsp.DefinitionParams) -> lsp.Location | None:
    symbol = _symbol_at(ls, params)
    if symbol is None:
        return None
    start = lsp.Position(symbol.line - 1, symbol.column - 1)
    end = lsp.Position(symbol.line - 1, symbol.column - 1 + len(symbol.name))
    uri = (params.text_document.uri if symbol.path == _path(params.text_document.uri)
           else f"file://{symbol.path}")
    return lsp.Location(uri, lsp.Range(start, end))


@server.feature(lsp.TEXT_DOCUMENT_COMPLETION)
def completion(ls: LanguageServer, params: lsp.CompletionParams) -> lsp.CompletionList:
    doc = ls.workspace.get_text_document(params.text_document.uri)
    items = [lsp.CompletionItem(word, detail=detail,
                                kind=lsp.CompletionItemKind.Keyword if detail == "keyword"
                                else lsp.CompletionItemKind.Function)
             for word, detail in analysis.completions(doc.source, _path(doc.uri),
                                                      SETTINGS["domain"])]
    return lsp.CompletionList(is_incomplete=False, items=items)


def main() -> int:
    server.start_io()
    return 0
