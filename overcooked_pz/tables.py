"""The one Markdown table renderer: sweep reports, module evaluations and the user study all print
their tables through :func:`markdown_table`, so every table looks (and escapes) alike."""

from __future__ import annotations

from collections.abc import Sequence


def markdown_table(
    header: Sequence[str], rows: Sequence[Sequence[object]], numeric: Sequence[bool] | None = None
) -> str:
    """A GitHub Markdown table: ``header`` strings, then one line per row (cells shown with
    ``str``, a ``|`` inside a cell escaped). ``numeric[i]`` right-aligns column ``i`` (default: the
    first column left, the others right)."""
    if numeric is None:
        numeric = [i > 0 for i in range(len(header))]
    if len(numeric) != len(header):
        raise ValueError(f"numeric: {len(numeric)} flags for {len(header)} columns")
    for k, row in enumerate(rows):
        if len(row) != len(header):
            raise ValueError(f"rows[{k}]: {len(row)} cells for {len(header)} columns")
    lines = [_line(header), "|" + "|".join("---:" if right else "---" for right in numeric) + "|"]
    lines += [_line(row) for row in rows]
    return "\n".join(lines)


def _line(cells: Sequence[object]) -> str:
    return "| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |"
