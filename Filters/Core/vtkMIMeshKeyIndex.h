// Private to MIMesh::FiltersCore (the patch partition's tracer and straightener): an
// open-addressing table from 64-bit keys (edge keys, face ids) to ints, emptied in O(1) by a
// stamp: no allocation per key, unlike a node-based map. Header-only: its lookups sit in the
// tracer's inner loop.
#ifndef vtkMIMeshKeyIndex_h
#define vtkMIMeshKeyIndex_h

#include <algorithm> // for std::max
#include <cstddef>   // for size_t
#include <cstdint>   // for std::uint64_t
#include <vector>    // for std::vector

namespace mimesh
{
namespace partition
{
/// A value of -1 means "absent" (so setting it to -1 erases the key).
class KeyIndex
{
public:
  void Clear()
  {
    this->Used = 0;
    if (++this->Stamp == 0)
    {
      for (Slot& s : this->Slots)
      {
        s.Stamp = 0;
      }
      this->Stamp = 1;
    }
  }

  /// The value of `key`, -1 when it was not there (the caller sets it). The reference is
  /// valid until the next call.
  int& FindOrAdd(std::uint64_t key)
  {
    if (2 * (this->Used + 1) > this->Slots.size())
    {
      this->Grow();
    }
    const size_t mask = this->Slots.size() - 1;
    for (size_t i = this->Hash(key) & mask;; i = (i + 1) & mask)
    {
      Slot& s = this->Slots[i];
      if (s.Stamp != this->Stamp)
      {
        s = { key, -1, this->Stamp };
        ++this->Used;
        return s.Value;
      }
      if (s.Key == key)
      {
        return s.Value;
      }
    }
  }

private:
  struct Slot
  {
    std::uint64_t Key;
    int Value;
    unsigned Stamp;
  };

  static size_t Hash(std::uint64_t key)
  {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> 32);
  }

  void Grow()
  {
    std::vector<Slot> old;
    old.swap(this->Slots);
    this->Slots.assign(std::max<size_t>(1024, 2 * old.size()), Slot{ 0, -1, 0 });
    const unsigned stamp = this->Stamp;
    this->Stamp = 1;
    this->Used = 0;
    for (const Slot& s : old)
    {
      if (s.Stamp == stamp)
      {
        this->FindOrAdd(s.Key) = s.Value;
      }
    }
  }

  std::vector<Slot> Slots;
  size_t Used = 0;
  unsigned Stamp = 1;
};
} // namespace partition
} // namespace mimesh

#endif
