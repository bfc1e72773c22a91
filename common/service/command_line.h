#pragma once
// The command-line convention of every servo program, on CLI11: the usage text starts
// "usage: PROGRAM --required VALUE ... [OPTIONS]"; --help prints it to stdout and exits 0;
// a bad command line prints "PROGRAM: reason" and the usage to stderr and exits 2.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace servo::service {

constexpr int kExitBadCommandLine = 2;

// CLI11's help with the usage line first and the required options spelled out in it.
class UsageFormatter : public CLI::Formatter {
 public:
  UsageFormatter() { label("Usage", "usage"); }

  std::string make_usage(const CLI::App* app, std::string name) const override {
    std::ostringstream out;
    out << get_label("Usage") << ": " << name;
    for (const CLI::Option* o : app->get_options()) {
      if (o->get_required() && o->nonpositional()) {
        out << ' ' << o->get_name() << ' ' << o->get_type_name();
      }
    }
    if (!app->get_options([](const CLI::Option* o) { return o->nonpositional(); }).empty()) {
      out << " [" << get_label("OPTIONS") << "]";
    }
    for (const CLI::Option* o : app->get_options()) {
      if (o->get_positional()) out << ' ' << o->get_type_name();
    }
    if (!app->get_subcommands({}).empty()) out << " COMMAND";
    out << '\n';
    return out.str();
  }

  std::string make_help(const CLI::App* app, std::string name,
                        CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::ostringstream out;
    out << make_usage(app, name) << make_description(app) << make_positionals(app)
        << make_groups(app, mode) << make_subcommands(app, mode) << '\n'
        << make_footer(app);
    return out.str();
  }
};

// An App that writes its usage the servo way.
inline void use_servo_usage(CLI::App& app) { app.formatter(std::make_shared<UsageFormatter>()); }

// A validator of numbers: `accept` says whether a finite number is in range; a text that is
// no number, or is out of range, gets "needs NEED, not 'TEXT'".
inline CLI::Validator number_check(bool (*accept)(double), const std::string& need) {
  return CLI::Validator(
      [accept, need](std::string& text) -> std::string {
        std::size_t used = 0;
        double value = 0.0;
        try {
          value = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == text.size() && std::isfinite(value) && accept(value)) return {};
        return "needs " + need + ", not '" + text + "'";
      },
      "");
}

// "--max-file-mb: needs a number >= 0, not '-3'".
inline const CLI::Validator kNonNegativeNumber =
    number_check([](double v) { return v >= 0.0; }, "a number >= 0");
inline const CLI::Validator kPositiveNumber =
    number_check([](double v) { return v > 0.0; }, "a positive number");
inline const CLI::Validator kPositiveWholeNumber =
    number_check([](double v) { return v >= 1.0 && v == std::floor(v); }, "a whole number >= 1");

// The reason a parse failed, in words: an argument CLI11 did not expect is named as
// "unknown option --x" (or "unexpected argument 'x'"), the rest as CLI11 says it.
inline std::string parse_failure(const CLI::App& app, const CLI::ParseError& e) {
  if (dynamic_cast<const CLI::ExtrasError*>(&e) != nullptr) {
    const std::vector<std::string> extras = app.remaining();
    if (!extras.empty()) {
      const std::string& first = extras.front();
      return first.size() > 1 && first[0] == '-' ? "unknown option " + first
                                                 : "unexpected argument '" + first + "'";
    }
  }
  return e.what();
}

// --controllers ID,ID,...: a comma-separated list of controller ids.
inline CLI::Option* add_controllers_option(CLI::App& app, std::vector<std::string>& ids,
                                           const std::string& help) {
  return app.add_option("--controllers", ids, help)->type_name("ID,ID,...")->delimiter(',');
}

// A list option ("--controllers a,b"): its empty items ("a,,b") dropped. Given with no item at
// all (--controllers "") it is a bad command line when `refuse_none`.
inline void drop_empty_items(const CLI::App& app, const std::string& option,
                             std::vector<std::string>& items, bool refuse_none) {
  const bool given = app.count(option) > 0;
  std::vector<std::string> kept;
  for (std::string& item : items)
    if (!item.empty()) kept.push_back(std::move(item));
  items = std::move(kept);
  if (refuse_none && given && items.empty()) {
    std::fprintf(stderr, "%s: %s needs at least one id\n%s", app.get_name().c_str(), option.c_str(),
                 app.help().c_str());
    std::exit(kExitBadCommandLine);
  }
}

// Parses `argv` into the options bound to `app`; returns only when the command line is good.
inline void parse_or_exit(CLI::App& app, int argc, char** argv) {
  use_servo_usage(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n%s", app.get_name().c_str(), parse_failure(app, e).c_str(),
                 app.help().c_str());
    std::exit(kExitBadCommandLine);
  }
}

}  // namespace servo::service
