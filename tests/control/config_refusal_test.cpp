#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "config/config_node.h"
#include "experiment/experiment_config.h"
#include "experiment/parameter_files.h"

namespace servo::experiment {
namespace {

namespace fs = std::filesystem;
const std::string kConfig = SERVO_CONFIG_DIR;

// Copies the shipped config tree to a scratch folder so that one file can
// be broken without touching the others.
class ConfigRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("servo_cfg_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::copy(kConfig, dir_, fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void replace(const std::string& file, const std::string& from, const std::string& to) {
    const fs::path p = dir_ / file;
    std::ifstream in(p);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in " << file;
    text.replace(at, from.size(), to);
    std::ofstream(p) << text;
  }

  // Loads the sine experiment and returns the refusal's message.
  std::string refusal(const std::string& experiment = "experiments/sine.yaml") {
    try {
      load_experiment((dir_ / experiment).string());
    } catch (const config::ConfigError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(ConfigRefusal, ShippedExperimentsLoad) {
  for (const char* name : {"sine", "sine_inertia", "step_disturbance", "modeling_step",
                           "modeling_sine", "open_loop_current"}) {
    EXPECT_EQ(refusal(std::string("experiments/") + name + ".yaml"), "") << name;
  }
}

TEST_F(ConfigRefusal, UnknownKeyIsRefusedWithFileAndKey) {
  replace("experiments/sine.yaml", "duration_s: 10", "duration_s: 10\ndurration_s: 11");
  const std::string why = refusal();
  EXPECT_NE(why.find("sine.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'durration_s'"), std::string::npos) << why;
  EXPECT_NE(why.find("unknown key"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, UnknownKeyNamesTheKeyItIsClosestTo) {
  replace("experiments/sine.yaml", "duration_s: 10", "duration_s: 10\ndurration_s: 11");
  EXPECT_NE(refusal().find("key 'durration_s': unknown key (did you mean 'duration_s'?)"),
            std::string::npos)
      << refusal();
}

// A typo of a required key is reported as the typo, not only as the key it left missing.
TEST_F(ConfigRefusal, TypoOfARequiredKeyIsNamedBeforeTheMissingKey) {
  replace("experiments/sine.yaml", "duration_s: 10", "duraton_s: 10");
  const std::string why = refusal();
  EXPECT_NE(why.find("sine.yaml: key 'duraton_s': did you mean 'duration_s'? (that key is "
                     "required but missing)"),
            std::string::npos)
      << why;
}

TEST_F(ConfigRefusal, AMissingKeyWithNothingCloseIsMissing) {
  replace("experiments/sine.yaml", "duration_s: 10", "length_of_run: 10");
  EXPECT_NE(refusal().find("key 'duration_s': is required but missing"), std::string::npos)
      << refusal();
}

TEST_F(ConfigRefusal, AMissingReferencedFileIsNamedWithTheKeyThatNamesIt) {
  fs::remove(dir_ / "rig/test_rig.yaml");
  const std::string why = refusal();
  EXPECT_NE(why.find("sine.yaml: key 'rig': names '"), std::string::npos) << why;
  EXPECT_NE(why.find("test_rig.yaml', which does not exist"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, AWholeFileRefusalNamesNoEmptyKey) {
  const std::string missing = refusal("experiments/no_such_experiment.yaml");
  EXPECT_NE(missing.find("no_such_experiment.yaml: cannot open the file"), std::string::npos)
      << missing;
  std::ofstream(dir_ / "experiments/broken.yaml") << "name: [unclosed\n";
  const std::string broken = refusal("experiments/broken.yaml");
  EXPECT_NE(broken.find("broken.yaml: not valid YAML"), std::string::npos) << broken;
  for (const std::string& why : {missing, broken})
    EXPECT_EQ(why.find("key ''"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, UnknownNestedKeyInAnotherFileNamesThatFile) {
  replace("controllers/paper_6_1.yaml", "  k4: 30", "  k4: 30\n  k5: 1");
  const std::string why = refusal();
  EXPECT_NE(why.find("paper_6_1.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'dsc.k5'"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, WrongTypeIsRefused) {
  replace("rig/test_rig.yaml", "gear_ratio: 170", "gear_ratio: one hundred");
  const std::string why = refusal();
  EXPECT_NE(why.find("test_rig.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'gear_ratio'"), std::string::npos) << why;
  EXPECT_NE(why.find("must be a number"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, NegativeInertiaIsRefused) {
  replace("rig/test_rig.yaml", "load_inertia_kgm2: 10.7", "load_inertia_kgm2: -10.7");
  const std::string why = refusal();
  EXPECT_NE(why.find("'load_inertia_kgm2'"), std::string::npos) << why;
  EXPECT_NE(why.find("must be > 0"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, NegativeInertiaOverrideIsRefusedInTheExperimentFile) {
  replace("experiments/sine_inertia.yaml", "load_inertia_kgm2: 68.0", "load_inertia_kgm2: -68.0");
  const std::string why = refusal("experiments/sine_inertia.yaml");
  EXPECT_NE(why.find("sine_inertia.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'rig_overrides.load_inertia_kgm2'"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, ObserverGainsViolatingEquation9AreRefused) {
  replace("observer/paper_6_1.yaml", "[7.5e1, 2.25e3, 3.38e4", "[7.5e1, 2.25e3, 3.38e5");
  const std::string why = refusal();
  EXPECT_NE(why.find("paper_6_1.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'feso.gains'"), std::string::npos) << why;
  EXPECT_NE(why.find("eq. (9)"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, ObserverTimingIsReadAndRefusedStrictly) {
  // The shipped timing, then the other one, then values that do not exist.
  ExperimentConfig e = load_experiment((dir_ / "experiments/sine.yaml").string());
  EXPECT_EQ(e.observer.update, FesoUpdate::kPreviousMeasurement);
  EXPECT_EQ(e.observer.compensation_delay_cycles, 1);
  replace("observer/paper_6_1.yaml", "update: previous_measurement", "update: newest_measurement");
  replace("observer/paper_6_1.yaml", "compensation_delay_cycles: 1",
          "compensation_delay_cycles: 0");
  e = load_experiment((dir_ / "experiments/sine.yaml").string());
  EXPECT_EQ(e.observer.update, FesoUpdate::kNewestMeasurement);
  EXPECT_EQ(e.observer.compensation_delay_cycles, 0);
  replace("observer/paper_6_1.yaml", "compensation_delay_cycles: 0",
          "compensation_delay_cycles: 2");
  std::string why = refusal();
  EXPECT_NE(why.find("paper_6_1.yaml"), std::string::npos) << why;
  EXPECT_NE(why.find("'feso.compensation_delay_cycles'"), std::string::npos) << why;
  replace("observer/paper_6_1.yaml", "compensation_delay_cycles: 2",
          "compensation_delay_cycles: 1");
  replace("observer/paper_6_1.yaml", "update: newest_measurement", "update: corrector");
  why = refusal();
  EXPECT_NE(why.find("'feso.update'"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, UnknownControllerIsRefused) {
  replace("experiments/sine.yaml", "[dsc, dsftsc, dsftsc_feso, pid]", "[dsc, lqr]");
  const std::string why = refusal();
  EXPECT_NE(why.find("'controllers'"), std::string::npos) << why;
  EXPECT_NE(why.find("lqr"), std::string::npos) << why;
}

TEST_F(ConfigRefusal, MissingFileIsRefused) {
  replace("experiments/sine.yaml", "../rig/test_rig.yaml\nnominal", "../rig/nope.yaml\nnominal");
  EXPECT_NE(refusal().find("nope.yaml"), std::string::npos);
}

// yaml-cpp answers a key given twice with its first value: an override added lower down would be
// silently ignored, so the file is refused, naming the key and both lines.
TEST_F(ConfigRefusal, KeyGivenTwiceIsRefused) {
  replace("experiments/sine.yaml", "duration_s: 10\n", "duration_s: 10\nduration_s: 20\n");
  std::string why = refusal();
  EXPECT_NE(why.find("sine.yaml: key 'duration_s': given twice (lines 8 and 9)"), std::string::npos)
      << why;
  // In a nested mapping of another file, by its full path.
  fs::copy(kConfig, dir_, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  replace("observer/paper_6_1.yaml", "  b0: 1.15e6\n", "  b0: 1.15e6\n  b0: 2.0e6\n");
  why = refusal();
  EXPECT_NE(why.find("paper_6_1.yaml: key 'feso.b0': given twice"), std::string::npos) << why;
}

}  // namespace
}  // namespace servo::experiment
