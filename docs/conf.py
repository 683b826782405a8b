"""Sphinx configuration of hydrobody's user guide (MyST Markdown).

    pip install ".[docs]" && sphinx-build -W docs docs/_build
"""

project = "hydrobody"
author = "the hydrobody developers"
copyright = "2026, the hydrobody developers"
extensions = ["myst_parser"]
source_suffix = {".md": "markdown"}
root_doc = "src/index"
exclude_patterns = ["_build"]
myst_heading_anchors = 3
html_theme = "alabaster"
html_title = "hydrobody"
suppress_warnings = []
