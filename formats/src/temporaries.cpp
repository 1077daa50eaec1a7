#include "temporaries.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <cstring>

#include "kin/formats/format.hpp"

namespace kin::formats {

namespace {

// The temporaries of the files being written: a chain of fixed tables, so that a VTK
// collection's thousand pending pieces are all removed on a signal. Tables are added, never
// freed: the handler walks them without locks.
struct Table {
  std::array<std::atomic<char*>, 256> slots{};
  std::atomic<Table*> next = nullptr;
};
Table g_first;

extern "C" void remove_and_reraise(int signal) {
  for (Table* t = &g_first; t != nullptr; t = t->next.load()) {
    for (auto& slot : t->slots) {
      if (char* path = slot.load()) ::unlink(path);  // async-signal-safe
    }
  }
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

}  // namespace

void register_temporary(const std::string& path) {
  char* copy = ::strdup(path.c_str());
  for (Table* t = &g_first;; t = t->next.load()) {
    for (auto& slot : t->slots) {
      char* empty = nullptr;
      if (slot.compare_exchange_strong(empty, copy)) return;
    }
    if (t->next.load() == nullptr) {
      Table* fresh = new Table;
      Table* none = nullptr;
      if (!t->next.compare_exchange_strong(none, fresh)) delete fresh;
    }
  }
}

void unregister_temporary(const std::string& path) {
  for (Table* t = &g_first; t != nullptr; t = t->next.load()) {
    for (auto& slot : t->slots) {
      char* p = slot.load();
      if (p != nullptr && path == p && slot.compare_exchange_strong(p, nullptr)) {
        std::free(p);
        return;
      }
    }
  }
}

void remove_temporaries_on_signals() {
  struct sigaction action {};
  action.sa_handler = remove_and_reraise;
  sigemptyset(&action.sa_mask);
  for (const int signal : {SIGTERM, SIGINT, SIGHUP, SIGPIPE}) {
    struct sigaction old {};
    // A signal the caller's parent set to be ignored (nohup) stays ignored.
    if (::sigaction(signal, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace kin::formats
