"""Reporters: validation reports as text lines or JSON."""

from __future__ import annotations

from ..model.findings import WARNING, Finding
from ..model.io import dump_json


def finding_line(path: str, f: Finding) -> str:
    """``path:line: check: message`` (``warning:`` before the message of a warning)."""
    where = f"{path}:{f.line}" if f.line else path
    sev = "warning: " if f.severity == WARNING else ""
    return f"{where}: {f.check}: {sev}{' '.join(f.message.split())}"  # always one line


def summary_line(summary: dict) -> str:
    by = ", ".join(f"{k} {v['error']}" for k, v in summary["by_check"].items() if v["error"])
    text = (f"{summary['files']} files: {summary['valid_files']} valid, {summary['invalid_files']} invalid; "
            f"{summary['errors']} errors")
    if by:
        text += f" ({by})"
    return text + f", {summary['warnings']} warnings"


def render_validation_text(report, quiet: bool = False) -> str:
    lines = []
    for fr in report.files:
        for f in fr.findings:
            if quiet and f.severity == WARNING:
                continue
            lines.append(finding_line(fr.path, f))
    if not quiet:
        lines.append(summary_line(report.summary()))
    return "\n".join(lines)


def render_validation_json(report) -> str:
    return dump_json(report.to_dict())
