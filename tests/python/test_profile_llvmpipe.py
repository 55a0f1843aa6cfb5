"""The llvmpipe profiler's loop finder (nusselt_harness.profile_llvmpipe) on hand-assembled code."""
import shutil

import pytest

from nusselt_harness.profile_llvmpipe import lane_loops


@pytest.mark.skipif(shutil.which("objdump") is None, reason="objdump (binutils) is not installed")
def test_a_lane_loop_runs_from_its_counter_reset_to_its_exit(tmp_path):
    reset = bytes.fromhex("c7471000000000")  # movl $0x0,0x10(%rdi): the lane counter
    body = bytes.fromhex("90") * 5            # the lane's turn
    test = bytes.fromhex("83f808")            # cmp $0x8,%eax
    exit_jump = bytes.fromhex("7302")         # jae +2: out of the loop
    after = bytes.fromhex("9090c3")           # nop; nop; ret
    code = reset + body + test + exit_jump + after
    start = 0x1000
    order, text, loops = lane_loops(start, code, str(tmp_path))
    end = start + len(reset + body + test + exit_jump) + 2
    assert loops == [(start, end)]
    assert text[order[0]].startswith("movl")
    # without the counter's reset it is no lane loop
    assert lane_loops(start, body + test + exit_jump + after, str(tmp_path))[2] == []
