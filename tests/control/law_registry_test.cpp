// The control-law registry: the laws it holds, the refusal of a name it does
// not hold, and its worked example (the PD law of docs/design.md) built from
// the shipped controller set and run in closed loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "config/config_node.h"
#include "control/cascade_controller.h"
#include "control/law_registry.h"
#include "control/units.h"
#include "experiment/closed_loop_run.h"
#include "experiment/experiment_config.h"
#include "experiment/parameter_files.h"
#include "experiment/scores.h"

namespace servo {
namespace {

const std::string kConfig = SERVO_CONFIG_DIR;

experiment::ExperimentConfig sine() {
  return experiment::load_experiment(kConfig + "/experiments/sine.yaml");
}

// The shipped set's `pd` entry, read the way every program reads it.
CascadeParameters shipped_pd(const experiment::ExperimentConfig& e) {
  const experiment::ControllerSet set =
      experiment::load_controller_set(e.controller_set_file, e.nominal, e.base_period);
  const CascadeParameters* pd = set.find("pd");
  if (!pd) throw std::runtime_error("no pd entry in " + e.controller_set_file);
  return *pd;
}

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(LawRegistry, HoldsThePapersLawsAndTheExampleEachOnceAndBuildable) {
  const std::vector<std::string> names = law_names();
  for (const char* law : {"dsftsc", "dsc", "proportional", "pd"})
    EXPECT_NE(std::find(names.begin(), names.end(), law), names.end()) << law;
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const LawEntry& law : registered_laws()) EXPECT_NE(law.make, nullptr) << law.name;
  EXPECT_EQ(known_laws(), "dsftsc, dsc, proportional, pd");
}

TEST(LawRegistry, AnUnregisteredLawIsRefusedByFileAndKeyWithTheRegisteredOnes) {
  const experiment::ExperimentConfig e = sine();
  std::string text = text_of(e.controller_set_file);
  const std::string from = "{id: dsc, law: dsc}";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "{id: dsc, law: dcs}");
  const config::ConfigNode root = config::ConfigNode::from_string(text, "broken_set.yaml");
  try {
    experiment::read_controller_set(root, e.nominal, e.base_period);
    FAIL() << "law dcs was accepted";
  } catch (const config::ConfigError& error) {
    const std::string why = error.what();
    EXPECT_EQ(error.file(), "broken_set.yaml");
    EXPECT_NE(error.key().find("law"), std::string::npos) << error.key();
    EXPECT_NE(why.find("no control law 'dcs'"), std::string::npos) << why;
    EXPECT_NE(why.find(known_laws()), std::string::npos) << why;
    EXPECT_NE(why.find("did you mean 'dsc'"), std::string::npos) << why;
  }
}

TEST(LawRegistry, ACascadeOfAnUnregisteredLawIsRefusedWithTheRegisteredOnes) {
  CascadeParameters c;
  c.id = "mine";
  c.law = "lqr";
  try {
    CascadeController controller(c, 0.001);
    FAIL() << "law lqr was built";
  } catch (const std::invalid_argument& error) {
    const std::string why = error.what();
    EXPECT_NE(why.find("controller mine: no control law 'lqr'"), std::string::npos) << why;
    EXPECT_NE(why.find(known_laws()), std::string::npos) << why;
  }
}

// The example's block is read into the law's settings; a missing key is
// named by file and key like any other.
TEST(PdLaw, ItsBlockIsReadAndAMissingGainIsNamed) {
  const experiment::ExperimentConfig e = sine();
  const CascadeParameters pd = shipped_pd(e);
  EXPECT_EQ(pd.law, "pd");
  EXPECT_EQ(pd.position_period_cycles, 1);  // the base rate, like the proportional law
  EXPECT_GT(pd.settings.at("kp_per_s"), 0.0);
  EXPECT_GT(pd.settings.at("kd"), 0.0);

  std::string text = text_of(e.controller_set_file);
  const std::string from = "  kd: ";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "  damping_ratio: ");
  try {
    experiment::read_controller_set(config::ConfigNode::from_string(text, "set.yaml"), e.nominal,
                                    e.base_period);
    FAIL() << "a pd block without kd was accepted";
  } catch (const config::ConfigError& error) {
    EXPECT_EQ(error.key(), "pd.kd") << error.what();
  }
}

// w_md = N (kp e + kd de/dt): each term on its own, so that a sign or a
// missing term of either shows.
TEST(PdLaw, CommandsTheGearTimesKpErrorPlusKdErrorRate) {
  const experiment::ExperimentConfig e = sine();
  const CascadeParameters pd = shipped_pd(e);
  const double kp = pd.settings.at("kp_per_s");
  const double kd = pd.settings.at("kd");
  const double n = pd.nominal.gear_ratio;

  ControlInputs in;
  in.reference = 0.02;
  in.measured.load_position = 0.01;  // e = 0.01 rad, de/dt = 0
  CascadeController position_only(pd, e.base_period);
  position_only.seed(in, 0.0);
  EXPECT_DOUBLE_EQ(position_only.step(in).speed_command, n * kp * 0.01);

  in = ControlInputs{};
  in.reference_rate = 0.5;
  in.measured.load_speed = 0.3;  // e = 0, de/dt = 0.2 rad/s
  CascadeController rate_only(pd, e.base_period);
  rate_only.seed(in, 0.0);
  EXPECT_DOUBLE_EQ(rate_only.step(in).speed_command, n * kd * 0.2);
}

// On the sine the PD loop is of type 1: at steady state the load follows the
// reference rate r with the lag e = r / kp (kd's term vanishes once x' = x_d'),
// so the largest error is A w / kp. Measured: 2.357 deg against 2.356 deg for
// kp = 40 /s; a sign error of kp diverges (~950 deg).
TEST(PdLaw, TracksTheSineWithTheLagOfATypeOneLoop) {
  const experiment::ExperimentConfig e = sine();
  const CascadeParameters pd = shipped_pd(e);
  ASSERT_EQ(e.reference.kind, ReferenceProfile::Kind::kSine);
  const double lag_deg = e.reference.amplitude * e.reference.frequency /
                         pd.settings.at("kp_per_s") * units::kDegPerRad;
  const experiment::Score s =
      experiment::score_tracking(e, pd.id, experiment::run_closed_loop(e, pd));
  EXPECT_NEAR(s.get("mae_deg"), lag_deg, 0.03 * lag_deg);
  // A sine's RMS is its peak over sqrt(2).
  EXPECT_NEAR(s.get("rmse_deg"), lag_deg / std::sqrt(2.0), 0.05 * lag_deg);
  EXPECT_LT(s.get("fault_time_s"), 0.0);  // never tripped
}

}  // namespace
}  // namespace servo
