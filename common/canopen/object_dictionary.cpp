#include "canopen/object_dictionary.h"

#include "canopen/sdo_abort.h"

namespace servo::canopen {

void ObjectDictionary::add(std::uint16_t index, std::uint8_t sub, int bytes, std::uint32_t value,
                           bool writable) {
  OdEntry e;
  e.value.resize(static_cast<std::size_t>(bytes));
  for (int i = 0; i < bytes; ++i) e.value[static_cast<std::size_t>(i)] = (value >> (8 * i)) & 0xFF;
  e.writable = writable;
  entries_[key(index, sub)] = std::move(e);
}

void ObjectDictionary::add_string(std::uint16_t index, std::uint8_t sub, const std::string& text,
                                  bool writable) {
  OdEntry e;
  e.value.assign(text.begin(), text.end());
  e.writable = writable;
  e.variable_size = true;
  entries_[key(index, sub)] = std::move(e);
}

void ObjectDictionary::set_check(
    std::uint16_t index, std::uint8_t sub,
    std::function<std::uint32_t(const std::vector<std::uint8_t>&)> check) {
  auto it = entries_.find(key(index, sub));
  if (it != entries_.end()) it->second.check = std::move(check);
}

bool ObjectDictionary::contains(std::uint16_t index, std::uint8_t sub) const {
  return entries_.count(key(index, sub)) > 0;
}

bool ObjectDictionary::contains_index(std::uint16_t index) const {
  auto it = entries_.lower_bound(key(index, 0));
  return it != entries_.end() && (it->first >> 8) == index;
}

std::uint32_t ObjectDictionary::read(std::uint16_t index, std::uint8_t sub,
                                     std::vector<std::uint8_t>& out) const {
  if (auto inj = injected_.find(index); inj != injected_.end()) return inj->second;
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end())
    return contains_index(index) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  if (!it->second.readable) return sdo_abort::kWriteOnly;
  out = it->second.value;
  return 0;
}

std::uint32_t ObjectDictionary::write(std::uint16_t index, std::uint8_t sub,
                                      const std::vector<std::uint8_t>& in) {
  if (auto inj = injected_.find(index); inj != injected_.end()) return inj->second;
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end())
    return contains_index(index) ? sdo_abort::kNoSubindex : sdo_abort::kNoObject;
  OdEntry& e = it->second;
  if (!e.writable) return sdo_abort::kReadOnly;
  if (!e.variable_size && in.size() != e.value.size())
    return in.size() > e.value.size() ? sdo_abort::kLengthTooHigh : sdo_abort::kLengthTooLow;
  if (e.check) {
    const std::uint32_t refused = e.check(in);
    if (refused != 0) return refused;
  }
  e.value = in;
  return 0;
}

std::uint32_t ObjectDictionary::get(std::uint16_t index, std::uint8_t sub) const {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return 0;
  std::uint32_t v = 0;
  const auto& b = it->second.value;
  for (std::size_t i = b.size() > 4 ? 4 : b.size(); i-- > 0;) v = (v << 8) | b[i];
  return v;
}

void ObjectDictionary::set(std::uint16_t index, std::uint8_t sub, std::uint32_t value) {
  auto it = entries_.find(key(index, sub));
  if (it == entries_.end()) return;
  for (std::size_t i = 0; i < it->second.value.size() && i < 4; ++i)
    it->second.value[i] = (value >> (8 * i)) & 0xFF;
}

int ObjectDictionary::size_of(std::uint16_t index, std::uint8_t sub) const {
  auto it = entries_.find(key(index, sub));
  return it == entries_.end() ? 0 : static_cast<int>(it->second.value.size());
}

}  // namespace servo::canopen
