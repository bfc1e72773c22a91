#pragma once
// The command-line convention of every servo program, on CLI11: the usage text starts
// "usage: PROGRAM --required VALUE ... [OPTIONS]"; --help prints it to stdout and exits 0;
// a bad command line prints "PROGRAM: reason" and the usage to stderr and exits 2.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <string>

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
      if (o->get_positional()) out << ' ' << make_option_usage(o);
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

// Parses `argv` into the options bound to `app`; returns only when the command line is good.
inline void parse_or_exit(CLI::App& app, int argc, char** argv) {
  use_servo_usage(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);
    std::exit(0);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s\n%s", app.get_name().c_str(), e.what(), app.help().c_str());
    std::exit(kExitBadCommandLine);
  }
}

}  // namespace servo::service
