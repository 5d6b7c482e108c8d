"""The report as a list of blocks, rendered twice: ``report.md`` (images by relative path) and
``report.html`` (:mod:`mcec.report.html`, images embedded)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pandas as pd


@dataclass(frozen=True)
class Heading:
    text: str
    level: int = 2


@dataclass(frozen=True)
class Para:
    text: str


@dataclass(frozen=True)
class Image:
    """A figure (PNG, with its PDF) or the animation (GIF); ``key`` becomes the HTML id."""

    key: str
    title: str
    caption: str
    path: Path
    pdf: Path | None = None


@dataclass(frozen=True)
class Table:
    title: str
    frame: pd.DataFrame
    note: str = ""


@dataclass(frozen=True)
class Code:
    title: str
    text: str


Block = Heading | Para | Image | Table | Code


def markdown_table(df: pd.DataFrame) -> str:
    cols = [str(c) for c in df.columns]
    esc = [[str(v).replace("|", "\\|").replace("\n", " ") for v in row]
           for row in df.itertuples(index=False)]
    lines = ["| " + " | ".join(cols) + " |", "| " + " | ".join("---" for _ in cols) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in esc]
    return "\n".join(lines)


def to_markdown(title: str, blocks: list[Block], base: Path) -> str:
    """Markdown with images and PDFs linked relative to ``base`` (the report folder)."""
    out = [f"# {title}", ""]
    for b in blocks:
        if isinstance(b, Heading):
            out += ["#" * b.level + " " + b.text, ""]
        elif isinstance(b, Para):
            out += [b.text, ""]
        elif isinstance(b, Image):
            rel = b.path.relative_to(base).as_posix()
            pdf = f" ([PDF]({b.pdf.relative_to(base).as_posix()}))" if b.pdf else ""
            out += [f"![{b.title}]({rel})", "", f"*{b.title}.* {b.caption}{pdf}", ""]
        elif isinstance(b, Table):
            out += [f"**{b.title}**", "", markdown_table(b.frame), ""]
            if b.note:
                out += [b.note, ""]
        elif isinstance(b, Code):
            out += [f"**{b.title}**", "", "```yaml", b.text.rstrip(), "```", ""]
    return "\n".join(out)
