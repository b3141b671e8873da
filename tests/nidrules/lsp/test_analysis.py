"""What the language server knows of a text: its domain file is read by the shared reader."""


def test_a_domain_file_with_a_byte_order_mark_or_binary_contents_is_read_or_skipped(tmp_path):
    """Catches the language server reading its domain file without the shared reader: a
    byte-order mark would hide the first declaration, a binary file would raise."""
    from nidrules.lsp.analysis import known_symbols

    domain = tmp_path / "domain.nid"
    domain.write_bytes("\ufeffpredicates: on/2, table/1\n".encode())
    assert {"on", "table"} <= set(known_symbols("state: table(t)\n", "s.nid", str(domain)))
    domain.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00")
    assert "on" not in known_symbols("state: table(t)\n", "s.nid", str(domain))
