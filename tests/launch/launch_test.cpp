// servo-launch's parts without DDS traffic: the processes of each composition, the controllers
// a command line selects, the latency figures and JSON documents; and the table of enum names.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "experiment/scores.h"
#include "launch/launch_options.h"
#include "launch/orchestration.h"
#include "launch/reporting.h"
#include "wire/enum_names.h"

namespace servo::launch {
namespace {

service::SystemConfig two_controllers(service::SystemConfig::Composition composition) {
  service::SystemConfig s;
  s.file = "sys.yaml";
  s.composition = composition;
  s.controllers = {"pid", "dsc"};
  return s;
}

std::vector<std::string> labels(const std::vector<ProcessPlan>& plan) {
  std::vector<std::string> out;
  for (const auto& p : plan) out.push_back(p.label);
  return out;
}

TEST(ServiceProcesses, OneProcessAServiceTheRigLast) {
  const auto plan = service_processes(
      two_controllers(service::SystemConfig::Composition::kProcesses), "e.yaml", "dsc", "launch");
  EXPECT_EQ(labels(plan), (std::vector<std::string>{"servo-supervisor", "servo-observer",
                                                    "servo-controller --id pid",
                                                    "servo-controller --id dsc", "servo-rig-sim"}));
  EXPECT_EQ(plan.front().args, (std::vector<std::string>{"--system", "sys.yaml", "--experiment",
                                                         "e.yaml", "--id", "dsc"}));
  EXPECT_EQ(plan.back().args, (std::vector<std::string>{"--system", "sys.yaml", "--experiment",
                                                        "e.yaml", "--wait-for", "launch"}));
}

TEST(ServiceProcesses, SingleProcessIsOneNodeWithTheSupervisorsAndTheRigsArguments) {
  const auto plan =
      service_processes(two_controllers(service::SystemConfig::Composition::kSingleProcess),
                        "e.yaml", "dsc", "launch");
  ASSERT_EQ(plan.size(), 1u);
  EXPECT_EQ(plan[0].program, "servo-node");
  EXPECT_EQ(plan[0].args,
            (std::vector<std::string>{"--system", "sys.yaml", "--experiment", "e.yaml", "--id",
                                      "dsc", "--wait-for", "launch"}));
}

experiment::ExperimentConfig experiment_with(std::vector<std::string> ids) {
  experiment::ExperimentConfig e;
  for (const auto& id : ids) {
    CascadeParameters c;
    c.id = id;
    e.controllers.push_back(c);
  }
  return e;
}

TEST(ControllersToRun, EveryOneOrThoseNamedInTheExperimentsOrder) {
  const auto e = experiment_with({"dsc", "pid"});
  const auto system = two_controllers(service::SystemConfig::Composition::kProcesses);
  LaunchOptions all;
  EXPECT_EQ(controllers_to_run(all, e, system), (std::vector<std::string>{"dsc", "pid"}));
  LaunchOptions some;
  some.only = {"pid"};
  EXPECT_EQ(controllers_to_run(some, e, system), (std::vector<std::string>{"pid"}));
}

TEST(ControllersToRun, AnUnknownIdIsRefusedNamingTheValidOnes) {
  const auto e = experiment_with({"dsc", "pid"});
  LaunchOptions o;
  o.experiment = "e.yaml";
  o.only = {"pid", "bogus"};
  try {
    controllers_to_run(o, e, two_controllers(service::SystemConfig::Composition::kProcesses));
    FAIL() << "bogus accepted";
  } catch (const CommandLineError& err) {
    EXPECT_STREQ(err.what(), "--controllers: unknown controller 'bogus'; e.yaml has: dsc, pid");
  }
}

TEST(ControllersToRun, OneTheSystemDoesNotStartIsRefused) {
  const auto e = experiment_with({"dsc", "pid", "dsftsc"});
  LaunchOptions o;
  EXPECT_THROW(
      controllers_to_run(o, e, two_controllers(service::SystemConfig::Composition::kProcesses)),
      CommandLineError);
}

TEST(Latency, NearestRankPercentiles) {
  std::vector<double> v;
  for (int i = 1000; i >= 1; --i) v.push_back(i);  // 1..1000, unsorted
  const LatencySummary s = summarize_latencies(v);
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.median, 500.0);
  EXPECT_EQ(s.p99, 990.0);
  EXPECT_EQ(s.p999, 999.0);
  EXPECT_EQ(s.max, 1000.0);
  EXPECT_EQ(percentile({}, 0.5), 0.0);
  EXPECT_EQ(percentile({7.0}, 0.0), 7.0);
  EXPECT_EQ(summarize_latencies({}).max, 0.0);
}

TEST(Timing, TheDocumentHoldsEveryRunInOrder) {
  TimingReport report(true);
  RunTiming t;
  t.deadline_misses = 3;
  t.latency_us.p99 = 42.5;
  t.cycles = 10;
  report.add("pid", t);
  report.add("dsc", RunTiming{});
  const auto& doc = report.document();
  EXPECT_EQ(doc["mode"], "realtime");
  EXPECT_EQ(doc["runs"]["pid"]["deadline_misses"], 3);
  EXPECT_EQ(doc["runs"]["pid"]["latency_p99_us"], 42.5);
  EXPECT_EQ(doc["runs"].begin().key(), "pid");
  EXPECT_EQ(TimingReport(false).document()["mode"], "lockstep");
  EXPECT_NE(realtime_summary_line("pid", t).find("pid: deadline misses 3"), std::string::npos);
}

TEST(Timing, NamesNeedingEscapesStayValidJson) {
  TimingReport report(false);
  report.add("a\"b\\c", RunTiming{});
  const auto back = nlohmann::json::parse(report.document().dump());
  EXPECT_TRUE(back["runs"].contains("a\"b\\c"));
}

TEST(Metrics, ARunThatSwitchedSaysWhoDroveIt) {
  nlohmann::ordered_json status;
  status["switches"] = nlohmann::ordered_json::array();
  EXPECT_TRUE(driven_by("dsftsc_feso", status).empty());  // driven by itself alone
  status["switches"].push_back({{"cycle", 20}, {"from", "dsftsc_feso"}, {"to", "pid"}});
  const auto spans = driven_by("dsftsc_feso", status);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0], std::make_pair(std::uint64_t{0}, std::string("dsftsc_feso")));
  EXPECT_EQ(spans[1], std::make_pair(std::uint64_t{20}, std::string("pid")));

  experiment::Score score{"dsftsc_feso", {{"rmse_deg", 0.0044}}, spans};
  const std::string table = experiment::format_table("sine", {score});
  EXPECT_NE(table.find("dsftsc_feso's run was driven by dsftsc_feso from cycle 0 pid from cycle "
                       "20: its figures are not dsftsc_feso's alone"),
            std::string::npos)
      << table;
  const std::string file = ::testing::TempDir() + "/driven_metrics.json";
  experiment::write_metrics_json(file, "sine", {score});
  std::ifstream in(file);
  const auto doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc["controllers"]["dsftsc_feso"]["rmse_deg"], 0.0044);
  EXPECT_EQ(doc["controllers"]["dsftsc_feso"]["driven_by"][1]["controller"], "pid");
  EXPECT_EQ(doc["controllers"]["dsftsc_feso"]["driven_by"][1]["from_cycle"], 20);
  experiment::Score alone{"pid", {{"rmse_deg", 0.004}}, {}};
  experiment::write_metrics_json(file, "sine", {alone});
  std::ifstream again(file);
  EXPECT_FALSE(nlohmann::json::parse(again)["controllers"]["pid"].contains("driven_by"));
}

TEST(EnumNames, EveryEnumeratorHasBothNamesAndParsesBack) {
  for (const auto& e : wire::kSupervisorStateNames) {
    SupervisorState parsed = SUPERVISOR_IDLE;
    EXPECT_TRUE(wire::parse_name(e.name, parsed));
    EXPECT_EQ(parsed, e.value);
    EXPECT_TRUE(wire::parse_name(e.idl_name, parsed));
    EXPECT_EQ(parsed, e.value);
    EXPECT_EQ(std::string(wire::idl_name_of(e.value)), std::string("SUPERVISOR_") + e.name);
  }
  EXPECT_STREQ(wire::name_of(SUPERVISOR_FAULT), "FAULT");
  EXPECT_STREQ(wire::name_of(supervision::SupervisorState::kArmed), "ARMED");
  EXPECT_STREQ(wire::idl_name_of(DRIVE_CURRENT), "DRIVE_CURRENT");
  EXPECT_STREQ(wire::idl_name_of(OPERATOR_SWITCH_CONTROLLER), "OPERATOR_SWITCH_CONTROLLER");
  EXPECT_STREQ(wire::name_of(static_cast<DriveMode>(99)), "UNKNOWN");
  OperatorAction a = OPERATOR_ARM;
  EXPECT_FALSE(wire::parse_name("FLY", a));
  EXPECT_EQ(a, OPERATOR_ARM);
  EXPECT_EQ(std::size(wire::kOperatorActionNames), 7u);
  EXPECT_EQ(std::size(wire::kDriveModeNames), 2u);
}

}  // namespace
}  // namespace servo::launch
