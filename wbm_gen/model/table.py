"""The one renderer of aligned text and markdown tables (stats, solve, score and run reports)."""

from __future__ import annotations

from typing import Any, Sequence

from .errors import UsageError

#: Table formats :func:`render_table` writes.
TABLE_FORMATS = ("text", "markdown")


def _alignments(align: str | Sequence[str] | None, n: int) -> list[str]:
    if align is None:
        return ["l", *["r"] * (n - 1)] if n else []  # a label column, then numbers
    if len(align) == 1:
        align = align * n
    out = list(align)
    if len(out) != n or any(a not in ("l", "r") for a in out):
        raise UsageError(f"align must give 'l' or 'r' for each of the {n} columns, got {align!r}")
    return out


def render_table(header: Sequence[Any], rows: Sequence[Sequence[Any]], fmt: str = "text",
                 align: str | Sequence[str] | None = None) -> list[str]:
    """Lines of a table: a header, a rule, one line per row.

    Args:
        header: Column titles.
        rows: Cells per row (any value; shown with ``str``), as many as the header.
        fmt: ``text`` (columns padded to their widest cell, two spaces apart, a
            rule of dashes under the header, no trailing blanks) or ``markdown``
            (a pipe table; ``|`` in a cell is escaped, the rule carries the alignment).
        align: ``"l"`` or ``"r"`` per column (a string such as ``"lrr"`` or a list),
            or one letter for all; default: the first column left, the rest right.

    Returns:
        The lines, without newlines.

    Raises:
        ValueError: an unknown ``fmt``, a bad ``align``, or a row of another length than the header.
    """
    head = [str(h) for h in header]
    body = [[str(c) for c in r] for r in rows]
    for r in body:
        if len(r) != len(head):
            raise UsageError(f"a table row has {len(r)} cells for {len(head)} columns: {r!r}")
    al = _alignments(align, len(head))
    if fmt == "markdown":
        cells = lambda r: "| " + " | ".join(c.replace("|", "\\|") for c in r) + " |"  # noqa: E731
        rule = "|" + "|".join(":---" if a == "l" else "---:" for a in al) + "|"
        return [cells(head), rule, *(cells(r) for r in body)]
    if fmt != "text":
        raise UsageError(f"table format must be one of {', '.join(TABLE_FORMATS)}, got {fmt!r}")
    widths = [max(len(r[k]) for r in [head, *body]) for k in range(len(head))]

    def line(r: list[str]) -> str:
        return "  ".join(c.ljust(w) if a == "l" else c.rjust(w) for c, w, a in zip(r, widths, al)).rstrip()

    return [line(head), "  ".join("-" * w for w in widths), *(line(r) for r in body)]


__all__ = ["TABLE_FORMATS", "render_table"]
