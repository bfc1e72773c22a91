#include "live/minmax_decimator.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace servo::live {

namespace {

// Folds `sample` into the interval's min and max of one field.
void fold(const CdrField& field, const CdrValue& sample, CdrValue& min, CdrValue& max) {
  switch (field.kind) {
    case CdrKind::kBoolean:
      min.boolean_value = min.boolean_value && sample.boolean_value;
      max.boolean_value = max.boolean_value || sample.boolean_value;
      return;
    case CdrKind::kOctet:
    case CdrKind::kChar:
    case CdrKind::kUint16:
    case CdrKind::kUint32:
    case CdrKind::kUint64:
    case CdrKind::kEnum:
      if (sample.unsigned_value < min.unsigned_value) min.unsigned_value = sample.unsigned_value;
      if (sample.unsigned_value > max.unsigned_value) max.unsigned_value = sample.unsigned_value;
      return;
    case CdrKind::kInt16:
    case CdrKind::kInt32:
    case CdrKind::kInt64:
      if (sample.signed_value < min.signed_value) min.signed_value = sample.signed_value;
      if (sample.signed_value > max.signed_value) max.signed_value = sample.signed_value;
      return;
    case CdrKind::kFloat32:
    case CdrKind::kFloat64:
      // Once a NaN is in, it stays in both; comparisons with it are false, so nothing replaces it.
      if (std::isnan(sample.real_value)) {
        min.real_value = sample.real_value;
        max.real_value = sample.real_value;
      } else {
        if (sample.real_value < min.real_value) min.real_value = sample.real_value;
        if (sample.real_value > max.real_value) max.real_value = sample.real_value;
      }
      return;
    case CdrKind::kString:
      min.text = sample.text;  // assign reuses the strings' capacity
      max.text = sample.text;
      return;
  }
}

}  // namespace

MinMaxDecimator::MinMaxDecimator(const CdrLayout& layout, std::uint64_t interval_ns)
    : layout_(layout), interval_ns_(interval_ns) {
  if (interval_ns == 0) throw std::invalid_argument("MinMaxDecimator: the interval must be > 0");
  // Room for two closed intervals (two messages each) before any growth.
  ready_.resize(4);
}

bool MinMaxDecimator::push(std::uint64_t log_time_ns, const std::uint8_t* bytes, std::size_t size) {
  if (!layout_.decode(bytes, size, decoded_)) {
    ++rejected_;
    return false;
  }
  const std::uint64_t interval = log_time_ns / interval_ns_;
  if (is_open_ && interval == open_interval_) {
    accumulate(log_time_ns);
    return true;
  }
  if (is_open_) {
    if (interval < open_interval_) ++time_regressions_;
    close();
  }
  open(interval, log_time_ns);
  return true;
}

void MinMaxDecimator::flush() {
  if (is_open_) close();
}

bool MinMaxDecimator::pop(DecimatedMessage& out) {
  if (ready_head_ == ready_count_) return false;
  DecimatedMessage& slot = ready_[ready_head_++];
  out.log_time_ns = slot.log_time_ns;
  std::swap(out.bytes, slot.bytes);
  if (ready_head_ == ready_count_) ready_head_ = ready_count_ = 0;
  return true;
}

void MinMaxDecimator::open(std::uint64_t interval, std::uint64_t log_time_ns) {
  is_open_ = true;
  open_interval_ = interval;
  samples_ = 1;
  earliest_ns_ = latest_ns_ = log_time_ns;
  min_ = decoded_;  // copy-assignment reuses min_'s and max_'s storage
  max_ = decoded_;
}

void MinMaxDecimator::accumulate(std::uint64_t log_time_ns) {
  ++samples_;
  if (log_time_ns < earliest_ns_) earliest_ns_ = log_time_ns;
  if (log_time_ns > latest_ns_) latest_ns_ = log_time_ns;
  const std::vector<CdrField>& fields = layout_.fields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    fold(fields[i], decoded_.values[i], min_.values[i], max_.values[i]);
  }
  min_.byte_order = max_.byte_order = decoded_.byte_order;
}

void MinMaxDecimator::close() {
  is_open_ = false;
  emit(earliest_ns_, min_);
  if (samples_ > 1) emit(latest_ns_, max_);
}

void MinMaxDecimator::emit(std::uint64_t log_time_ns, const CdrSample& sample) {
  if (ready_count_ == ready_.size()) ready_.emplace_back();
  DecimatedMessage& slot = ready_[ready_count_];
  // Cannot fail: every value is one a decoded sample held (strings within their bounds, enums in
  // range), or a min or max of them.
  if (!layout_.encode(sample, slot.bytes)) return;
  slot.log_time_ns = log_time_ns;
  ++ready_count_;
}

}  // namespace servo::live
