#include "can/virtual_bus.h"

#include <fcntl.h>
#include <linux/futex.h>
#include <pthread.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "can/bit_timing.h"

namespace servo::can {
namespace {

constexpr std::uint32_t kMagic = 0x5642'5553;  // "VBUS"
constexpr std::uint32_t kVersion = 1;

std::uint64_t monotonic_ns() {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ull +
         static_cast<std::uint64_t>(ts.tv_nsec);
}

void sleep_until_ns(std::uint64_t t) {
  struct timespec ts;
  ts.tv_sec = static_cast<time_t>(t / 1000000000ull);
  ts.tv_nsec = static_cast<long>(t % 1000000000ull);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

std::string shm_name(const std::string& name) { return "/servo-vbus-" + name; }

// Frame fields packed into two words so that a slot is read and written
// with atomics only (a seqlock: a torn read is detected, never undefined).
std::uint64_t pack_header(const Frame& f, std::uint32_t sender) {
  return static_cast<std::uint64_t>(f.id & 0x1FFFFFFF) |
         (static_cast<std::uint64_t>(f.extended) << 29) |
         (static_cast<std::uint64_t>(f.remote) << 30) |
         (static_cast<std::uint64_t>(f.length & 0xF) << 32) |
         (static_cast<std::uint64_t>(sender & 0xFFFFF) << 40);
}

}  // namespace

struct VirtualBus::Shared {
  struct Slot {
    std::atomic<std::uint64_t> sequence;  // 1 + the frame's sequence number; 0 while written
    std::atomic<std::uint64_t> header;
    std::atomic<std::uint64_t> payload;
    std::atomic<std::uint64_t> deliver_ns;  // CLOCK_MONOTONIC: end of the frame's last bit
  };
  std::atomic<std::uint32_t> magic;
  std::uint32_t version;
  std::uint32_t bitrate;
  std::uint32_t slots;
  pthread_mutex_t write_mutex;      // serialises senders: one wire
  std::atomic<std::uint64_t> head;  // frames written so far
  std::atomic<std::uint32_t> wake;  // futex word, bumped on every frame
  std::atomic<std::uint32_t> waiters;
  std::atomic<std::uint32_t> next_endpoint;
  std::uint64_t wire_free_ns;  // under write_mutex
  std::atomic<std::uint64_t> busy_ns;
  Slot ring[VirtualBus::kSlots];
};

VirtualBus::VirtualBus(const VirtualBusOptions& options)
    : name_(options.name), interface_name_("vbus-" + options.name) {
  if (options.name.empty() || options.name.find('/') != std::string::npos)
    throw std::runtime_error("vbus:" + options.name +
                             ": a virtual bus name is non-empty and has no '/'");
  const std::string path = shm_name(options.name);
  bool creator = false;
  int fd = ::shm_open(path.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd >= 0) {
    creator = true;
    if (::ftruncate(fd, sizeof(Shared)) < 0) {
      const int e = errno;
      ::close(fd);
      ::shm_unlink(path.c_str());
      throw std::runtime_error("vbus:" + name_ + ": cannot size /dev/shm" + path + ": " +
                               std::strerror(e));
    }
  } else if (errno == EEXIST) {
    fd = ::shm_open(path.c_str(), O_RDWR | O_CLOEXEC, 0600);
  }
  if (fd < 0)
    throw std::runtime_error("vbus:" + name_ + ": cannot open /dev/shm" + path + ": " +
                             std::strerror(errno));
  // A joiner may see the file before the creator sized it.
  for (int i = 0; !creator && i < 1000; ++i) {
    struct stat st;
    if (::fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(Shared)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  void* p = ::mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  const int map_error = errno;
  ::close(fd);
  if (p == MAP_FAILED)
    throw std::runtime_error("vbus:" + name_ + ": mmap failed: " + std::strerror(map_error));
  shared_ = static_cast<Shared*>(p);
  if (creator) {
    // A fresh mapping is zero-filled: slots empty, head 0.
    shared_->version = kVersion;
    shared_->bitrate = options.bitrate;
    shared_->slots = kSlots;
    pthread_mutexattr_t a;
    pthread_mutexattr_init(&a);
    pthread_mutexattr_setpshared(&a, PTHREAD_PROCESS_SHARED);
    pthread_mutexattr_setrobust(&a, PTHREAD_MUTEX_ROBUST);
    pthread_mutex_init(&shared_->write_mutex, &a);
    pthread_mutexattr_destroy(&a);
    shared_->magic.store(kMagic, std::memory_order_release);
  } else {
    for (int i = 0; i < 1000 && shared_->magic.load(std::memory_order_acquire) != kMagic; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (shared_->magic.load(std::memory_order_acquire) != kMagic || shared_->version != kVersion ||
        shared_->slots != kSlots) {
      ::munmap(shared_, sizeof(Shared));
      throw std::runtime_error("vbus:" + name_ + ": /dev/shm" + path +
                               " is not a virtual bus of this version; remove it");
    }
    if (shared_->bitrate != options.bitrate) {
      const std::uint32_t running = shared_->bitrate;
      ::munmap(shared_, sizeof(Shared));
      throw std::runtime_error("vbus:" + name_ + ": the bus runs at " + std::to_string(running) +
                               " bit/s, this endpoint asked for " +
                               std::to_string(options.bitrate) + " (remove /dev/shm" + path +
                               " if no endpoint uses it)");
    }
  }
  endpoint_ = 1 + shared_->next_endpoint.fetch_add(1);
  next_ = shared_->head.load(std::memory_order_acquire);
}

VirtualBus::~VirtualBus() {
  if (shared_) ::munmap(shared_, sizeof(Shared));
}

void VirtualBus::remove(const std::string& name) { ::shm_unlink(shm_name(name).c_str()); }

std::uint32_t VirtualBus::bitrate() const { return shared_->bitrate; }
std::uint64_t VirtualBus::busy_ns() const {
  return shared_->busy_ns.load(std::memory_order_relaxed);
}

void VirtualBus::send(const Frame& frame) {
  if (!frame.valid()) throw std::runtime_error("vbus:" + name_ + ": invalid frame");
  std::uint64_t payload = 0;
  std::memcpy(&payload, frame.data.data(), 8);
  const std::uint64_t header = pack_header(frame, endpoint_);
  const int bits = shared_->bitrate ? frame_bits(frame) : 0;
  const std::uint64_t duration =
      shared_->bitrate ? static_cast<std::uint64_t>(bits) * 1000000000ull / shared_->bitrate : 0;

  int r = pthread_mutex_lock(&shared_->write_mutex);
  if (r == EOWNERDEAD)
    pthread_mutex_consistent(&shared_->write_mutex);  // a sender died
  else if (r != 0)
    throw std::runtime_error("vbus:" + name_ + ": lock failed");
  const std::uint64_t now = monotonic_ns();
  const std::uint64_t start = shared_->wire_free_ns > now ? shared_->wire_free_ns : now;
  const std::uint64_t end = start + duration;
  shared_->wire_free_ns = end;
  const std::uint64_t seq = shared_->head.load(std::memory_order_relaxed);
  Shared::Slot& slot = shared_->ring[seq % kSlots];
  slot.sequence.store(0, std::memory_order_relaxed);
  std::atomic_thread_fence(std::memory_order_release);
  slot.header.store(header, std::memory_order_relaxed);
  slot.payload.store(payload, std::memory_order_relaxed);
  slot.deliver_ns.store(end, std::memory_order_relaxed);
  slot.sequence.store(seq + 1, std::memory_order_release);
  shared_->head.store(seq + 1, std::memory_order_release);
  shared_->busy_ns.fetch_add(duration, std::memory_order_relaxed);
  pthread_mutex_unlock(&shared_->write_mutex);

  shared_->wake.fetch_add(1, std::memory_order_release);
  if (shared_->waiters.load(std::memory_order_acquire) > 0)
    syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&shared_->wake), FUTEX_WAKE, INT_MAX,
            nullptr, nullptr, 0);
  ++counters_.sent;
}

bool VirtualBus::receive(Frame& frame, std::chrono::nanoseconds timeout) {
  const std::uint64_t deadline =
      monotonic_ns() + static_cast<std::uint64_t>(timeout.count() > 0 ? timeout.count() : 0);
  for (;;) {
    const std::uint32_t wake = shared_->wake.load(std::memory_order_acquire);
    const std::uint64_t head = shared_->head.load(std::memory_order_acquire);
    if (head - next_ > kSlots) {  // overrun: the writers lapped this reader
      counters_.lost += head - kSlots - next_;
      next_ = head - kSlots;
    }
    while (next_ < head) {
      Shared::Slot& slot = shared_->ring[next_ % kSlots];
      const std::uint64_t s1 = slot.sequence.load(std::memory_order_acquire);
      const std::uint64_t h = slot.header.load(std::memory_order_relaxed);
      const std::uint64_t payload = slot.payload.load(std::memory_order_relaxed);
      const std::uint64_t deliver = slot.deliver_ns.load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      const std::uint64_t s2 = slot.sequence.load(std::memory_order_relaxed);
      if (s1 != next_ + 1 || s2 != s1) {
        // Overwritten while we looked: it is lost; re-read the head.
        ++counters_.lost;
        ++next_;
        continue;
      }
      if (((h >> 40) & 0xFFFFF) == (endpoint_ & 0xFFFFF)) {
        ++next_;
        continue;
      }
      Frame f;
      f.id = static_cast<std::uint32_t>(h & 0x1FFFFFFF);
      f.extended = (h >> 29) & 1;
      f.remote = (h >> 30) & 1;
      f.length = static_cast<std::uint8_t>((h >> 32) & 0xF);
      std::memcpy(f.data.data(), &payload, 8);
      if (!passes(filters_, f)) {
        ++next_;
        continue;
      }
      // Bit timing: the frame exists for the readers once its last bit is on the wire.
      if (deliver > monotonic_ns()) {
        if (deliver > deadline) {
          sleep_until_ns(deadline);
          return false;
        }
        sleep_until_ns(deliver);
      }
      ++next_;
      frame = f;
      ++counters_.received;
      return true;
    }
    const std::uint64_t now = monotonic_ns();
    if (now >= deadline) return false;
    const std::uint64_t left = deadline - now;
    struct timespec rel;
    rel.tv_sec = static_cast<time_t>(left / 1000000000ull);
    rel.tv_nsec = static_cast<long>(left % 1000000000ull);
    shared_->waiters.fetch_add(1, std::memory_order_acq_rel);
    if (shared_->head.load(std::memory_order_acquire) == head)
      syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&shared_->wake), FUTEX_WAIT, wake, &rel,
              nullptr, 0);
    shared_->waiters.fetch_sub(1, std::memory_order_acq_rel);
  }
}

}  // namespace servo::can
