// Buffer uploads: arrays for std430 storage blocks, structs for std140 uniform blocks.
#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

#include "gpu/gl_objects.h"

namespace hairshade {

// Replaces the contents of `buffer` (created when empty) with `bytes` bytes from `data` (nullptr: undefined
// contents) through `target`, GL_STATIC_DRAW; leaves `target` unbound.
void upload_buffer(GlBuffer& buffer, GLenum target, const void* data, size_t bytes);

// An array for a storage block. An empty buffer is not bindable as storage: an empty array keeps one element.
template <class T>
void upload_ssbo(GlBuffer& buffer, const std::vector<T>& data) {
    upload_buffer(buffer, GL_SHADER_STORAGE_BUFFER, data.empty() ? nullptr : data.data(),
                  std::max<size_t>(data.size(), 1) * sizeof(T));
}

// One struct for a uniform block; T mirrors the block's std140 layout (static_assert its offsets).
template <class T>
void upload_ubo(GlBuffer& buffer, const T& block) {
    upload_buffer(buffer, GL_UNIFORM_BUFFER, &block, sizeof(T));
}

} // namespace hairshade
