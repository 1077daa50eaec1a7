#pragma once
// Where each name sits in a list of named things (a frame's or a table's columns, metadata
// keys, the names of a file's header), so that finding or adding one costs the same at 10^5
// names as at ten: a file of 10^5 columns is read in a tenth of a second, not in minutes. A
// short list is scanned (faster than hashing at a frame's dozen columns, and nothing is kept);
// a longer one gets an open-addressing table of positions (8 bytes a slot, no copies of the
// names: a reader of 10^5 columns holds little more than the columns). The list's owner keeps
// it up to date as the list changes; a lookup never changes it, so a const list is read by
// several threads at once. Up to 2^32 - 1 names.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace kin {

class NameIndex {
 public:
  // Lists up to this long are scanned.
  static constexpr std::size_t kScanned = 32;

  // How many of the list's items it holds: the first size() (the owner's list has as many).
  std::size_t size() const { return size_; }

  // The position of `name` among the first size() items (name_of(item) gives an item's name).
  template <class Items, class NameOf>
  std::optional<std::size_t> find(const Items& items, NameOf name_of, std::string_view name) const {
    if (size_ <= kScanned) {
      for (std::size_t i = 0; i < size_; ++i) {
        if (name_of(items[i]) == name) return i;
      }
      return std::nullopt;
    }
    const std::size_t h = hash(name);
    for (std::size_t s = h & mask(); slots_[s].position != kEmpty; s = (s + 1) & mask()) {
      if (slots_[s].tag == tag(h) && name_of(items[slots_[s].position]) == name) return slots_[s].position;
    }
    return std::nullopt;
  }

  // Takes in items[size()], the item just added at the end of the list.
  template <class Items, class NameOf>
  void add(const Items& items, NameOf name_of) {
    ++size_;
    if (size_ <= kScanned) return;
    if (2 * size_ > slots_.size()) return rebuild(items, name_of, size_);  // grown past kScanned, or full
    insert(hash(name_of(items[size_ - 1])), size_ - 1);
  }

  // Takes in the whole list afresh, after any other change (an item inserted inside the list,
  // items removed or reordered).
  template <class Items, class NameOf>
  void rebuild(const Items& items, NameOf name_of) {
    rebuild(items, name_of, items.size());
  }

  void clear() {
    size_ = 0;
    slots_.clear();
  }

 private:
  static constexpr std::uint32_t kEmpty = 0xffffffff;
  struct Slot {
    std::uint32_t position = kEmpty;
    std::uint32_t tag = 0;  // of the name's hash, so that most mismatches need not read the name
  };

  static std::size_t hash(std::string_view name) { return std::hash<std::string_view>{}(name); }
  static std::uint32_t tag(std::size_t h) { return static_cast<std::uint32_t>(h >> 32); }
  std::size_t mask() const { return slots_.size() - 1; }

  template <class Items, class NameOf>
  void rebuild(const Items& items, NameOf name_of, std::size_t n) {
    size_ = n;
    slots_.clear();
    if (n <= kScanned) return;
    std::size_t slots = 64;
    while (slots < 2 * n) slots *= 2;  // a quarter to half full
    slots_.assign(slots, Slot{});
    for (std::size_t i = 0; i < n; ++i) insert(hash(name_of(items[i])), i);
  }

  void insert(std::size_t h, std::size_t position) {
    std::size_t s = h & mask();
    while (slots_[s].position != kEmpty) s = (s + 1) & mask();
    slots_[s] = {static_cast<std::uint32_t>(position), tag(h)};
  }

  std::size_t size_ = 0;
  std::vector<Slot> slots_;  // a power of two of them, or none while the list is scanned
};

// The position of the first item whose name an earlier item has, or nullopt: a name given
// twice in a file's header, found in time linear in the names.
template <class Items, class NameOf>
std::optional<std::size_t> first_repeated(const Items& items, NameOf name_of) {
  NameIndex index;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (index.find(items, name_of, name_of(items[i]))) return i;
    index.add(items, name_of);
  }
  return std::nullopt;
}

}  // namespace kin
