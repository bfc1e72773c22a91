#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "can/bit_timing.h"
#include "can/virtual_bus.h"

namespace servo::can {
namespace {

using namespace std::chrono;

std::string unique_name(const char* what) {
  return std::string("test-") + what + "-" + std::to_string(::getpid());
}

struct BusName {
  explicit BusName(const char* what) : name(unique_name(what)) { VirtualBus::remove(name); }
  ~BusName() { VirtualBus::remove(name); }
  std::string name;
};

TEST(VirtualBus, EveryOtherEndpointGetsEveryFrameInOrder) {
  BusName n("order");
  VirtualBus a({n.name, 0}), b({n.name, 0}), c({n.name, 0});
  for (std::uint8_t i = 0; i < 100; ++i) {
    (i % 2 ? a : b).send(make_frame(0x100 + i, {i}));
  }
  for (VirtualBus* reader : {&c}) {
    Frame f;
    for (std::uint8_t i = 0; i < 100; ++i) {
      ASSERT_TRUE(reader->receive(f, milliseconds(100)));
      EXPECT_EQ(f.data[0], i);
    }
    EXPECT_FALSE(reader->receive(f, milliseconds(1)));
  }
  // a sees only b's frames, never its own.
  Frame f;
  int count = 0;
  while (a.receive(f, milliseconds(1))) {
    EXPECT_EQ(f.data[0] % 2, 0);
    ++count;
  }
  EXPECT_EQ(count, 50);
}

TEST(VirtualBus, FiltersPassOnlyMatchingFrames) {
  BusName n("filter");
  VirtualBus a({n.name, 0}), b({n.name, 0});
  b.set_filters({Filter{0x180, 0x780, false}});
  a.send(make_frame(0x181, {1}));
  a.send(make_frame(0x201, {2}));
  a.send(make_frame(0x18F, {3}));
  Frame f;
  ASSERT_TRUE(b.receive(f, milliseconds(50)));
  EXPECT_EQ(f.id, 0x181u);
  ASSERT_TRUE(b.receive(f, milliseconds(50)));
  EXPECT_EQ(f.id, 0x18Fu);
  EXPECT_FALSE(b.receive(f, milliseconds(1)));
}

TEST(VirtualBus, BitTimingDelaysAndQueuesFrames) {
  BusName n("timing");
  VirtualBus a({n.name, 125000}), b({n.name, 125000});
  // Ten 8-byte frames at 125 kbit/s: each >= 111 bits = 888 us, queued.
  const auto start = steady_clock::now();
  int bits = 0;
  for (std::uint8_t i = 0; i < 10; ++i) {
    const Frame f = make_frame(0x181, {i, 0, 0, 0, 0, 0, 0, 0});
    bits += frame_bits(f);
    a.send(f);
  }
  // send() does not wait for the wire.
  EXPECT_LT(steady_clock::now() - start, microseconds(bits * 8));
  Frame f;
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(b.receive(f, milliseconds(200)));
  const double elapsed_us = duration<double, std::micro>(steady_clock::now() - start).count();
  const double wire_us = bits * 8.0;  // 8 us a bit
  EXPECT_GE(elapsed_us, wire_us);
  EXPECT_EQ(a.busy_ns(), static_cast<std::uint64_t>(0) + b.busy_ns());
  EXPECT_NEAR(static_cast<double>(a.busy_ns()) / 1000.0, wire_us, 10.0);
}

TEST(VirtualBus, BitrateMismatchIsRefused) {
  BusName n("mismatch");
  VirtualBus a({n.name, 1000000});
  EXPECT_THROW(VirtualBus({n.name, 500000}), std::runtime_error);
}

TEST(VirtualBus, ReceiveTimesOut) {
  BusName n("timeout");
  VirtualBus a({n.name, 0});
  Frame f;
  const auto start = steady_clock::now();
  EXPECT_FALSE(a.receive(f, milliseconds(20)));
  EXPECT_GE(steady_clock::now() - start, milliseconds(19));
}

TEST(VirtualBus, WorksBetweenProcesses) {
  BusName n("fork");
  VirtualBus parent({n.name, 1000000});
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // Echo 50 frames back with id + 1, then exit.
    int code = 0;
    try {
      VirtualBus echo({n.name, 1000000});
      Frame f;
      for (int i = 0; i < 50; ++i) {
        if (!echo.receive(f, seconds(5))) {
          code = 3;
          break;
        }
        f.id += 1;
        echo.send(f);
      }
    } catch (...) {
      code = 4;
    }
    ::_exit(code);
  }
  std::this_thread::sleep_for(milliseconds(100));  // the child attaches
  int echoed = 0;
  for (std::uint8_t i = 0; i < 50; ++i) {
    parent.send(make_frame(0x600, {i}));
    Frame f;
    if (parent.receive(f, seconds(2)) && f.id == 0x601 && f.data[0] == i) ++echoed;
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_EQ(echoed, 50);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
}

TEST(VirtualBus, OverrunIsCounted) {
  BusName n("overrun");
  VirtualBus a({n.name, 0}), b({n.name, 0});
  for (std::uint32_t i = 0; i < VirtualBus::kSlots + 10; ++i) a.send(make_frame(0x100, {}));
  Frame f;
  int got = 0;
  while (b.receive(f, milliseconds(1))) ++got;
  EXPECT_EQ(got, static_cast<int>(VirtualBus::kSlots));
  EXPECT_EQ(b.counters().lost, 10u);
}

}  // namespace
}  // namespace servo::can
