"""A self-contained ``report.html``: every image embedded as a base64 data URI, the style inline,
nothing fetched. Each figure is an ``<img id=KEY>`` inside a ``<figure>``."""

from __future__ import annotations

import base64
import html
from pathlib import Path

from mcec.report.document import Block, Code, Heading, Image, Para, Table

MIME = {".png": "image/png", ".gif": "image/gif", ".jpg": "image/jpeg", ".svg": "image/svg+xml"}
CSS = """
body { font-family: system-ui, sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #444; } h2 { border-bottom: 1px solid #bbb; margin-top: 2em; }
figure { margin: 1.5em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #444; }
table { border-collapse: collapse; font-size: 0.85em; margin: 0.5em 0 1em; }
th, td { border: 1px solid #ccc; padding: 3px 7px; text-align: right; }
th { background: #f0f0f0; } td:first-child, th:first-child { text-align: left; }
pre { background: #f7f7f7; padding: 0.8em; overflow-x: auto; font-size: 0.8em; }
.note { font-size: 0.9em; color: #555; }
"""


def data_uri(path: Path) -> str:
    mime = MIME.get(path.suffix.lower(), "application/octet-stream")
    return f"data:{mime};base64,{base64.b64encode(path.read_bytes()).decode('ascii')}"


def _block(b: Block) -> str:
    e = html.escape
    if isinstance(b, Heading):
        return f"<h{b.level}>{e(b.text)}</h{b.level}>"
    if isinstance(b, Para):
        return f"<p>{e(b.text)}</p>"
    if isinstance(b, Image):
        return (f'<figure><img id="{e(b.key)}" alt="{e(b.title)}" src="{data_uri(b.path)}">'
                f"<figcaption><b>{e(b.title)}.</b> {e(b.caption)}</figcaption></figure>")
    if isinstance(b, Table):
        body = b.frame.to_html(index=False, escape=True, border=0, na_rep="-")
        note = f'<p class="note">{e(b.note)}</p>' if b.note else ""
        return f"<h4>{e(b.title)}</h4>{body}{note}"
    if isinstance(b, Code):
        return f"<details open><summary>{e(b.title)}</summary><pre>{e(b.text)}</pre></details>"
    raise TypeError(f"unknown block {b!r}")


def to_html(title: str, blocks: list[Block]) -> str:
    parts = "\n".join(_block(b) for b in blocks)
    return (f'<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">'
            f"<title>{html.escape(title)}</title><style>{CSS}</style></head>"
            f"<body><h1>{html.escape(title)}</h1>\n{parts}\n</body></html>\n")
