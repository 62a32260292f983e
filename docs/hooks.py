"""mkdocs hooks: the pages read the same on GitHub and on the site.

* Headings get GitHub's anchors (``### `--backend ceres``` → ``#--backend-ceres``),
  so one link works in both places; Python-Markdown's default slug would collapse
  the dashes.
* Links from a page to a source file of the repository outside ``docs/``
  (``[adjust.engine.datum](../adjust/datum.py)``) work on GitHub but not on the site,
  which holds ``docs/`` only: there they become the path in code type.

``tests/test_docs.py`` checks the links with the same :func:`github_slug`.
"""

from __future__ import annotations

import re
from pathlib import Path

LINK = re.compile(r"\[([^\]]*)\]\(([^)\s]+)\)", re.DOTALL)


def github_slug(text, separator="-"):
    """GitHub's heading anchor: lower case, punctuation dropped, each space a dash (none collapsed)."""
    text = re.sub(r"<[^>]+>", "", text).strip().lower()   # toc passes the heading's rendered text
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", separator)


def on_config(config):
    config["mdx_configs"].setdefault("toc", {})["slugify"] = github_slug
    return config


def on_page_markdown(markdown, page, config, files):
    docs = Path(config["docs_dir"]).resolve()
    here = (docs / page.file.src_path).parent

    def outside(match):
        text, target = match.group(1), match.group(2)
        if "://" in target or target.startswith(("#", "mailto:")):
            return match.group(0)
        path = (here / target.split("#")[0]).resolve()
        if docs in path.parents or path == docs:
            return match.group(0)
        return f"{text} (`{path.relative_to(docs.parent)}`)"

    return LINK.sub(outside, markdown)
