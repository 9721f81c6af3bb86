"""Program memory, flow control and threads, run on the sim clock."""

from __future__ import annotations

import pytest
from dmc_rig import Rig, make_rig

from drivers.galil.protocol import MAX_PROGRAM_LINE
from sim.galil import errors
from sim.galil.settings import GalilEmulatorSettings


def _run_program(rig: Rig, text: str, label: str = "A", seconds: float = 1.0) -> None:
    rig.load(text)
    rig.ok(f"XQ #{label}")
    rig.run_until(lambda: not rig.controller.thread_running(0), seconds)


# --- download ------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("lines", "code"),
    [
        (["#A", "x" * (MAX_PROGRAM_LINE + 1)], errors.DOWNLOAD),
        (["#A"] * 2, errors.DUPLICATE_LABEL),
        (["#1AB", "EN"], errors.DUPLICATE_LABEL),
        (["#TOOLONGX", "EN"], errors.DUPLICATE_LABEL),
        (["#A-B", "EN"], errors.DUPLICATE_LABEL),
        (["x=1;#A", "EN"], errors.DUPLICATE_LABEL),
        (["#"], errors.DUPLICATE_LABEL),
    ],
)
def test_refused_download_keeps_the_old_program(rig: Rig, lines: list[str], code: int) -> None:
    rig.load('#OLD\nMG "old"\nEN')
    assert rig.controller.download(lines) == b"?"
    assert rig.ok("TC1").startswith(f"{code} ")
    assert rig.reply("UL") == b'#OLD\r\nMG "old"\r\nEN\r\n\x1a:'
    rig.ok("XQ #OLD")
    rig.run(0.01)
    assert rig.texts() == ["old"]


def test_too_many_lines_and_labels() -> None:
    rig = make_rig(settings=GalilEmulatorSettings(program_lines=3, labels=2))
    assert rig.controller.download(["EN"] * 4) == b"?"
    assert rig.controller.error_code == errors.DOWNLOAD
    assert rig.controller.download(["#A", "#B", "#C"]) == b"?"
    assert rig.controller.error_code == errors.TOO_MANY_LABELS
    assert rig.controller.download(["#A", "#B", "EN"]) == b":"


def test_a_line_of_exactly_80_characters_is_accepted(rig: Rig) -> None:
    line = 'MG "' + "x" * (MAX_PROGRAM_LINE - 6) + '"'
    assert len(line) == MAX_PROGRAM_LINE - 1
    rig.load(f"#A\n{line};\nEN")


def test_a_bad_statement_is_found_when_the_thread_reaches_it(rig: Rig) -> None:
    rig.load('#A\nMG "before"\nBG Q\nMG "after"\nEN')
    rig.ok("XQ #A")
    rig.run(0.01)
    assert not rig.controller.thread_running(0)
    texts = rig.texts()
    assert texts[0] == "before"
    assert texts[1].startswith("error 4 Operand error at line 2")
    assert "after" not in texts
    assert rig.ok("TC1") == "4 Operand error"
    assert rig.number("_ED") == 2.0


# --- flow control --------------------------------------------------------------------


def test_jp_loop_with_condition(rig: Rig) -> None:
    _run_program(rig, "#A\nn=0\n#L\nn=n+1\nJP #L,n<10\nEN")
    assert rig.number("n") == 10.0


def test_label_and_statements_on_one_line(rig: Rig) -> None:
    _run_program(rig, "#A;n=0\n#L;n=n+2;JP #L,(n<6)&(n<>4)\nEN")
    assert rig.number("n") == 4.0


def test_jp_to_an_undefined_label_stops_the_thread(rig: Rig) -> None:
    _run_program(rig, "#A\nJP #NOWHERE\nEN")
    assert rig.controller.error_code == errors.UNDEFINED_LABEL


@pytest.mark.parametrize(
    ("x", "y", "expected"),
    [(1, 1, 11), (1, 0, 10), (0, 1, 21), (0, 0, 20)],
)
def test_nested_if_else(rig: Rig, x: int, y: int, expected: int) -> None:
    rig.ok(f"x={x};y={y}")
    program = """
#A
IF (x=1)
  r=10
  IF (y=1)
    r=r+1
  ELSE
    r=r+0
  ENDIF
ELSE
  r=20
  IF (y=1);r=r+1;ENDIF
ENDIF
done=1
EN
"""
    _run_program(rig, program)
    assert rig.number("r") == expected
    assert rig.number("done") == 1.0


def test_if_without_endif(rig: Rig) -> None:
    _run_program(rig, "#A\nIF (0)\nx=1\nEN")
    assert rig.controller.error_code == errors.IF_WITHOUT_ENDIF
    _run_program(rig, "#A\nIF (1)\nx=1\nELSE\nx=2\nEN")
    assert rig.controller.error_code == errors.IF_WITHOUT_ENDIF
    assert rig.number("x") == 1.0


def test_js_calls_and_en_returns(rig: Rig) -> None:
    _run_program(rig, "#A\nn=0\nJS #SUB\nJS #SUB,n<5\nJS #SUB,n>5\nEN\n#SUB\nn=n+1\nEN")
    assert rig.number("n") == 2.0


def test_subroutines_nest_at_most_16_deep(rig: Rig) -> None:
    _run_program(rig, "#A\nd=0\n#R\nd=d+1\nJS #R\nEN")
    assert rig.controller.error_code == errors.SUBROUTINE_DEPTH
    assert rig.number("d") == 17.0


def test_comments_in_programs(rig: Rig) -> None:
    _run_program(rig, "#A\n' x=5;x=6\nx=1;NO x=2;x=3\nREM x=4\ny=x 'trailing\nEN")
    assert rig.number("x") == 1.0
    assert rig.controller.error_code == errors.UNRECOGNIZED


def test_running_off_the_end_ends_the_thread(rig: Rig) -> None:
    _run_program(rig, "#A\nx=7")
    assert rig.number("x") == 7.0
    assert rig.controller.error_code == 0


def test_xq_without_label_starts_at_the_first_line(rig: Rig) -> None:
    rig.load("x=3\nEN")
    rig.ok("XQ")
    rig.run(0.01)
    assert rig.number("x") == 3.0


@pytest.mark.parametrize("line", ["DL", "UL", "QR", "WH"])
def test_host_only_commands_fail_in_a_program(rig: Rig, line: str) -> None:
    _run_program(rig, f"#A\n{line}\nEN")
    assert rig.controller.error_code == errors.NOT_IN_PROGRAM


# --- time, motion and output from programs -------------------------------------------


def test_wt_in_a_program_waits_sim_time(rig: Rig) -> None:
    rig.load("#A\nt0=TIME\nWT 500\nt1=TIME\nEN")
    rig.ok("XQ #A")
    took = rig.run_until(lambda: not rig.controller.thread_running(0), 2.0)
    assert took == pytest.approx(0.5, abs=0.002)
    assert rig.number("t1-t0") == pytest.approx(512.0, abs=2.0)


def test_am_in_a_program_waits_for_the_move(rig: Rig) -> None:
    rig.load("#A\nSP 2000\nPR 1000\nBG A\nAM A\nSB 2\nEN")
    rig.ok("XQ #A")
    took = rig.run_until(lambda: rig.controller.output(2) == 1, 2.0)
    assert took == pytest.approx(0.5 + 2000 / 256000, abs=0.003)
    assert rig.number("_TPA") == 1000.0


def test_program_output_goes_to_the_handle_that_started_it(rig: Rig) -> None:
    rig.load('#A\nv=2.5\nMG "v is", v\nMG v{F1.1}\nTP AB\nv=\nEN')
    rig.controller.execute("XQ #A", handle=5)
    rig.run(0.01)
    assert rig.messages == [
        (5, "v is 2.5000\r\n"),
        (5, " 2.5\r\n"),
        (5, " 0, 0\r\n"),
        (5, " 2.5000\r\n"),
    ]


def test_a_thread_started_by_a_program_inherits_its_handle(rig: Rig) -> None:
    rig.load('#A\nXQ #B,4\nEN\n#B\nMG "from B"\nEN')
    rig.controller.execute("XQ #A", handle=6)
    rig.run(0.01)
    assert rig.messages == [(6, "from B\r\n")]


# --- threads -------------------------------------------------------------------------


def test_threads_run_concurrently(rig: Rig) -> None:
    rig.load("#A\na=0\n#LA\na=a+1\nWT 10\nJP #LA,a<50\nEN\n#B\nb=0\n#LB\nb=b+1\nWT 20\nJP #LB\n")
    rig.ok("XQ #A,0;XQ #B,1")
    rig.run(0.2)
    assert rig.number("a") == pytest.approx(21, abs=1)
    assert rig.number("b") == pytest.approx(11, abs=1)
    assert rig.controller.thread_running(0) and rig.controller.thread_running(1)


def test_xq_on_a_running_thread_restarts_it(rig: Rig) -> None:
    rig.load("#A\nWT 1000\nx=1\nEN\n#B\nx=2\nEN")
    rig.ok("XQ #A")
    rig.run(0.01)
    rig.ok("XQ #B")
    rig.run(2.0)
    assert rig.number("x") == 2.0


def test_hx_in_a_program_halts_the_others_and_itself(rig: Rig) -> None:
    rig.load("#A\nXQ #LOOP,1\nWT 10\nHX 1\nx=1\nHX\nx=2\nEN\n#LOOP\nWT 1\nJP #LOOP")
    rig.ok("XQ #A")
    rig.run(0.1)
    assert rig.number("x") == 1.0
    assert not any(rig.controller.thread_running(n) for n in range(8))


def test_an_error_stops_only_its_thread(rig: Rig) -> None:
    rig.load("#A\nWT 5\nx=1/0\nEN\n#B\nWT 1\nJP #B")
    rig.ok("XQ #A,0;XQ #B,1")
    rig.run(0.05)
    assert not rig.controller.thread_running(0)
    assert rig.controller.thread_running(1)
    assert rig.controller.error_code == errors.OUT_OF_RANGE


def test_a_busy_loop_yields_each_tick() -> None:
    rig = make_rig(settings=GalilEmulatorSettings(instructions_per_second=10_000))
    rig.load("#A\nn=0\n#L\nn=n+1\nJP #L")
    rig.ok("XQ #A")
    rig.run(0.1)
    # The statements run at XQ, then 1000 in 0.1 s: #A, n=0, then #L, n=n+1 and JP in turn.
    executed = rig.controller.settings.xq_start_statements + 1000
    assert rig.number("n") == pytest.approx((executed - 2) / 3, abs=1)
    before = rig.number("n")
    rig.controller.tick(1000.0)
    # One long tick is capped so it cannot stall the sim loop.
    cap = rig.controller.settings.max_instructions_per_tick
    assert 0 < rig.number("n") - before <= cap // 3 + 1


def test_a_label_started_from_the_host_clears_its_output_before_the_reply(rig: Rig) -> None:
    rig.load("#A\nCB 4\nWT 100\nSB 4\nEN")
    rig.ok("SB 4")
    assert rig.reply("XQ #A;MG @OUT[4]") == b": 0.0000\r\n:"
    rig.run_until(lambda: rig.controller.output(4) == 1, 1.0)


def test_rem_is_a_comment_only_as_a_word(rig: Rig) -> None:
    _run_program(rig, "#A\nREMAIN=2\nREM REMAIN=3\nREM\nEN")
    assert rig.number("REMAIN") == 2.0


def test_busy_while_a_thread_runs_or_an_axis_moves(rig: Rig) -> None:
    # What lets the emulated cell fast-forward only while something awaits sim time.
    assert not rig.controller.busy
    rig.load("#A\nWT 100\nEN")
    rig.ok("XQ #A")
    assert rig.controller.busy
    rig.run_until(lambda: not rig.controller.thread_running(0), 1.0)
    assert not rig.controller.busy
    rig.ok("SH A;PR 1000;BG A")
    assert rig.controller.busy
    rig.run_until(lambda: not rig.controller.busy, 5.0)
    assert rig.number("_BGA") == 0.0
