#include "can/socketcan_bus.h"

#include <fcntl.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace servo::can {

struct can_frame to_socketcan(const Frame& f) {
  struct can_frame out;
  std::memset(&out, 0, sizeof out);
  out.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
  if (f.remote) out.can_id |= CAN_RTR_FLAG;
  out.can_dlc = f.length > 8 ? 8 : f.length;
  std::memcpy(out.data, f.data.data(), 8);
  return out;
}

Frame from_socketcan(const struct can_frame& f) {
  Frame out;
  out.extended = (f.can_id & CAN_EFF_FLAG) != 0;
  out.remote = (f.can_id & CAN_RTR_FLAG) != 0;
  out.id = out.extended ? (f.can_id & CAN_EFF_MASK) : (f.can_id & CAN_SFF_MASK);
  out.length = f.can_dlc > 8 ? 8 : f.can_dlc;
  std::memcpy(out.data.data(), f.data, 8);
  return out;
}

struct can_filter to_socketcan(const Filter& f) {
  struct can_filter out;
  // Match the frame format too: a standard filter must not pass an
  // extended frame with the same low bits.
  out.can_id = f.extended ? ((f.id & CAN_EFF_MASK) | CAN_EFF_FLAG) : (f.id & CAN_SFF_MASK);
  out.can_mask = (f.extended ? (f.mask & CAN_EFF_MASK) : (f.mask & CAN_SFF_MASK)) | CAN_EFF_FLAG;
  return out;
}

std::string socketcan_unavailable_message(const std::string& interface_name, int error) {
  std::string m = "socketcan:" + interface_name +
                  ": socket(AF_CAN, SOCK_RAW, CAN_RAW) failed: " + std::strerror(error);
  if (error == EAFNOSUPPORT || error == EPROTONOSUPPORT)
    m += ". This kernel has no CAN support (no can/can_raw modules). Run the simulated drive "
         "instead: servo-can-drive-sim --bus vbus:NAME --drive DRIVE.yaml --experiment EXP.yaml, "
         "and this program with --bus vbus:NAME (or the system file "
         "config/system/can_sim_lockstep.yaml)";
  return m;
}

SocketCanBus::SocketCanBus(const std::string& interface_name) : name_(interface_name) {
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) throw std::runtime_error(socketcan_unavailable_message(interface_name, errno));
  struct ifreq ifr;
  std::memset(&ifr, 0, sizeof ifr);
  if (interface_name.size() >= IFNAMSIZ) {
    ::close(fd_);
    throw std::runtime_error("socketcan:" + interface_name + ": interface name too long");
  }
  std::strncpy(ifr.ifr_name, interface_name.c_str(), IFNAMSIZ - 1);
  const unsigned index = ::if_nametoindex(ifr.ifr_name);
  if (index == 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("socketcan:" + interface_name + ": no such interface (" +
                             std::strerror(e) + "); bring it up with: ip link set " +
                             interface_name + " type can bitrate 1000000 && ip link set " +
                             interface_name + " up");
  }
  struct sockaddr_can addr;
  std::memset(&addr, 0, sizeof addr);
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(index);
  if (::bind(fd_, reinterpret_cast<struct sockaddr*>(&addr), sizeof addr) < 0) {
    const int e = errno;
    ::close(fd_);
    throw std::runtime_error("socketcan:" + interface_name + ": bind failed: " + std::strerror(e));
  }
}

SocketCanBus::~SocketCanBus() {
  if (fd_ >= 0) ::close(fd_);
}

void SocketCanBus::send(const Frame& frame) {
  const struct can_frame out = to_socketcan(frame);
  const ssize_t n = ::write(fd_, &out, sizeof out);
  if (n != static_cast<ssize_t>(sizeof out))
    throw std::runtime_error("socketcan:" + name_ +
                             ": write failed: " + std::strerror(n < 0 ? errno : EIO) +
                             (errno == ENOBUFS ? " (transmit queue full: is the bus up and "
                                                 "is another node acknowledging?)"
                                               : ""));
  ++counters_.sent;
}

bool SocketCanBus::receive(Frame& frame, std::chrono::nanoseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  struct can_frame in;
  for (;;) {
    const ssize_t n = ::read(fd_, &in, sizeof in);
    if (n == static_cast<ssize_t>(sizeof in)) {
      frame = from_socketcan(in);
      ++counters_.received;
      return true;
    }
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)
      throw std::runtime_error("socketcan:" + name_ + ": read failed: " + std::strerror(errno));
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0)) return false;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    struct pollfd p {
      fd_, POLLIN, 0
    };
    if (::poll(&p, 1, static_cast<int>(ms)) == 0) return false;
  }
}

void SocketCanBus::set_filters(const std::vector<Filter>& filters) {
  std::vector<struct can_filter> raw;
  for (const auto& f : filters) raw.push_back(to_socketcan(f));
  // No filter passes everything here; the kernel would pass nothing.
  if (raw.empty()) raw.push_back(can_filter{0, 0});
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, raw.data(),
                   static_cast<socklen_t>(raw.size() * sizeof(struct can_filter))) < 0)
    throw std::runtime_error("socketcan:" + name_ +
                             ": setting receive filters failed: " + std::strerror(errno));
}

}  // namespace servo::can
