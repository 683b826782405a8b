"""The Python examples of the README and of the user guide (docs/src) run as
written, each page's blocks in order in one namespace, from the repository's
root (an example may read tests/data)."""

import os
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs" / "src").glob("*.md"))]


def python_blocks(page: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", page.read_text(), flags=re.S)


def test_the_readme_and_the_guide_have_python_examples():
    assert python_blocks(ROOT / "README.md")
    assert sum(len(python_blocks(p)) for p in PAGES) >= 10


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_python_examples_run(page, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    namespace = {"__name__": "docs"}
    for block in python_blocks(page):
        exec(compile(block, str(page), "exec"), namespace)
    out = capsys.readouterr().out
    if page.name == "README.md":
        assert "success (241, 6)" in out
        assert "event [" in out


def test_the_readme_stays_short():
    assert len((ROOT / "README.md").read_text().splitlines()) <= 250
    assert os.path.exists(ROOT / "CONTRIBUTING.md")
