#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "dds/participant.h"
#include "dds/reader.h"
#include "dds/writer.h"
#include "idl/RigStatePubSubTypes.h"
#include "test_support.h"

extern char** environ;

namespace servo::dds {
namespace {

using namespace std::chrono_literals;
using testing::kDiscoveryTimeout;
using testing::options_for;

// The echo peer (servo-dds-test-peer) as a child process; killed if the test
// leaves it running.
class PeerProcess {
 public:
  PeerProcess(uint32_t domain_id, const std::string& profile_name,
              const std::vector<std::string>& extra_environment = {})
      : stderr_file_(testing::write_temp_file("peer_" + std::to_string(domain_id) + ".err", "")) {
    std::vector<std::string> arguments{SERVO_TEST_PEER, std::to_string(domain_id),
                                       SERVO_TEST_PROFILE, profile_name};
    std::vector<char*> argv;
    for (auto& argument : arguments) {
      argv.push_back(argument.data());
    }
    argv.push_back(nullptr);
    std::vector<std::string> environment = extra_environment;
    for (char** entry = environ; *entry != nullptr; ++entry) {
      environment.emplace_back(*entry);
    }
    std::vector<char*> envp;
    for (auto& entry : environment) {
      envp.push_back(entry.data());
    }
    envp.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file_.c_str(),
                                     O_WRONLY | O_TRUNC, 0);
    spawned_ =
        posix_spawn(&pid_, SERVO_TEST_PEER, &actions, nullptr, argv.data(), envp.data()) == 0;
    posix_spawn_file_actions_destroy(&actions);
  }

  ~PeerProcess() {
    if (spawned_ && !reaped_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }

  bool spawned() const { return spawned_; }

  // Waits up to timeout for the peer to exit; its exit status, -1 if it did not.
  int wait_exit(std::chrono::nanoseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(10ms);
    }
    return -1;
  }

  int terminate() {
    ::kill(pid_, SIGTERM);
    return wait_exit(10s);
  }

  std::string error_output() const {
    std::ifstream in(stderr_file_);
    return {std::istreambuf_iterator<char>(in), {}};
  }

 private:
  std::string stderr_file_;
  pid_t pid_ = -1;
  bool spawned_ = false;
  bool reaped_ = false;
};

void expect_echoes(uint32_t domain_id, const std::string& profile_name) {
  auto options = options_for(domain_id, "pinger");
  options.profile_name = profile_name;
  Participant participant(options);
  EndpointQos qos;
  qos.depth = 16;
  Writer<RigState> pings(participant, "test/ping", qos);
  Reader<RigState> pongs(participant, "test/pong", qos);
  PeerProcess peer(domain_id, profile_name);
  ASSERT_TRUE(peer.spawned());
  ASSERT_TRUE(participant.discovery().wait_for_participants({"peer"}, kDiscoveryTimeout))
      << peer.error_output();
  ASSERT_TRUE(pings.wait_for_matched(1, kDiscoveryTimeout));
  ASSERT_TRUE(pongs.wait_for_matched(1, kDiscoveryTimeout));
  EXPECT_EQ(participant.discovery().nonlocal_announcements(), 0u);
  // Our writer having matched the peer's reader does not mean that reader has
  // matched our writer yet: a volatile reader drops what arrives before. Ping
  // until one round trip succeeds, then every sample must come back.
  {
    RigState hello;
    bool answered = false;
    const auto deadline = std::chrono::steady_clock::now() + kDiscoveryTimeout;
    while (!answered && std::chrono::steady_clock::now() < deadline) {
      ASSERT_TRUE(pings.write(hello));
      answered = pongs.wait_take(hello, 100ms);
    }
    ASSERT_TRUE(answered) << peer.error_output();
  }

  RigState ping;
  RigState pong;
  for (uint64_t cycle = 1; cycle <= 20; ++cycle) {
    ping.cycle(cycle);
    ping.motor_position(0.5 * static_cast<double>(cycle));
    ASSERT_TRUE(pings.write(ping));
    do {
      ASSERT_TRUE(pongs.wait_take(pong, 5s)) << "no echo of cycle " << cycle;
    } while (pong.cycle() == 0);  // a late echo of a hello
    EXPECT_EQ(pong, ping);
  }
  EXPECT_EQ(peer.terminate(), 0) << "the peer did not exit cleanly on SIGTERM: "
                                 << peer.error_output();
}

TEST(CrossProcess, PeerEchoesRigStateOverSharedMemory) {  // domain 130
  expect_echoes(130, kDefaultProfileName);
}

TEST(CrossProcess, PeerEchoesRigStateOverUdpOnly) {  // domain 131
  expect_echoes(131, "servo_loopback_udp");
}

TEST(CrossProcess, DiscoveryServerEnvironmentIsRefused) {  // domain 132
  // Run in a child: Fast DDS remembers the variable for the rest of a process.
  PeerProcess peer(132, kDefaultProfileName, {"ROS_DISCOVERY_SERVER=192.0.2.1:11811"});
  ASSERT_TRUE(peer.spawned());
  EXPECT_EQ(peer.wait_exit(20s), 1);
  EXPECT_NE(peer.error_output().find("ROS_DISCOVERY_SERVER"), std::string::npos)
      << peer.error_output();
}

}  // namespace
}  // namespace servo::dds
