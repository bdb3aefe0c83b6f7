"""Every numeric command-line option refuses NaN, infinities and out-of-range values (exit 2, one line).

The options are discovered from ``build_parser()``, so a numeric option added
later is covered without touching this file; one declared with a bare
``type=int`` / ``type=float`` (which lets ``nan`` through, or has no bounds to
probe) fails ``test_every_numeric_option_uses_a_bounded_number``.
"""

from __future__ import annotations

import argparse
import math

import pytest
from hypothesis import given, strategies as st

from wbm_gen.cli.common import Number, finite_float, int_range
from wbm_gen.cli.main import build_parser, main


def _subparsers() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(sub.choices)


def _is_numeric(action: argparse.Action) -> bool:
    return action.type in (int, float) or isinstance(action.type, Number)


def _numeric_options() -> list[tuple[str, argparse.Action]]:
    return [(name, a) for name, p in sorted(_subparsers().items()) for a in p._actions if _is_numeric(a)]


NUMERIC = _numeric_options()
IDS = [f"{name} {a.option_strings[0] if a.option_strings else a.dest}" for name, a in NUMERIC]


def _required_argv(command: str, skip: argparse.Action) -> list[str]:
    """Valid-looking values for every positional and required option except ``skip``, so the only
    problem on the command line is the value under test."""
    argv = [command]
    for a in _subparsers()[command]._actions:
        if a is skip or not (a.required or not a.option_strings) or isinstance(a, argparse._HelpAction):
            continue
        if isinstance(a.type, Number):
            value = str(a.type.min if a.type.min is not None else 1)
        elif a.choices:
            value = str(next(iter(a.choices)))
        else:
            value = "x"
        argv += ([a.option_strings[0]] if a.option_strings else []) + [value]
    return argv


def _out_of_range(t: Number) -> list[str]:
    """Just outside each declared bound: one below min, one above max (ints), the next float (floats)."""
    vals = []
    if t.min is not None:
        vals.append(str(t.min - 1) if t.kind is int else repr(math.nextafter(t.min, -math.inf)))
    if t.max is not None:
        vals.append(str(t.max + 1) if t.kind is int else repr(math.nextafter(t.max, math.inf)))
    return vals


def test_discovery_finds_the_known_options():
    # a floor, not the list: these are the numeric options the README documents today
    found = {(name, a.option_strings[0]) for name, a in NUMERIC if a.option_strings}
    assert {("validate", "--min-gap"), ("validate", "--min-support"), ("validate", "--tier"),
            ("generate", "-n"), ("generate", "--seed"), ("generate", "--start"), ("generate", "--workers"),
            ("generate", "--distractors"), ("generate", "--max-attempts"), ("generate", "--tier"),
            ("solve", "--workers"), ("run", "--workers"), ("run", "--seed"),
            ("render", "--width"), ("render", "--height")} <= found


@pytest.mark.parametrize("command,action", NUMERIC, ids=IDS)
def test_every_numeric_option_uses_a_bounded_number(command, action):
    assert isinstance(action.type, Number), "use finite_float/int_range from wbm_gen.cli.common"
    # every numeric option has a bound (counts, seeds, sizes and limits all have one), so
    # there is always an out-of-range value to refuse
    assert action.type.min is not None or action.type.max is not None


CASES = [(c, a, bad) for c, a in NUMERIC if isinstance(a.type, Number)
         for bad in ("nan", "NaN", "inf", "-inf", "+Infinity", "1e999", *_out_of_range(a.type))]


@pytest.mark.parametrize("command,action,bad", CASES,
                         ids=[f"{c} {a.option_strings[0]}={bad}" for c, a, bad in CASES])
def test_bad_value_is_a_one_line_usage_error(capsys, command, action, bad):
    opt = action.option_strings[0]
    code = main([*_required_argv(command, action), f"{opt}={bad}"])
    cap = capsys.readouterr()
    assert code == 2
    assert cap.out == ""
    assert "Traceback" not in cap.err
    last = cap.err.strip().splitlines()[-1]
    assert f"argument {'/'.join(action.option_strings)}: must be {action.type.allowed}, got {bad!r}" in last


@pytest.mark.parametrize("word", ["nan", "-inf", "-Infinity", "-1e-3", "-1"])
@pytest.mark.parametrize("command,action", NUMERIC, ids=IDS)
def test_as_a_separate_word_too(capsys, command, action, word):
    # '-inf' and '-1e-3' must reach the option's type, not be taken for option names
    t = action.type
    if t.kind is float and t.min is not None and t.min <= -0.001 and word in ("-1e-3", "-1"):
        return  # allowed there
    opt = action.option_strings[0]
    assert main([*_required_argv(command, action), opt, word]) == 2
    assert f"must be {t.allowed}, got {word!r}" in capsys.readouterr().err


@pytest.mark.parametrize("command,action", NUMERIC, ids=IDS)
def test_bounds_themselves_are_accepted(command, action):
    parser = build_parser()
    t = action.type
    for v in (t.min, t.max):
        if v is not None:
            args = parser.parse_args([*_required_argv(command, action), f"{action.option_strings[0]}={v}"])
            got = getattr(args, action.dest)
            assert got == v and type(got) is t.kind


def test_validate_min_support_nan_no_longer_passes_silently(capsys, dataset):
    # before: --min-gap nan made every clearance comparison false, so the check passed everything
    f = str(dataset / "ground_truth" / "tier1" / "task_001.yaml")
    assert main(["validate", f, "--min-gap", "nan"]) == 2
    assert "argument --min-gap: must be a finite number >= 0, got 'nan'" in capsys.readouterr().err


def test_bare_generate_form_is_covered(capsys):
    assert main(["--tier", "1", "-n", "inf"]) == 2
    assert "argument -n: must be an integer from 1 to 1000000, got 'inf'" in capsys.readouterr().err


# ----------------------------------------------------------------------------- the helpers


@given(st.floats(allow_nan=False, allow_infinity=False))
def test_finite_float_round_trips_every_finite_float(x):
    # repr is the shortest text that reads back as the same float
    assert finite_float()(repr(x)) == x


@given(st.floats(allow_nan=False, allow_infinity=False), st.floats(0, 1))
def test_finite_float_bounds_are_inclusive(x, lo):
    t = finite_float(lo, 1.0)
    if lo <= x <= 1.0:
        assert t(repr(x)) == x
    else:
        with pytest.raises(argparse.ArgumentTypeError):
            t(repr(x))


@given(st.integers(-10**30, 10**30))
def test_int_range_takes_integers_only(n):
    t = int_range(0)
    if n >= 0:
        assert t(str(n)) == n
    else:
        with pytest.raises(argparse.ArgumentTypeError, match=f"got '{n}'"):
            t(str(n))


@pytest.mark.parametrize("text", ["1.0", "1e3", "nan", "inf", "", "one", "0x10", "9" * 5000])
def test_int_range_refuses_non_integers(text):
    # int() of 5000 digits raises ValueError (Python's int/str digit limit): a usage error too
    with pytest.raises(argparse.ArgumentTypeError, match="must be an integer >= 1"):
        int_range(1)(text)


def test_allowed_wording():
    assert int_range(1).allowed == "an integer >= 1"
    assert int_range(1, 1920).allowed == "an integer from 1 to 1920"
    assert finite_float(0.0, 1.0).allowed == "a finite number from 0 to 1"
    assert finite_float().allowed == "a finite number"
    with pytest.raises(TypeError):
        Number(complex)
