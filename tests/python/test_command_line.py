"""The command line's shared checks (apps/cli/option_checks.h): every numeric option of every
subcommand shows its default and what it accepts in --help, refuses what its variable cannot mean
(NaN, infinities, "1e3" for an integer) with a message that names the option, before any work;
output paths are checked before any work; and a subcommand that does not exist is named."""
import os
import re
import subprocess

import pytest

COMMANDS = [["game"], ["import"], ["irradiance"], ["reference"], ["trace"], ["scene", "info"], ["scene", "flatten"],
            ["scene", "export"], ["selftest"], ["shader"], ["info"]]
OPTION = re.compile(r"^\s+(?:-\w,)?(--[\w-]+) (INT|UINT|FLOAT)(.*?)(?:\s{2,}|$)")  # what follows the type


def numeric_options(nusselt_bin, command):
    done = subprocess.run([str(nusselt_bin), *command, "--help"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    return [m.groups() for m in map(OPTION.match, done.stdout.splitlines()) if m]


def test_help_shows_each_numeric_options_default_and_what_it_accepts(nusselt_bin):
    seen = 0
    for command in COMMANDS:
        for name, kind, rest in numeric_options(nusselt_bin, command):
            seen += 1
            # ":in [lo - hi]", ":{8,16,32,64}", ":finite" or ":whole", then "=default"
            assert re.fullmatch(r":(in \[.+ - .+\]|\{.+\}|finite|whole( >= 0)?)=\S+", rest), (command, name, rest)
    assert seen >= 40  # every subcommand's numbers, not a parse that found none


@pytest.mark.parametrize("command", [c for c in COMMANDS if c not in (["selftest"], ["shader"], ["info"])])
def test_numeric_options_refuse_what_they_cannot_mean(nusselt_bin, tmp_path, command):
    for name, kind, accepts in numeric_options(nusselt_bin, command):
        if "{" in accepts:
            continue  # a set of allowed values (--res): CLI11's own check names it
        bad = ["nan", "inf", "-inf", "1x", "0x10"] if kind == "FLOAT" else ["1e3", "2.5", "0x10", ""]
        for value in bad:
            done = subprocess.run([str(nusselt_bin), *command, name, value], capture_output=True, text=True,
                                  timeout=60, cwd=tmp_path)
            said = done.stderr + done.stdout
            assert done.returncode != 0, (command, name, value)
            assert name in said and ("finite number" if kind == "FLOAT" else "whole number") in said, said
    assert not any(tmp_path.iterdir())  # refused before any work


def test_values_outside_an_options_range_are_refused_with_the_range(nusselt_bin):
    done = subprocess.run([str(nusselt_bin), "irradiance", "--stride", "0"], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "--stride: 0 is not from 1 to 1073741824" in done.stderr + done.stdout
    done = subprocess.run([str(nusselt_bin), "game", "--lod-scale", "1e9"], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "--lod-scale: 1e9 is not from 0.001 to 1000" in done.stderr + done.stdout


def test_a_bad_gl_backend_variable_fails_only_what_opens_a_context_and_says_so(nusselt_bin):
    env = {**os.environ, "NUSSELT_GL_BACKEND": "bogus"}
    for args in (["--help"], ["scene", "list"], ["selftest", "--help"]):
        done = subprocess.run([str(nusselt_bin), *args], capture_output=True, text=True, timeout=60, env=env)
        assert done.returncode == 0, (args, done.stderr)
    done = subprocess.run([str(nusselt_bin), "selftest"], capture_output=True, text=True, timeout=60, env=env)
    assert done.returncode == 1 and "NUSSELT_GL_BACKEND: unknown GL backend 'bogus'" in done.stderr + done.stdout


@pytest.mark.parametrize("args, message", [
    (["frobnicate"], "'frobnicate' is not a command of nusselt: one of game, import, info, irradiance"),
    (["scene", "frob"], "'frob' is not a command of nusselt scene: one of list, info, flatten, export"),
])
def test_an_unknown_subcommand_is_named(nusselt_bin, args, message):
    done = subprocess.run([str(nusselt_bin), *args], capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and message in done.stderr + done.stdout, done.stderr


@pytest.mark.parametrize("args, message", [
    (["irradiance", "valley", "--out", "x.txt"], "--out: x.txt: the output must end in .npy or .csv"),
    (["reference", "valley", "--out", "x.json"], "--out: x.json: the output must end in .npy or .csv"),
    (["trace", "valley", "--out", "x.bmp"], "--out: x.bmp: the output must end in .png or .ppm"),
    (["import", "in.obj", "-o", "x.ply"], "--out: x.ply: the output must end in .numeta"),
    (["scene", "export", "valley", "x.yaml"], "OUT: x.yaml: the output must end in .json"),
    (["game", "--screenshot", "x.jpg"], "--screenshot: x.jpg: the output must end in .png"),
    (["irradiance", "valley", "--out", "folder.npy"], "--out: folder.npy: is a folder, not a file"),
])
def test_output_paths_are_checked_before_any_work(nusselt_bin, tmp_path, args, message):
    (tmp_path / "folder.npy").mkdir()
    done = subprocess.run([str(nusselt_bin), *args], capture_output=True, text=True, timeout=20, cwd=tmp_path)
    assert done.returncode != 0 and message in done.stderr + done.stdout, done.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["folder.npy"]  # nothing written, and the valley not lit
