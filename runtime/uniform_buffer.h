// One uniform block's GL buffer (uniform_blocks.h): a pass fills the block's struct and uploads it
// whole before it draws, one glNamedBufferSubData, bound at the block's own binding point.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>

#include "gl_objects.h"

namespace inkfin {

template <typename Block>
class UniformBuffer {
public:
    // Copies `block` into the buffer (made the first time, with a current context) and binds it.
    void upload(const Block& block) {
        if (!buffer_) {
            buffer_ = create_buffer();
            glNamedBufferStorage(buffer_.get(), sizeof(Block), nullptr, GL_DYNAMIC_STORAGE_BIT);
        }
        glNamedBufferSubData(buffer_.get(), 0, sizeof(Block), &block);
        glBindBufferBase(GL_UNIFORM_BUFFER, Block::kBinding, buffer_.get());
    }
    // One member again, between two draws of the same upload (the pulled fins' batches):
    // `offset` is offsetof(Block, member).
    template <typename Member>
    void update(size_t offset, const Member& value) {
        glNamedBufferSubData(buffer_.get(), GLintptr(offset), sizeof(Member), &value);
    }

private:
    GlBuffer buffer_;
};

}  // namespace inkfin
