"""The harness's loader follows the rules of engine/gl/shader_source.h and produces the same
bytes as the C++ loader for every shader, every define combination and the edge cases."""
import subprocess

import pytest

from nusselt_harness import SHADER_ROOT, ShaderError, expand_shader, map_log_to_files
from shader_tree import DEFINE_COMBINATIONS, stage_files


def write(root, name, text, newline="\n"):
    path = root / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(text.replace("\n", newline).encode())


def define_args(defines):
    return [arg for key, value in defines.items() for arg in ("-D", f"{key}={value}" if value else key)]


def test_defines_follow_the_version_line_sorted(tmp_path):
    write(tmp_path, "a.comp", "#version 430\nvoid main() {}\n")
    s = expand_shader(tmp_path, "a.comp", {"ZETA": "2", "ALPHA": "", "MID": "1.5"})
    assert s.text == "#version 430\n#define ALPHA\n#define MID 1.5\n#define ZETA 2\n#line 2 0\nvoid main() {}\n"


def test_includes_once_with_line_directives(tmp_path):
    write(tmp_path, "b.glsl", "int b;\n")
    write(tmp_path, "a.glsl", '#include "b.glsl"\nint a;\n')
    write(tmp_path, "m.comp", '#version 430\n#include "a.glsl"\n#include "b.glsl"\nvoid main() {}\n')
    s = expand_shader(tmp_path, "m.comp")
    assert s.text == "#version 430\n#line 2 0\n#line 1 1\n#line 1 2\nint b;\n#line 2 1\nint a;\n#line 3 0\n\nvoid main() {}\n"
    assert s.files == ["m.comp", "a.glsl", "b.glsl"]


@pytest.mark.parametrize("text, message", [
    ("// no version\n", "m.comp:1: the first line must be #version"),
    ("", "m.comp:1: the first line must be #version"),
    ('#version 430\n#include "nowhere.glsl"\n', 'm.comp:2: cannot open include "nowhere.glsl"'),
    ("#version 430\n#include common.glsl\n", "m.comp:2: malformed #include"),
    ('#version 430\n#include "../up.glsl"\n', "m.comp:2: include path"),
    ('#version 430\n#include "/abs.glsl"\n', "m.comp:2: include path"),
])
def test_errors_name_file_and_line(tmp_path, text, message):
    write(tmp_path, "m.comp", text)
    with pytest.raises(ShaderError, match=message.replace("(", r"\(")):
        expand_shader(tmp_path, "m.comp")


def test_include_cycle_names_its_chain(tmp_path):
    write(tmp_path, "a.glsl", '#include "b.glsl"\n')
    write(tmp_path, "b.glsl", '\n#include "a.glsl"\n')
    write(tmp_path, "m.comp", '#version 430\n#include "a.glsl"\n')
    with pytest.raises(ShaderError) as error:
        expand_shader(tmp_path, "m.comp")
    assert str(error.value) == "b.glsl:2: include cycle: m.comp -> a.glsl -> b.glsl -> a.glsl"


def test_deep_include_chains_are_refused_as_the_engine_refuses_them(tmp_path, run_nusselt, nusselt_bin):
    for i in range(99):
        write(tmp_path, f"d{i}.glsl", f'#include "d{i + 1}.glsl"\n')
    write(tmp_path, "d99.glsl", "int end;\n")
    write(tmp_path, "m.comp", '#version 430\n#include "d0.glsl"\n')
    message = "d62.glsl:1: includes nested more than 64 deep (from m.comp)"
    with pytest.raises(ShaderError) as error:
        expand_shader(tmp_path, "m.comp")
    assert str(error.value) == message
    done = subprocess.run([str(nusselt_bin), "shader", "m.comp", "--shaders", str(tmp_path)], capture_output=True,
                          text=True, timeout=60)
    assert done.returncode != 0 and message in done.stdout + done.stderr
    write(tmp_path, "n.comp", '#version 430\n#include "d37.glsl"\n')  # 63 includes deep: expanded
    assert run_nusselt("shader", "n.comp", "--shaders", str(tmp_path)) == expand_shader(tmp_path, "n.comp").text.encode()


def test_invalid_defines_are_rejected(tmp_path):
    write(tmp_path, "a.comp", "#version 430\n")
    with pytest.raises(ShaderError, match="invalid define name '1BAD'"):
        expand_shader(tmp_path, "a.comp", {"1BAD": "x"})
    with pytest.raises(ShaderError, match="contains a line break"):
        expand_shader(tmp_path, "a.comp", {"OK": "a\nb"})


def test_log_mapping_names_files():
    from nusselt_harness import ExpandedShader
    s = ExpandedShader("", ["top.comp", "lib/inc.glsl"])
    assert map_log_to_files("1:4(10): error: bad", s) == "lib/inc.glsl:4:10: error: bad"
    assert map_log_to_files("0(7) : error C0000: bad", s) == "top.comp:7: error C0000: bad"
    assert map_log_to_files("ERROR: 1:3: 'x' : undeclared", s) == "ERROR: lib/inc.glsl:3: 'x' : undeclared"


@pytest.mark.parametrize("name", stage_files())
@pytest.mark.parametrize("defines", DEFINE_COMBINATIONS, ids=lambda d: ",".join(d) or "none")
def test_same_bytes_as_the_cpp_loader(run_nusselt, name, defines):
    python = expand_shader(SHADER_ROOT, name, defines)
    cpp_text = run_nusselt("shader", name, "--shaders", str(SHADER_ROOT), *define_args(defines))
    cpp_files = run_nusselt("shader", name, "--shaders", str(SHADER_ROOT), "--files", *define_args(defines))
    assert cpp_text == python.text.encode()
    assert cpp_files.decode().splitlines() == [f"{i} {f}" for i, f in enumerate(python.files)]


def test_same_bytes_as_the_cpp_loader_on_edge_cases(tmp_path, run_nusselt):
    """CRLF, no final newline, repeated and nested includes, system includes, blank files."""
    write(tmp_path, "lib/empty.glsl", "")
    write(tmp_path, "lib/b.glsl", "int b;", newline="\r\n")
    write(tmp_path, "lib/a.glsl", '#include "lib/b.glsl"\n\n#include "lib/empty.glsl"\nint a;\n\n', newline="\r\n")
    write(tmp_path, "top.comp", '#version 430 core\n#ifdef __cplusplus\n#include <cstdint>\n#endif\n'
                                '  #  include "lib/a.glsl"  \n#include "lib/b.glsl"\nvoid main() {}')
    for defines in DEFINE_COMBINATIONS:
        python = expand_shader(tmp_path, "top.comp", defines)
        assert run_nusselt("shader", "top.comp", "--shaders", str(tmp_path), *define_args(defines)) == python.text.encode()
