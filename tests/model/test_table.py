"""wbm_gen.model.table.render_table: the one aligned text / markdown table, and the reports built on it."""

from __future__ import annotations

import pytest

from wbm_gen.model.errors import UsageError
from hypothesis import given, settings
from hypothesis import strategies as st

from wbm_gen.model.table import render_table
from wbm_gen.sim.run.runner import render_table as run_table


def test_text_hand_written():
    # widths: "name"/"a"/"long one" -> 8; "n"/"10"/"2" -> 2; first column left, the rest right
    lines = render_table(["name", "n"], [["a", 10], ["long one", 2]])
    assert lines == ["name       n",
                     "--------  --",
                     "a         10",
                     "long one   2"]


def test_text_left_aligned_has_no_trailing_blanks():
    lines = render_table(["k", "v"], [["x", "1"], ["yy", ""]], align="l")
    assert lines == ["k   v", "--  -", "x   1", "yy"]


def test_markdown_hand_written():
    lines = render_table(["tier", "rate"], [["1", "50.0"], ["a|b", "-"]], "markdown")
    assert lines == ["| tier | rate |", "|:---|---:|", "| 1 | 50.0 |", "| a\\|b | - |"]
    assert render_table(["a", "b"], [], "markdown", align="rl")[1] == "|---:|:---|"


def test_bad_arguments_say_what_is_wrong():
    with pytest.raises(UsageError, match="text, markdown"):
        render_table(["a"], [["1"]], "html")
    with pytest.raises(UsageError, match="2 columns"):
        render_table(["a", "b"], [["1"]])
    with pytest.raises(UsageError, match="'l' or 'r'"):
        render_table(["a", "b"], [["1", "2"]], align="lx")


cells = st.text(alphabet=st.characters(codec="ascii", categories=("L", "N", "P")), max_size=8)


@settings(max_examples=100, deadline=None)
@given(st.integers(1, 5).flatmap(lambda n: st.tuples(st.lists(cells, min_size=n, max_size=n),
                                                   st.lists(st.lists(cells, min_size=n, max_size=n), max_size=6),
                                                   st.lists(st.sampled_from("lr"), min_size=n, max_size=n))))
def test_text_columns_line_up(args):
    header, rows, align = args
    lines = render_table(header, rows, align="".join(align))
    assert len(lines) == len(rows) + 2
    widths = [len(d) for d in lines[1].split("  ")]
    assert widths == [max(len(c) for c in col) for col in zip(header, *rows)]
    starts = [sum(widths[:k]) + 2 * k for k in range(len(widths))]
    for line, row in zip([lines[0], *lines[2:]], [header, *rows]):
        assert line == line.rstrip()
        padded = line.ljust(len(lines[1]))
        for c, s, w, a in zip(row, starts, widths, align):
            field = padded[s:s + w]
            # the cells hold no blanks, so stripping the padding gives the cell back
            assert (field.rstrip() if a == "l" else field.lstrip()) == c


def test_run_table_renders_through_it():
    records = [{"task": "tier1/task_001", "tier": 1, "status": "ran", "sim_s": 2.0, "wall_s": 1.5, "steps": [],
                "score": {"success": True, "accuracy": 1.0, "stability_violation_rate": 0.0}}]
    text = run_table(records).splitlines()
    assert text[0].split() == ["tier", "tasks", "ran", "infeasible", "errors", "success", "accuracy", "violations",
                               "sim", "s", "wall", "s"]
    assert set(text[1]) == {"-", " "}
    assert text[2].split() == ["1", "1", "1", "0", "0", "100.0%", "1.000", "0.000", "2.0", "1.5"]
    md = run_table(records, "markdown").splitlines()
    assert md[0].startswith("| tier | tasks |") and md[1] == "|" + "---:|" * 10
