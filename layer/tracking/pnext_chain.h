// Reading the application's pNext chains: finding one structure by sType, and telling
// whether a chain holds anything the layer does not interpret.
#pragma once

#include <vulkan/vulkan.h>

#include <initializer_list>

namespace pom {

// The first structure of `chain` with sType `type`, or nullptr.
template <typename T>
const T* find_in_chain(const void* chain, VkStructureType type) {
  for (auto* s = static_cast<const VkBaseInStructure*>(chain); s; s = s->pNext) {
    if (s->sType == type) return reinterpret_cast<const T*>(s);
  }
  return nullptr;
}

// True when `chain` holds a structure whose sType is not in `known`.
inline bool chain_has_other_than(const void* chain, std::initializer_list<VkStructureType> known) {
  for (auto* s = static_cast<const VkBaseInStructure*>(chain); s; s = s->pNext) {
    bool listed = false;
    for (VkStructureType k : known) listed |= (s->sType == k);
    if (!listed) return true;
  }
  return false;
}

}  // namespace pom
