"""The tree keeps the shape docs/ARCHITECTURE.md draws: imports only go down the layers, and
no module or function of the packages grows past what a reader takes in at once."""

import ast
from pathlib import Path

ROOT = Path(__file__).parents[1]
# what each package of ours may import (below it in the picture)
MAY_IMPORT = {
    "cliargs": set(),
    "runner": {"cliargs"},
    "nidrules": {"cliargs", "runner"},
    "prada": {"cliargs", "runner", "nidrules"},
    "worlds": {"cliargs", "runner"},
    "symground": {"cliargs", "runner", "nidrules", "prada", "worlds"},
}
MAX_MODULE_LINES = 500
MAX_FUNCTION_LINES = 80


def modules():
    for package in MAY_IMPORT:
        yield from sorted((ROOT / package).rglob("*.py"))


def imported_packages(tree: ast.Module) -> set[str]:
    """The top-level packages a module imports (absolute imports only: a relative import
    stays inside its package)."""
    found = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            found |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            found.add(node.module.split(".")[0])
    return found


def test_imports_only_go_down():
    """Catches an import that runs upward (``nidrules`` importing ``prada``, ``worlds``
    importing ``symground``, ...), which puts a piece in the wrong package."""
    wrong = []
    for path in modules():
        package = path.relative_to(ROOT).parts[0]
        ours = imported_packages(ast.parse(path.read_text())) & set(MAY_IMPORT)
        wrong += [f"{path.relative_to(ROOT)} imports {p}"
                  for p in sorted(ours - MAY_IMPORT[package] - {package})]
    assert not wrong, "\n".join(wrong)


def test_imported_packages_reads_absolute_imports_only():
    """Catches a checker that takes ``from .prada import x`` (inside a package) for an import
    of the package ``prada``, or that misses ``import prada.planners``."""
    tree = ast.parse("import prada.planners\nfrom .nidrules import x\nfrom worlds import y\n")
    assert imported_packages(tree) == {"prada", "worlds"}


def test_no_module_is_longer_than_a_reader_takes_in():
    """Catches a module that grows past 500 lines instead of splitting by purpose."""
    long = [f"{p.relative_to(ROOT)}: {n} lines" for p in modules()
            if (n := p.read_text().count("\n")) > MAX_MODULE_LINES]
    assert not long, "\n".join(long)


def test_no_function_is_longer_than_a_screen():
    """Catches a function of more than 80 lines (a parser, a run, a report that does
    several things)."""
    long = []
    for path in modules():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef):
                n = node.end_lineno - node.lineno + 1
                if n > MAX_FUNCTION_LINES:
                    long.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name}: {n}")
    assert not long, "\n".join(long)
