// The checks the command line's options share, so that each refuses what its variable cannot
// mean with a message that names the option (CLI11 puts its name first) and what it accepts,
// before any work: CLI11 itself reads "nan" and "inf" into a double without complaint, lets a
// range check pass a NaN, and reports "1e3" given to an integer as "not in range"; an output's
// wrong extension was found only when the result was written.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace nusselt::cli {

// A whole number written as one (decimal digits after an optional sign) in [lo, hi]; `help` is
// what the help shows after the type (default: the range).
CLI::Validator whole_in(long long lo, long long hi, const std::string& help = {});

// A finite number in [lo, hi].
CLI::Validator finite_in(double lo, double hi);

// An output file's path: it ends in one of `extensions` (as written, e.g. ".npy") and is not a
// folder.
CLI::Validator output_file(const std::vector<std::string>& extensions);

// The hemisphere view resolutions the kernel is built for (gpu::kViewResolutions), for a --res
// option's IsMember check.
std::vector<int> view_resolutions();

// Gives every numeric option of `app` and of its subcommands that has neither check above the
// plain one for its type (a whole number, a finite number), and makes the help of every option show
// its default. Call it once every command is added, before parsing.
void check_numbers(CLI::App& app);

// Empty, or what is wrong when the command line names a subcommand that does not exist, such as
// "'frobnicate' is not a command of nusselt: one of game, import, ..." (CLI11 only says that one is
// required).
std::string unknown_subcommand(CLI::App& app, int argc, const char* const* argv);

}  // namespace nusselt::cli
