#include "live/minmax_decimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "allocation_counter.h"
#include "dds/cdr.h"
#include "idl/RigState.h"
#include "idl/schema_text.h"

namespace servo::live {
namespace {

constexpr std::uint64_t kMs = 1'000'000;

CdrLayout rig_layout() {
  return CdrLayout::from_idl(servo::idl::schema_text("servo::RigState"), "servo::RigState");
}

// Sample i of a 1 kHz RigState series: every field moves, over its whole kind (negative and
// positive reals, booleans that are mixed, all true and all false in some intervals, strings of
// fixed width so buffers stop growing).
servo::RigState rig_sample(int i) {
  const double t = i * 1e-3;
  servo::RigState s;
  s.cycle(static_cast<std::uint64_t>(i));
  s.time_s(t);
  s.motor_position(std::sin(2 * M_PI * 5 * t));
  s.motor_speed(std::cos(2 * M_PI * 3 * t) * 40);
  s.load_position(-std::sin(2 * M_PI * 7 * t + 1));
  s.load_speed((i % 13) - 6.5);
  s.measured_current(std::cos(2 * M_PI * 11 * t) - 0.25);
  s.truth_valid(i % 3 != 0);
  s.true_disturbance_torque(0.01 * ((i * 37) % 17) - 0.08);
  s.true_lumped_disturbance(std::sin(t * 100) * 1e-3);
  s.rejected_commands(static_cast<std::uint32_t>((i * 7919) % 101));
  s.deadline_misses(static_cast<std::uint32_t>(i / 7));
  s.command_latency_us(50.0 + ((i * 13) % 29));
  s.safe_stop_latched(i % 45 == 0);
  char reason[16];
  std::snprintf(reason, sizeof(reason), "fault %04d", i);
  s.drive_fault_reason() = reason;
  s.drive_fault(i >= 120);
  s.drive_error_code(static_cast<std::uint16_t>((i * 31) % 1000));
  return s;
}

std::vector<std::uint8_t> bytes_of(const servo::RigState& s) {
  return dds::CdrCodec<servo::RigState>::to_bytes(s);
}

std::vector<DecimatedMessage> pop_all(MinMaxDecimator& decimator) {
  std::vector<DecimatedMessage> messages;
  DecimatedMessage message;
  while (decimator.pop(message)) messages.push_back(message);
  return messages;
}

servo::RigState decoded_rig(const DecimatedMessage& message) {
  servo::RigState s;
  EXPECT_TRUE(
      dds::CdrCodec<servo::RigState>::decode(message.bytes.data(), message.bytes.size(), s));
  return s;
}

// The interval's min (want_max false) or max of each field, computed directly on the samples.
servo::RigState extreme_of(const std::vector<servo::RigState>& samples, bool want_max) {
  auto pick = [&](auto get) {
    auto best = get(samples.front());
    for (const servo::RigState& s : samples)
      best = want_max ? std::max(best, get(s)) : std::min(best, get(s));
    return best;
  };
  auto all_or_any = [&](auto get) {
    bool all = true;
    bool any = false;
    for (const servo::RigState& s : samples) {
      all = all && get(s);
      any = any || get(s);
    }
    return want_max ? any : all;
  };
  servo::RigState e;
  e.cycle(pick([](const servo::RigState& s) { return s.cycle(); }));
  e.time_s(pick([](const servo::RigState& s) { return s.time_s(); }));
  e.motor_position(pick([](const servo::RigState& s) { return s.motor_position(); }));
  e.motor_speed(pick([](const servo::RigState& s) { return s.motor_speed(); }));
  e.load_position(pick([](const servo::RigState& s) { return s.load_position(); }));
  e.load_speed(pick([](const servo::RigState& s) { return s.load_speed(); }));
  e.measured_current(pick([](const servo::RigState& s) { return s.measured_current(); }));
  e.truth_valid(all_or_any([](const servo::RigState& s) { return s.truth_valid(); }));
  e.true_disturbance_torque(
      pick([](const servo::RigState& s) { return s.true_disturbance_torque(); }));
  e.true_lumped_disturbance(
      pick([](const servo::RigState& s) { return s.true_lumped_disturbance(); }));
  e.rejected_commands(pick([](const servo::RigState& s) { return s.rejected_commands(); }));
  e.deadline_misses(pick([](const servo::RigState& s) { return s.deadline_misses(); }));
  e.command_latency_us(pick([](const servo::RigState& s) { return s.command_latency_us(); }));
  e.safe_stop_latched(all_or_any([](const servo::RigState& s) { return s.safe_stop_latched(); }));
  e.drive_fault_reason(samples.back().drive_fault_reason());
  e.drive_fault(all_or_any([](const servo::RigState& s) { return s.drive_fault(); }));
  e.drive_error_code(pick([](const servo::RigState& s) { return s.drive_error_code(); }));
  return e;
}

void expect_rig_equal(const servo::RigState& got, const servo::RigState& want,
                      const std::string& where) {
  EXPECT_EQ(got.cycle(), want.cycle()) << where;
  EXPECT_EQ(got.time_s(), want.time_s()) << where;
  EXPECT_EQ(got.motor_position(), want.motor_position()) << where;
  EXPECT_EQ(got.motor_speed(), want.motor_speed()) << where;
  EXPECT_EQ(got.load_position(), want.load_position()) << where;
  EXPECT_EQ(got.load_speed(), want.load_speed()) << where;
  EXPECT_EQ(got.measured_current(), want.measured_current()) << where;
  EXPECT_EQ(got.truth_valid(), want.truth_valid()) << where;
  EXPECT_EQ(got.true_disturbance_torque(), want.true_disturbance_torque()) << where;
  EXPECT_EQ(got.true_lumped_disturbance(), want.true_lumped_disturbance()) << where;
  EXPECT_EQ(got.rejected_commands(), want.rejected_commands()) << where;
  EXPECT_EQ(got.deadline_misses(), want.deadline_misses()) << where;
  EXPECT_EQ(got.command_latency_us(), want.command_latency_us()) << where;
  EXPECT_EQ(got.safe_stop_latched(), want.safe_stop_latched()) << where;
  EXPECT_EQ(got.drive_fault_reason().to_string(), want.drive_fault_reason().to_string()) << where;
  EXPECT_EQ(got.drive_fault(), want.drive_fault()) << where;
  EXPECT_EQ(got.drive_error_code(), want.drive_error_code()) << where;
}

TEST(MinMaxDecimator, RefusesAZeroInterval) {
  EXPECT_THROW(MinMaxDecimator(rig_layout(), 0), std::invalid_argument);
}

TEST(MinMaxDecimator, KeepsEveryFieldsExtremesFrom1kHzTo50Hz) {
  constexpr int kSamples = 400;
  constexpr int kPerInterval = 20;  // 1 kHz -> 50 Hz
  constexpr int kSpike = 137;       // one sample, inside interval 6
  std::vector<servo::RigState> samples;
  for (int i = 0; i < kSamples; ++i) samples.push_back(rig_sample(i));
  samples[kSpike].motor_position(25.0);
  samples[kSpike + 100].measured_current(-30.0);  // a downward spike, in interval 11

  MinMaxDecimator decimator(rig_layout(), 20 * kMs);
  std::vector<DecimatedMessage> messages;
  for (int i = 0; i < kSamples; ++i) {
    ASSERT_TRUE(decimator.push(static_cast<std::uint64_t>(i) * kMs, bytes_of(samples[i]).data(),
                               bytes_of(samples[i]).size()));
    for (DecimatedMessage& m : pop_all(decimator)) messages.push_back(std::move(m));
  }
  // The last interval waits for a later sample or flush().
  EXPECT_EQ(messages.size(), 2u * (kSamples / kPerInterval - 1));
  decimator.flush();
  for (DecimatedMessage& m : pop_all(decimator)) messages.push_back(std::move(m));
  ASSERT_EQ(messages.size(), 2u * kSamples / kPerInterval);
  EXPECT_EQ(decimator.rejected(), 0u);

  for (int k = 0; k < kSamples / kPerInterval; ++k) {
    const std::vector<servo::RigState> interval(samples.begin() + k * kPerInterval,
                                                samples.begin() + (k + 1) * kPerInterval);
    const DecimatedMessage& min = messages[2 * k];
    const DecimatedMessage& max = messages[2 * k + 1];
    EXPECT_EQ(min.log_time_ns, static_cast<std::uint64_t>(k * kPerInterval) * kMs);
    EXPECT_EQ(max.log_time_ns, static_cast<std::uint64_t>((k + 1) * kPerInterval - 1) * kMs);
    expect_rig_equal(decoded_rig(min), extreme_of(interval, false), "min " + std::to_string(k));
    expect_rig_equal(decoded_rig(max), extreme_of(interval, true), "max " + std::to_string(k));
    // The layout reads the output too, in the input's byte order.
    CdrSample sample;
    EXPECT_TRUE(rig_layout().decode(max.bytes.data(), max.bytes.size(), sample));
    EXPECT_TRUE(std::equal(min.bytes.begin(), min.bytes.begin() + 4, bytes_of(samples[0]).begin()));
    // Each spike is in its interval's max (or min) message, and only there.
    EXPECT_EQ(decoded_rig(max).motor_position() == 25.0, k == kSpike / kPerInterval) << k;
    EXPECT_EQ(decoded_rig(min).measured_current() == -30.0, k == (kSpike + 100) / kPerInterval)
        << k;
  }
}

TEST(MinMaxDecimator, AnIntervalOfOneSampleYieldsItOnce) {
  MinMaxDecimator decimator(rig_layout(), 20 * kMs);
  const std::vector<std::uint8_t> first = bytes_of(rig_sample(5));
  const std::vector<std::uint8_t> second = bytes_of(rig_sample(47));
  ASSERT_TRUE(decimator.push(5 * kMs, first.data(), first.size()));
  ASSERT_TRUE(decimator.push(47 * kMs, second.data(), second.size()));  // two intervals later
  decimator.flush();
  const std::vector<DecimatedMessage> messages = pop_all(decimator);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].log_time_ns, 5 * kMs);
  EXPECT_EQ(messages[0].bytes, first);
  EXPECT_EQ(messages[1].log_time_ns, 47 * kMs);
  EXPECT_EQ(messages[1].bytes, second);
}

TEST(MinMaxDecimator, FlushClosesTheOpenIntervalOnce) {
  MinMaxDecimator decimator(rig_layout(), 20 * kMs);
  decimator.flush();
  DecimatedMessage message;
  EXPECT_FALSE(decimator.pop(message));
  for (int i = 40; i < 43; ++i) {
    ASSERT_TRUE(decimator.push(static_cast<std::uint64_t>(i) * kMs, bytes_of(rig_sample(i)).data(),
                               bytes_of(rig_sample(i)).size()));
  }
  EXPECT_EQ(decimator.ready(), 0u);
  decimator.flush();
  decimator.flush();
  const std::vector<DecimatedMessage> messages = pop_all(decimator);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].log_time_ns, 40 * kMs);
  EXPECT_EQ(messages[1].log_time_ns, 42 * kMs);
  EXPECT_EQ(decoded_rig(messages[0]).cycle(), 40u);
  EXPECT_EQ(decoded_rig(messages[1]).cycle(), 42u);
}

// A layout with the kinds RigState lacks, encoded by the layout itself.
CdrLayout mixed_layout() {
  return CdrLayout::from_idl(
      "module m { enum E { A, B, C };\n"
      "@final struct S { float f; short s; long l; long long ll; E e; boolean b; string<8> t;"
      " char c; octet o; }; };",
      "m::S");
}

struct Mixed {
  double f = 0;
  std::int64_t s = 0, l = 0, ll = 0;
  std::uint64_t e = 0;
  bool b = false;
  std::string t;
  std::uint64_t c = 'a', o = 0;
};

std::vector<std::uint8_t> encode_mixed(const Mixed& v,
                                       CdrByteOrder order = CdrByteOrder::kLittleEndian) {
  CdrSample sample;
  sample.byte_order = order;
  sample.values.resize(9);
  sample.values[0].real_value = v.f;
  sample.values[1].signed_value = v.s;
  sample.values[2].signed_value = v.l;
  sample.values[3].signed_value = v.ll;
  sample.values[4].unsigned_value = v.e;
  sample.values[5].boolean_value = v.b;
  sample.values[6].text = v.t;
  sample.values[7].unsigned_value = v.c;
  sample.values[8].unsigned_value = v.o;
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(mixed_layout().encode(sample, bytes));
  return bytes;
}

std::vector<CdrSample> decimate(MinMaxDecimator& decimator, const std::vector<Mixed>& interval) {
  std::uint64_t t = 100 * kMs;
  for (const Mixed& v : interval) {
    const std::vector<std::uint8_t> bytes = encode_mixed(v);
    EXPECT_TRUE(decimator.push(t++, bytes.data(), bytes.size()));
  }
  decimator.flush();
  std::vector<CdrSample> out;
  for (const DecimatedMessage& m : pop_all(decimator)) {
    out.emplace_back();
    EXPECT_TRUE(mixed_layout().decode(m.bytes.data(), m.bytes.size(), out.back()));
  }
  return out;
}

TEST(MinMaxDecimator, SignedIntegersEnumsAndCharsByValue) {
  MinMaxDecimator decimator(mixed_layout(), 20 * kMs);
  Mixed a, b, c;
  a.s = -3, b.s = 7, c.s = 2;
  a.l = 5, b.l = -100000, c.l = 0;
  a.ll = -1, b.ll = std::numeric_limits<std::int64_t>::min(), c.ll = 9;
  a.e = 1, b.e = 2, c.e = 0;
  a.c = 'q', b.c = 'b', c.c = 0xF0;
  a.o = 200, b.o = 3, c.o = 255;
  a.f = 1.5, b.f = -2.25, c.f = 0.125;
  const std::vector<CdrSample> out = decimate(decimator, {a, b, c});
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].values[0].real_value, -2.25);
  EXPECT_EQ(out[1].values[0].real_value, 1.5);
  EXPECT_EQ(out[0].values[1].signed_value, -3);
  EXPECT_EQ(out[1].values[1].signed_value, 7);
  EXPECT_EQ(out[0].values[2].signed_value, -100000);
  EXPECT_EQ(out[1].values[2].signed_value, 5);
  EXPECT_EQ(out[0].values[3].signed_value, std::numeric_limits<std::int64_t>::min());
  EXPECT_EQ(out[1].values[3].signed_value, 9);
  EXPECT_EQ(out[0].values[4].unsigned_value, 0u);
  EXPECT_EQ(out[1].values[4].unsigned_value, 2u);
  EXPECT_EQ(out[0].values[7].unsigned_value, static_cast<std::uint64_t>('b'));
  EXPECT_EQ(out[1].values[7].unsigned_value, 0xF0u);
  EXPECT_EQ(out[0].values[8].unsigned_value, 3u);
  EXPECT_EQ(out[1].values[8].unsigned_value, 255u);
}

TEST(MinMaxDecimator, ANaNIsInBothMessages) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t at = 0; at < 3; ++at) {
    MinMaxDecimator decimator(mixed_layout(), 20 * kMs);
    std::vector<Mixed> interval(3);
    interval[0].f = 1.0, interval[1].f = -4.0, interval[2].f = 3.0;
    interval[0].l = 1, interval[1].l = -4, interval[2].l = 3;
    interval[at].f = nan;
    const std::vector<CdrSample> out = decimate(decimator, interval);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_TRUE(std::isnan(out[0].values[0].real_value)) << "NaN at " << at;
    EXPECT_TRUE(std::isnan(out[1].values[0].real_value)) << "NaN at " << at;
    EXPECT_EQ(out[0].values[2].signed_value, -4);  // the other fields as usual
    EXPECT_EQ(out[1].values[2].signed_value, 3);
  }
}

TEST(MinMaxDecimator, BooleansMinIsAllTrueMaxIsAnyTrue) {
  const std::vector<std::vector<bool>> cases = {
      {true, false, true}, {true, true}, {false, false}, {false, true}};
  for (const std::vector<bool>& values : cases) {
    MinMaxDecimator decimator(mixed_layout(), 20 * kMs);
    std::vector<Mixed> interval(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) interval[i].b = values[i];
    const std::vector<CdrSample> out = decimate(decimator, interval);
    ASSERT_EQ(out.size(), 2u);
    const bool all = std::all_of(values.begin(), values.end(), [](bool v) { return v; });
    const bool any = std::any_of(values.begin(), values.end(), [](bool v) { return v; });
    EXPECT_EQ(out[0].values[5].boolean_value, all);
    EXPECT_EQ(out[1].values[5].boolean_value, any);
  }
}

TEST(MinMaxDecimator, StringsAreTheIntervalsLastValueInBoth) {
  MinMaxDecimator decimator(mixed_layout(), 20 * kMs);
  std::vector<Mixed> interval(3);
  interval[0].t = "zzzzzzzz";
  interval[1].t = "";
  interval[2].t = "mid";
  const std::vector<CdrSample> out = decimate(decimator, interval);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].values[6].text, "mid");
  EXPECT_EQ(out[1].values[6].text, "mid");
}

TEST(MinMaxDecimator, AGarbageSampleIsCountedAndChangesNothing) {
  MinMaxDecimator clean(rig_layout(), 20 * kMs);
  MinMaxDecimator dirty(rig_layout(), 20 * kMs);
  std::vector<std::uint8_t> garbage = bytes_of(rig_sample(3));
  garbage.resize(garbage.size() / 2);
  const std::uint8_t header_only[4] = {0, 1, 0, 0};
  for (int i = 0; i < 30; ++i) {
    const std::vector<std::uint8_t> bytes = bytes_of(rig_sample(i));
    ASSERT_TRUE(clean.push(static_cast<std::uint64_t>(i) * kMs, bytes.data(), bytes.size()));
    ASSERT_TRUE(dirty.push(static_cast<std::uint64_t>(i) * kMs, bytes.data(), bytes.size()));
    if (i == 10) {
      // Within the open interval, and one that would close it.
      EXPECT_FALSE(dirty.push(11 * kMs, garbage.data(), garbage.size()));
      EXPECT_FALSE(dirty.push(25 * kMs, header_only, sizeof(header_only)));
      EXPECT_FALSE(dirty.push(26 * kMs, nullptr, 0));
    }
  }
  clean.flush();
  dirty.flush();
  EXPECT_EQ(dirty.rejected(), 3u);
  EXPECT_EQ(clean.rejected(), 0u);
  const std::vector<DecimatedMessage> want = pop_all(clean);
  const std::vector<DecimatedMessage> got = pop_all(dirty);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.size(), 4u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].log_time_ns, want[i].log_time_ns);
    EXPECT_EQ(got[i].bytes, want[i].bytes);
  }
}

TEST(MinMaxDecimator, TimeGoingBackClosesTheIntervalAndStartsAfresh) {
  MinMaxDecimator decimator(rig_layout(), 20 * kMs);
  for (const int i : {50, 51, 10, 12, 13, 12}) {  // back to an earlier interval, then within one
    const std::vector<std::uint8_t> bytes = bytes_of(rig_sample(i));
    ASSERT_TRUE(decimator.push(static_cast<std::uint64_t>(i) * kMs, bytes.data(), bytes.size()));
  }
  decimator.flush();
  EXPECT_EQ(decimator.time_regressions(), 1u);
  const std::vector<DecimatedMessage> messages = pop_all(decimator);
  ASSERT_EQ(messages.size(), 4u);
  EXPECT_EQ(messages[0].log_time_ns, 50 * kMs);
  EXPECT_EQ(messages[1].log_time_ns, 51 * kMs);
  // The fresh interval holds 10, 12, 13 and 12 again: min from 10, max till 13, last string 12's.
  EXPECT_EQ(messages[2].log_time_ns, 10 * kMs);
  EXPECT_EQ(messages[3].log_time_ns, 13 * kMs);
  EXPECT_EQ(decoded_rig(messages[2]).cycle(), 10u);
  EXPECT_EQ(decoded_rig(messages[3]).cycle(), 13u);
  EXPECT_EQ(decoded_rig(messages[3]).drive_fault_reason().to_string(), "fault 0012");
}

TEST(MinMaxDecimator, KeepsTheInputsByteOrder) {
  MinMaxDecimator decimator(mixed_layout(), 20 * kMs);
  Mixed a, b;
  a.l = -7, b.l = 70000;
  for (const Mixed& v : {a, b}) {
    const std::vector<std::uint8_t> bytes = encode_mixed(v, CdrByteOrder::kBigEndian);
    ASSERT_TRUE(decimator.push(kMs, bytes.data(), bytes.size()));
  }
  decimator.flush();
  const std::vector<DecimatedMessage> messages = pop_all(decimator);
  ASSERT_EQ(messages.size(), 2u);
  for (const DecimatedMessage& m : messages) {
    ASSERT_GE(m.bytes.size(), 4u);
    EXPECT_EQ(m.bytes[1], 0x00) << "CDR_BE";
  }
  CdrSample max;
  ASSERT_TRUE(mixed_layout().decode(messages[1].bytes.data(), messages[1].bytes.size(), max));
  EXPECT_EQ(max.byte_order, CdrByteOrder::kBigEndian);
  EXPECT_EQ(max.values[2].signed_value, 70000);
}

TEST(MinMaxDecimator, AllocatesNothingPerSampleOnceWarm) {
  constexpr int kSamples = 2000;
  std::vector<std::vector<std::uint8_t>> encoded;
  for (int i = 0; i < kSamples; ++i) encoded.push_back(bytes_of(rig_sample(i)));
  MinMaxDecimator decimator(rig_layout(), 20 * kMs);
  DecimatedMessage message;
  std::size_t popped = 0;
  auto run = [&](int from, int to) {
    for (int i = from; i < to; ++i) {
      decimator.push(static_cast<std::uint64_t>(i) * kMs, encoded[i].data(), encoded[i].size());
      while (decimator.pop(message)) ++popped;
    }
  };
  run(0, 100);  // warm: buffers grow to the sample size
  const servo::test::AllocationCount allocations;
  run(100, kSamples);
  EXPECT_EQ(allocations.count(), 0);
  EXPECT_EQ(popped, 2u * (kSamples / 20 - 1));
}

}  // namespace
}  // namespace servo::live
