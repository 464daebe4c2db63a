#include "isomesh/core/interrupt_cleanup.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <atomic>
#include <climits>
#include <cstring>
#include <stdexcept>

namespace isomesh {
namespace {

// A slot is free (0), being filled (1), holds a path to remove (2), or one
// about to be renamed into place (3: removed if still there, else finished).
struct PathSlot {
  std::atomic<int> state{0};
  bool folder = false;
  char path[PATH_MAX] = {};
};

constexpr int kPathSlots = 256;
constexpr int kChildSlots = 32;
std::array<PathSlot, kPathSlots> path_slots;
std::array<std::atomic<pid_t>, kChildSlots> child_slots{};
std::atomic<int> finished_outputs{0};
std::atomic<bool> handling{false};
std::atomic<pid_t> owner{0};  // the process whose outputs these are (a forked child is not it)

void say(const char* s) {
  std::size_t n = std::strlen(s);
  while (n > 0) {
    const ssize_t w = ::write(STDERR_FILENO, s, n);
    if (w <= 0) return;
    s += w;
    n -= std::size_t(w);
  }
}

const char* signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

extern "C" void on_interrupt(int sig) {
  if (::getpid() != owner.load()) {
    // A forked child (a reader's sandbox) inherited the handler: the parent's
    // outputs are not its to remove; die of the signal as if no handler were set.
    ::signal(sig, SIG_DFL);
    ::raise(sig);
    return;
  }
  // A second signal while the first is handled waits for the first's exit.
  if (handling.exchange(true)) {
    for (;;) ::pause();
  }
  for (auto& c : child_slots)
    if (const pid_t pid = c.load(); pid > 0) ::kill(pid, SIGKILL);
  int renamed = 0;  // caught between rename and note_output_finished
  for (int pass = 0; pass < 2; ++pass)
    for (PathSlot& s : path_slots) {
      const int state = s.state.load(std::memory_order_acquire);
      if (state < 2 || s.folder != (pass == 1)) continue;
      if (s.folder) ::rmdir(s.path);
      else if (::unlink(s.path) != 0 && errno == ENOENT && state == 3) ++renamed;
    }
  say("isomesh: interrupted by ");
  say(signal_name(sig));
  say(finished_outputs.load() + renamed > 0 ? "; outputs finished before it are kept, the rest not written\n"
                                            : "; nothing written\n");
  ::_exit(128 + sig);
}

}  // namespace

void install_interrupt_cleanup() {
  owner.store(::getpid());
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigfillset(&sa.sa_mask);  // no other handled signal runs inside this one
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  for (int sig : {SIGPIPE, SIGXFSZ}) ::sigaction(sig, &ignore, nullptr);
}

CleanupOnInterrupt::CleanupOnInterrupt(const std::filesystem::path& path, Kind kind) {
  const std::string p = std::filesystem::absolute(path).string();
  if (p.size() >= PATH_MAX) throw std::length_error("path too long to register for cleanup: " + p);
  for (int i = 0; i < kPathSlots; ++i) {
    int expected = 0;
    if (path_slots[std::size_t(i)].state.compare_exchange_strong(expected, 1)) {
      PathSlot& s = path_slots[std::size_t(i)];
      std::memcpy(s.path, p.c_str(), p.size() + 1);
      s.folder = kind == Kind::folder;
      s.state.store(2, std::memory_order_release);
      slot_ = i;
      return;
    }
  }
  throw std::runtime_error("more than 256 outputs in progress at once");
}

CleanupOnInterrupt::~CleanupOnInterrupt() { release(); }

void CleanupOnInterrupt::renaming() {
  if (slot_ >= 0) path_slots[std::size_t(slot_)].state.store(3, std::memory_order_release);
}

void CleanupOnInterrupt::release() {
  if (slot_ >= 0) path_slots[std::size_t(slot_)].state.store(0, std::memory_order_release);
  slot_ = -1;
}

KillOnInterrupt::KillOnInterrupt(pid_t pid) {
  for (int i = 0; i < kChildSlots; ++i) {
    pid_t expected = 0;
    if (child_slots[std::size_t(i)].compare_exchange_strong(expected, pid)) {
      slot_ = i;
      return;
    }
  }
  // More children than slots: the child then outlives an interrupt; nothing else changes.
}

KillOnInterrupt::~KillOnInterrupt() {
  if (slot_ >= 0) child_slots[std::size_t(slot_)].store(0);
}

void note_output_finished() { finished_outputs.fetch_add(1); }

}  // namespace isomesh
