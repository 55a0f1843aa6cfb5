"""Where the repository and its shader tree are (NUSSELT_SHADERS overrides, as in C++)."""
import os
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[2]
SHADER_ROOT = Path(os.environ.get("NUSSELT_SHADERS") or REPO_ROOT / "shaders")
