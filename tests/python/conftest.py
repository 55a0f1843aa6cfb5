"""Fixtures of the shader harness suite.

Three GL context fixtures (after moderngl's own suite): `gl_session`, one context for the whole
run; `gl`, that context checked for GL errors before and after each test; `fresh_gl`, a new
context per test. GL 4.3 core is the baseline: a machine without it fails, never skips.
"""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

from nusselt_harness import REPO_ROOT, create_context, require_no_error


@pytest.fixture(scope="session")
def gl_session():
    ctx = create_context()
    yield ctx
    ctx.release()


@pytest.fixture
def gl(gl_session):
    require_no_error(gl_session, "before the test")
    yield gl_session
    require_no_error(gl_session, "after the test")


@pytest.fixture
def fresh_gl():
    ctx = create_context()
    yield ctx
    require_no_error(ctx, "after the test")
    ctx.release()


@pytest.fixture
def rng(request):
    """A numpy generator seeded from the test's name: reproducible, different per test."""
    seed = sum(request.node.nodeid.encode()) * 2654435761 % (2**32)
    return np.random.default_rng(seed)


@pytest.fixture(scope="session")
def nusselt_bin():
    """The built C++ program (NUSSELT_BIN overrides build/bin/nusselt). Missing is a failure."""
    path = Path(os.environ.get("NUSSELT_BIN") or REPO_ROOT / "build" / "bin" / "nusselt")
    if not path.is_file():
        pytest.fail(f"{path} is missing: build the C++ side first (scripts/test does)")
    return path


@pytest.fixture
def run_nusselt(nusselt_bin):
    def run(*args: str) -> bytes:
        done = subprocess.run([str(nusselt_bin), *args], capture_output=True, timeout=120)
        if done.returncode != 0:
            raise AssertionError(f"nusselt {' '.join(args)} failed ({done.returncode}): {done.stderr.decode()}")
        return done.stdout
    return run
