// Input attachments (subpassLoad) for the fragment compute wrapper: a compute shader has
// no subpass data, so every input-attachment variable of the app becomes a sampled 2D
// image of the wrapper's layer set at binding kFragmentInputAttachmentBinding + its
// InputAttachmentIndex (fragment_wrapper.h), and every OpImageRead of one becomes an
// OpImageFetch at level 0 of the pixel's own coordinates plus the read's offset (the
// rewriter emits the fetch, fragment_rewriter.cpp). Refused: multisampled input
// attachments, arrays of them, indices beyond 7.
#pragma once

#include <cstdint>
#include <set>
#include <string>

#include "shader/spirv_module.h"

namespace pom::shader {

struct InputAttachmentRewrite {
  std::set<uint32_t> image_types;  // the former SubpassData image types, now 2D sampled
  uint32_t mask = 0;               // bit k: input attachment index k is read
};

// Retargets the types, variables and decorations (before the function rewrites).
bool retarget_input_attachments(SpirvModule& module, uint32_t layer_set, InputAttachmentRewrite* out,
                                std::string* message);

}  // namespace pom::shader
