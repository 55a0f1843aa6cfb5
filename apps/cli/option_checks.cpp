// Option checks and the unknown-subcommand message (see option_checks.h).
#include "apps/cli/option_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "shaders/gpu_layout.h"

namespace nusselt::cli {
namespace {

constexpr const char* kWhole = "WHOLE";
constexpr const char* kFinite = "FINITE";

// Empty if `text` is a whole number in [lo, hi]; else what is wrong with it.
std::string check_whole(const std::string& text, long long lo, long long hi) {
  std::size_t i = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  bool digits = i < text.size();
  for (std::size_t k = i; k < text.size(); ++k) digits = digits && text[k] >= '0' && text[k] <= '9';
  if (!digits) return fmt::format("expected a whole number, got '{}'", text);
  errno = 0;
  const long long value = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || value < lo || value > hi) return fmt::format("{} is not from {} to {}", text, lo, hi);
  return {};
}

// Empty if `text` is a finite decimal number in [lo, hi]; else what is wrong with it. strtod alone
// would also take hexadecimal ("0x10" as 16), "nan" and "infinity".
std::string check_finite(const std::string& text, double lo, double hi) {
  if (text.find_first_not_of("0123456789+-.eE") != std::string::npos)
    return fmt::format("expected a finite number, got '{}' (decimal only)", text);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    return fmt::format("expected a finite number, got '{}'", text);
  if (value < lo || value > hi) return fmt::format("{} is not from {:.6g} to {:.6g}", text, lo, hi);
  return {};
}

bool has_validator(CLI::Option* option, const char* name) {
  try {
    return option->get_validator(name) != nullptr;
  } catch (const CLI::OptionNotFound&) {
    return false;
  }
}

void check_options(CLI::App& app) {
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size() == 0) continue;  // a flag
    option->capture_default_str();
    if (has_validator(option, kWhole) || has_validator(option, kFinite)) continue;
    const std::string type = option->get_type_name();
    // No range of its own: the conversion to the option's type refuses what does not fit.
    if (type == "INT") option->check(whole_in(-(1LL << 62), 1LL << 62, "whole"));
    else if (type == "UINT") option->check(whole_in(0, 1LL << 62, "whole >= 0"));
    else if (type == "FLOAT") option->check(finite_in(-HUGE_VAL, HUGE_VAL));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) check_options(*sub);
}

}  // namespace

std::vector<int> view_resolutions() {
  return {std::begin(gpu::kViewResolutions), std::end(gpu::kViewResolutions)};
}

CLI::Validator whole_in(long long lo, long long hi, const std::string& help) {
  return CLI::Validator([lo, hi](std::string& text) { return check_whole(text, lo, hi); },
                        help.empty() ? fmt::format("in [{} - {}]", lo, hi) : help, kWhole);
}

CLI::Validator finite_in(double lo, double hi) {
  const std::string range = std::isinf(lo) && std::isinf(hi) ? "finite" : fmt::format("in [{:.6g} - {:.6g}]", lo, hi);
  return CLI::Validator([lo, hi](std::string& text) { return check_finite(text, lo, hi); }, range, kFinite);
}

CLI::Validator output_file(const std::vector<std::string>& extensions) {
  std::string names;
  for (std::size_t i = 0; i < extensions.size(); ++i)
    names += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
  return CLI::Validator(
      [extensions, names](std::string& text) -> std::string {
        const std::filesystem::path path(text);
        bool known = false;
        for (const std::string& e : extensions) known = known || path.extension() == e;
        if (!known) return fmt::format("{}: the output must end in {}", text, names);
        std::error_code ec;
        if (std::filesystem::is_directory(path, ec)) return fmt::format("{}: is a folder, not a file", text);
        return {};
      },
      "file " + names);
}

void check_numbers(CLI::App& app) { check_options(app); }

std::string unknown_subcommand(CLI::App& app, int argc, const char* const* argv) {
  CLI::App* at = &app;
  std::string path = app.get_name().empty() ? "nusselt" : app.get_name();
  for (int i = 1; i < argc; ++i) {
    const std::string token = argv[i];
    if (token.empty() || token[0] == '-') return {};  // an option: CLI11's own checks follow
    const std::vector<CLI::App*> subs = at->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty()) return {};  // a positional argument of the command
    CLI::App* next = nullptr;
    std::string names;
    for (CLI::App* sub : subs) {
      if (sub->check_name(token)) next = sub;
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (next == nullptr) return fmt::format("'{}' is not a command of {}: one of {}", token, path, names);
    path += " " + next->get_name();
    at = next;
  }
  return {};
}

}  // namespace nusselt::cli
