#include "service/service_args.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace servo::service {

ServiceArgs parse_service_args(int argc, char** argv, const char* usage, bool needs_id) {
  ServiceArgs a;
  auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "%s: %s\n%s", argv[0], why.c_str(), usage);
    std::exit(2);
  };
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::fputs(usage, stdout);
      std::exit(0);
    }
    std::string* target = nullptr;
    if (arg == "--system") target = &a.system;
    if (arg == "--experiment") target = &a.experiment;
    if (arg == "--config") target = &a.config;
    if (arg == "--id") target = &a.id;
    if (arg == "--wait-for") target = &a.wait_for;
    if (arg == "--bus") target = &a.bus;
    if (arg == "--trace") target = &a.trace;
    if (!target) fail("unknown option " + arg);
    if (i + 1 >= argc) fail(arg + " needs a value");
    *target = argv[++i];
  }
  if (a.system.empty()) fail("--system is required");
  if (a.experiment.empty()) fail("--experiment is required");
  if (needs_id && a.id.empty()) fail("--id is required");
  return a;
}

}  // namespace servo::service
