// GuardedText: a copy of a text whose first byte follows, or whose last byte
// precedes, a page that cannot be read, so that a read before its start or
// past its end faults at once (the test ends there) instead of going unseen.
#pragma once

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace terrain::testing {

class GuardedText {
 public:
  enum class Edge { kStart, kEnd };

  GuardedText(std::string_view text, Edge guarded) {
    const size_t page = size_t(sysconf(_SC_PAGESIZE));
    size_ = ((text.size() + page - 1) / page + 2) * page;
    void* pages = mmap(nullptr, size_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (pages == MAP_FAILED) throw std::runtime_error("mmap failed");
    base_ = static_cast<char*>(pages);
    char* at = guarded == Edge::kStart ? base_ + page : base_ + size_ - page - text.size();
    if (!text.empty()) std::memcpy(at, text.data(), text.size());
    if (mprotect(base_, page, PROT_NONE) != 0 || mprotect(base_ + size_ - page, page, PROT_NONE) != 0) {
      munmap(base_, size_);
      throw std::runtime_error("mprotect failed");
    }
    view_ = {at, text.size()};
  }
  ~GuardedText() { munmap(base_, size_); }
  GuardedText(const GuardedText&) = delete;
  GuardedText& operator=(const GuardedText&) = delete;

  std::string_view view() const { return view_; }

 private:
  char* base_ = nullptr;
  size_t size_ = 0;
  std::string_view view_;
};

}  // namespace terrain::testing
