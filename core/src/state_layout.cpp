#include "trackdyn/core/state_layout.hpp"

#include <stdexcept>

namespace trackdyn::core {

StateLayout::StateLayout(int n_rail, int n_sleeper, int n_nodes, int n_vehicle)
    : n_rail_(n_rail), n_sleeper_(n_sleeper), n_nodes_(n_nodes), n_vehicle_(n_vehicle) {
  add_block("rail0", n_rail, BlockKind::kDisplacement, true);
  add_block("rail1", n_rail, BlockKind::kDisplacement, true);
  add_block("sleepers", n_sleeper, BlockKind::kDisplacement, true);
  add_block("support_nodes", n_nodes, BlockKind::kFirstOrder);
  add_block("vehicle", n_vehicle, BlockKind::kDisplacement);
}

int StateLayout::add_block(const std::string& name, int size, BlockKind kind, bool modal) {
  if (size < 0 || kind == BlockKind::kVelocity)
    throw std::logic_error("StateLayout::add_block: a velocity block comes with its displacement block");
  const int index = static_cast<int>(blocks_.size());
  if (kind == BlockKind::kFirstOrder) {
    blocks_.push_back({name, size_, size, kind, -1, modal});
    size_ += size;
    return index;
  }
  blocks_.push_back({name + ".q", size_, size, BlockKind::kDisplacement, index + 1, modal});
  blocks_.push_back({name + ".v", size_ + size, size, BlockKind::kVelocity, index, modal});
  size_ += 2 * size;
  return index;
}

std::string StateLayout::block_of(int i) const {
  for (const Block& b : blocks_)
    if (i >= b.offset && i < b.offset + b.size) return b.name;
  return "outside the state";
}

}  // namespace trackdyn::core
