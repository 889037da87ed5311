#pragma once
// The command-line conventions uwx and uwx-rp share, on top of CLI11: the help opens with the
// version line and the program's own synopsis, --version names the git commit, a repeated
// option takes its last value, and every bad command line is one UsageError (exit code 2).
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "core/version.hpp"
#include "io/config_error.hpp"

namespace uwx::cli {

/// A command line that cannot be run: bad input (exit code 2); the message names the option.
struct UsageError : ConfigError {
  using ConfigError::ConfigError;
};

/// `text` broken at spaces into lines of at most `width` characters (a longer word stays whole).
inline std::string wrapped(const std::string& text, std::size_t width) {
  std::string out, line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      out += line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  return out + line;
}

/// CLI11's help, with the usage part replaced by the synopsis as written (CLI11 would print
/// "Usage: uwx [OPTIONS] CASE.yaml", which hides which options go together) and the option
/// descriptions wrapped to the page.
class SynopsisFormatter : public CLI::Formatter {
 public:
  static constexpr std::size_t kPageWidth = 100;

  explicit SynopsisFormatter(std::string synopsis) : synopsis_(std::move(synopsis)) {}
  std::string make_usage(const CLI::App*, std::string) const override { return synopsis_ + "\n"; }
  std::string make_option_desc(const CLI::Option* opt) const override {
    return wrapped(CLI::Formatter::make_option_desc(opt), kPageWidth - get_column_width());
  }
  // A positional's name says what it takes (CLI11 would add its type and "...").
  std::string make_option_opts(const CLI::Option* opt) const override {
    return opt->get_positional() ? "" : CLI::Formatter::make_option_opts(opt);
  }

 private:
  std::string synopsis_;
};

class CommandLine {
 public:
  /// `synopsis`: the usage lines, starting "usage: <program> ".
  CommandLine(const std::string& program, std::string synopsis)
      : app_(version_line(program), program), program_(program), synopsis_(std::move(synopsis)) {
    auto formatter = std::make_shared<SynopsisFormatter>(synopsis_);
    formatter->column_width(24);
    app_.formatter(formatter);
    app_.set_help_flag("-h,--help", "print this help and exit");
    app_.set_version_flag("--version", version_line(program), "print the version and exit");
    app_.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    // Unknown options are collected (rather than thrown as CLI11's ExtrasError) so that the
    // message can name the first one.
    app_.allow_extras();
  }

  CLI::App& app() { return app_; }

  /// Parses argv. Returns the text to print for --help or --version (then exit 0), nullopt to
  /// run; throws UsageError for a bad command line.
  std::optional<std::string> parse(int argc, char** argv) {
    // "--opt=" gives no value; CLI11 would take the next argument as it.
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      if (arg.size() > 3 && arg.rfind("--", 0) == 0 && arg.back() == '=')
        throw usage_error(arg.substr(0, arg.size() - 1) + ": needs a value after the =");
    }
    try {
      app_.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      return app_.help();
    } catch (const CLI::CallForVersion& e) {
      return std::string(e.what()) + "\n";
    } catch (const CLI::ValidationError& e) {
      throw UsageError(e.what());  // a bad value: the message names the option and the value
    } catch (const CLI::ParseError& e) {
      throw usage_error(e.what());
    }
    for (const std::string& arg : app_.remaining())
      if (arg != "--") throw usage_error("unknown option " + arg);
    return std::nullopt;
  }

  /// A UsageError whose message is followed by the synopsis and a pointer to --help.
  UsageError usage_error(const std::string& what) const {
    return UsageError(what + "\n" + synopsis_ + "\n(" + program_ + " --help lists the options)");
  }

 private:
  CLI::App app_;
  std::string program_, synopsis_;
};

}  // namespace uwx::cli
