"""``python -m benchmarks.peers``: on a machine without the peers' sources, ``status`` and
``build`` say where to get them; a folder that is not a peer's sources is refused with its name,
the file it lacks and the address to clone, exit status 2 and no traceback, before any build
step. Nothing here builds a peer: every folder is a small one in tmp_path."""

import pytest

from benchmarks.peers import CHECKOUT
from benchmarks.peers.__main__ import main
from cliargs import ConfigError

MBRRL2 = "https://github.com/shoefer/mbrrl2"
NDR = "https://github.com/tomsilver/ndr"


@pytest.fixture
def fresh(tmp_path, monkeypatch):
    """A machine without sources: ``$PEERS_DIR`` an empty folder, no source variables."""
    monkeypatch.setenv("PEERS_DIR", str(tmp_path / "peers"))
    monkeypatch.delenv("MBRRL2_SOURCE", raising=False)
    monkeypatch.delenv("NDR_SOURCE", raising=False)
    return tmp_path / "peers"


def _not_libprada(tmp_path):
    folder = tmp_path / "elsewhere"
    (folder / "src").mkdir(parents=True)
    (folder / "README.md").write_text("some other project\n")
    return folder


def test_status_without_sources_says_what_to_clone_and_where(fresh, capsys):
    """Catches a status that only says "not built" (a user then has no idea where libPRADA
    or ndr come from) and default sources at a developer machine's path: the clone commands
    put them under $PEERS_DIR."""
    assert main(["status"]) == 0
    out = capsys.readouterr().out
    assert f"git clone {MBRRL2} {fresh / 'sources' / 'mbrrl2'}" in out
    assert f"git clone {NDR} {fresh / 'sources' / 'ndr'}" in out


@pytest.mark.parametrize("only, url", [("libprada", MBRRL2), ("ndr", NDR)])
def test_build_without_sources_says_what_to_clone_and_exits_2(fresh, capsys, only, url):
    """Catches a build without sources that exits 1 (a failed build, not the user's missing
    input) or names a folder without saying where the sources come from."""
    assert main(["build", "--only", only]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and "Traceback" not in err
    assert f"git clone {url} {fresh / 'sources'}" in err and str(fresh / "sources") in err
    assert not (fresh / "src").exists()  # refused before any work


@pytest.mark.parametrize("only, missing, url", [("libprada", "src/relational/plan.h", MBRRL2),
                                                ("ndr", "learn.py", NDR)])
def test_a_folder_that_is_not_the_peer_is_refused_with_what_it_lacks(fresh, tmp_path, capsys,
                                                                     only, missing, url):
    """Catches the FileNotFoundError traceback of a wrong --libprada-source (the patch step
    reading a file the folder does not have) and a refusal that does not name the folder, the
    missing file or where to get the right sources."""
    folder = _not_libprada(tmp_path)
    assert main(["build", "--only", only, f"--{only}-source", str(folder)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.startswith("error: ")
    assert str(folder) in err and missing in err and url in err
    assert not (fresh / "src").exists()  # nothing extracted


def test_sources_of_another_libprada_are_refused_at_the_patch_step(fresh, tmp_path, capsys):
    """A folder with libPRADA's files but not 1.2's text: catches a refusal that exits 1 (a
    failed build step) or does not name the folder given."""
    folder = tmp_path / "other-libprada"
    for name in ("src/relational/Makefile", "src/relational/learn.h", "src/relational/plan.h",
                 "test/relational_plan/main.cpp"):
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_text("// not libPRADA 1.2\n")
    assert main(["build", "--only", "libprada", "--libprada-source", str(folder)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and str(folder) in err and MBRRL2 in err


def test_a_wrong_source_variable_is_named(fresh, tmp_path, monkeypatch, capsys):
    """Catches a message that blames --libprada-source when $MBRRL2_SOURCE chose the folder."""
    monkeypatch.setenv("MBRRL2_SOURCE", str(tmp_path / "gone"))
    assert main(["build", "--only", "libprada"]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'gone'} ($MBRRL2_SOURCE) does not exist" in err


def test_peers_dir_inside_the_checkout_is_a_user_error(monkeypatch, capsys):
    """Catches $PEERS_DIR in the checkout reported as a failed build (exit 1)."""
    monkeypatch.setenv("PEERS_DIR", str(CHECKOUT / "peers"))
    assert main(["build"]) == 2
    assert "inside the checkout" in capsys.readouterr().err
    assert not (CHECKOUT / "peers").exists()


def test_a_file_as_source_is_refused(fresh, tmp_path):
    """Catches a file given as the sources taken for a folder (copytree's traceback)."""
    from benchmarks.peers.build import source_of

    file = tmp_path / "mbrrl2.zip"
    file.write_text("")
    with pytest.raises(ConfigError, match="is a file, expected the folder"):
        source_of("libprada", str(file))
