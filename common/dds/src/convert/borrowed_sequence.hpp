// Points a generated DDS sequence at a vector's elements without copying them.
#pragma once

#include <cstdint>
#include <vector>

namespace swarm::dds {

// The sample borrows `items` (_release = false: the DDS free routines never
// touch it), so it is valid while `items` lives and is not resized. The
// generated sequence types have a non-const buffer; a writer only reads it.
template <typename Sequence, typename T>
void borrow(Sequence& sequence, const std::vector<T>& items) {
  sequence._buffer = const_cast<T*>(items.data());
  sequence._length = static_cast<uint32_t>(items.size());
  sequence._maximum = sequence._length;
  sequence._release = false;
}

}  // namespace swarm::dds
