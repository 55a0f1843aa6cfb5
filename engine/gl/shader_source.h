// The Nusselt shader loader's text rules, shared exactly with the Python harness
// (harness/nusselt_harness/shader_source.py; a test compares the two byte for byte):
//  1. Files are read from the shader root (shaders/); CRLF becomes LF; output ends with LF.
//  2. The top file's first line must be `#version ...`. It is kept first, followed by one
//     `#define NAME VALUE` line per injected define (sorted by name; `#define NAME` when the
//     value is empty), then `#line 2 0`.
//  3. `#include "path"` (alone on its line) is resolved relative to the shader root, never the
//     including file. Each file is included once: the first include is replaced by
//     `#line 1 ID`, the file's expanded lines and `#line NEXT PARENT_ID`; later includes of it by
//     an empty line. ID is the file's index in ExpandedShader::files (the top file is 0).
//     `#include <...>` lines pass through untouched: they belong to the C++ side of headers
//     shared with C++ and must sit inside `#ifdef __cplusplus`.
//  4. Errors: a missing first-line #version, #version in an included file, a malformed
//     include, an absolute path or a `..`/`.` component, a missing file, an include cycle, an
//     invalid define name or a define value with a line break. Each names file and line.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace nusselt::gl {

using ShaderDefines = std::map<std::string, std::string>;

struct ExpandedShader {
  std::string text;                // what goes to glShaderSource
  std::vector<std::string> files;  // root-relative paths, indexed by #line source number
};

// Expands `name` (root-relative). Throws ShaderError naming file and line on any rule above.
ExpandedShader expand_shader(const std::filesystem::path& root, const std::string& name,
                             const ShaderDefines& defines = {});

// Rewrites a compiler log's "source:line" references (Mesa, NVIDIA and glslang formats) into
// "file:line" using the expansion's file table.
std::string map_log_to_files(std::string_view log, const ExpandedShader& shader);

// The shader root: $NUSSELT_SHADERS if set, else the source tree's shaders/ (set at build time).
std::filesystem::path default_shader_root();

}  // namespace nusselt::gl
