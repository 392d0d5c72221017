"""gearwearpy.paired_time: the paired timing helper runs both commands and prints the ratios."""

import sys

import pytest

from gearwearpy import paired_time


def test_prints_both_commands_and_the_pair_ratios(capsys):
    py = sys.executable
    assert paired_time.main(["-n", "2", "--vs", f"{py} -c pass", "--", py, "-c", "pass"]) == 0
    out = capsys.readouterr().out
    for label in ("A cpu s", "A peak MiB", "B wall s", "A/B wall"):
        assert label in out
    peak = [float(x) for x in next(l for l in out.splitlines() if l.startswith("A peak")).split()[-3:]]
    assert 0 < peak[0] <= peak[1] <= peak[2]


def test_a_failing_command_is_an_error():
    with pytest.raises(SystemExit, match="exited with"):
        paired_time.main(["-n", "1", "--vs", "true", "--", "false"])
