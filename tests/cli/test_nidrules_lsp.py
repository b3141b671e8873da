"""The language server, driven by pygls's own client over stdio (``python -m nidrules lsp``
as an editor starts it): diagnostics equal ``check``'s, formatting is ``fmt``, hover, go to
definition and completion."""

import asyncio
import sys

from lsprotocol import types as lsp
from pygls.lsp.client import LanguageClient

from nidrules import format_document, load, parse_document
from nidrules.examples import example_path
from nidrules.lsp.analysis import diagnostics

BROKEN = """predicates: on/2, inhand/1
actions: grab/1

derived clear(X) <- forall Y: not on(Y, X)

rule grab(X)
    clear(X), on(X)
  -> 0.5: inhand(X)
"""
MESSY = "predicates: on/2\nactions: grab/1\nderived clear(X) <- forall Y: not on(Y, X)\n" \
        "rule grab(X) clear(X) -> 1: not on(X, X)\n"


def _session(steps, init_options=None):
    """Start the server, open documents and run ``steps(client, published)``."""

    async def run():
        client = LanguageClient("test", "0")
        published: dict[str, list[lsp.Diagnostic]] = {}
        arrived = asyncio.Event()

        @client.feature(lsp.TEXT_DOCUMENT_PUBLISH_DIAGNOSTICS)
        def on_diagnostics(params: lsp.PublishDiagnosticsParams):
            published[params.uri] = params.diagnostics
            arrived.set()

        await client.start_io(sys.executable, "-m", "nidrules", "lsp")
        try:
            await client.initialize_async(lsp.InitializeParams(
                capabilities=lsp.ClientCapabilities(), initialization_options=init_options))
            client.initialized(lsp.InitializedParams())

            async def open_document(uri: str, text: str):
                arrived.clear()
                client.text_document_did_open(lsp.DidOpenTextDocumentParams(
                    lsp.TextDocumentItem(uri, "nid", 1, text)))
                await asyncio.wait_for(arrived.wait(), 30)
                return published[uri]

            return await steps(client, open_document)
        finally:
            await client.shutdown_async(None)
            client.exit(None)
            await client.stop()

    return asyncio.run(run())


def _at(line, character, uri):
    return dict(text_document=lsp.TextDocumentIdentifier(uri),
                position=lsp.Position(line, character))


def test_every_feature_over_one_session(tmp_path):
    # Diagnostics would fail for a server whose messages or positions differ from check's
    # (the 1-based to 0-based conversion included); formatting for one that returns fmt's
    # output wrongly placed; hover/definition for one that finds the wrong symbol under
    # the cursor; completion for one that offers no declared symbols.
    broken = tmp_path / "broken.nid"
    broken.write_text(BROKEN)
    messy = tmp_path / "messy.nid"
    messy.write_text(MESSY)
    expected = diagnostics(BROKEN, str(broken))

    async def steps(client, open_document):
        out = {"broken": await open_document(broken.as_uri(), BROKEN),
               "messy": await open_document(messy.as_uri(), MESSY)}
        out["format"] = await client.text_document_formatting_async(
            lsp.DocumentFormattingParams(lsp.TextDocumentIdentifier(messy.as_uri()),
                                         lsp.FormattingOptions(4, True)))
        out["hover"] = await client.text_document_hover_async(
            lsp.HoverParams(**_at(6, 5, broken.as_uri())))  # on 'clear' in the context
        out["definition"] = await client.text_document_definition_async(
            lsp.DefinitionParams(**_at(6, 5, broken.as_uri())))
        out["nothing"] = await client.text_document_hover_async(
            lsp.HoverParams(**_at(7, 8, broken.as_uri())))  # on the number 0.5
        out["completion"] = await client.text_document_completion_async(
            lsp.CompletionParams(**_at(6, 4, broken.as_uri())))
        return out

    out = _session(steps)
    got = [(d.range.start.line + 1, d.range.start.character + 1, d.message)
           for d in out["broken"]]
    assert got == [(d.line, d.column, d.message) for d in expected]
    assert (7, 15, "on takes 2 arguments, given 1") in got
    assert any("sum to 0.5" in m for _, _, m in got)
    assert list(out["messy"]) == []
    [edit] = list(out["format"])
    canonical = parse_document(MESSY, str(messy))
    assert edit.new_text == format_document(canonical)
    assert edit.range.start == lsp.Position(0, 0)
    assert "derived clear(X) <- forall Y: not on(Y, X)" in out["hover"].contents.value
    assert out["definition"].range.start == lsp.Position(3, 8)  # 'clear' in its head
    assert out["nothing"] is None
    words = {i.label for i in out["completion"].items}
    assert {"on", "inhand", "grab", "clear", "rule", "forall"} <= words


def test_a_state_file_is_checked_against_the_configured_domain(tmp_path):
    # would fail for a server that ignores the domain option: the state's atoms would be
    # inferred symbols and the wrong arity would go unnoticed
    rules = example_path("robot.nid")
    state = tmp_path / "state.nid"
    text = "objects: a, t\nstate: on(a), table(t)\n"
    state.write_text(text)

    async def steps(client, open_document):
        found = await open_document(state.as_uri(), text)
        hover = await client.text_document_hover_async(
            lsp.HoverParams(**_at(1, 7, state.as_uri())))
        return found, hover

    found, hover = _session(steps, {"domain": str(rules)})
    assert [(d.range.start.line, d.message) for d in found] == \
        [(1, "on takes 2 arguments, given 1")]
    assert hover.contents.value == "```nid\npredicate on/2\n```"
    assert load(rules).signature.symbol("on").arity == 2
