#include "render/generated_world_shader.h"

namespace boomerang::render {

// render/shaders/generated_world.glsl, embedded at build time (boomerang_embed_text).
extern const char* const kGeneratedWorldGlsl;

const char* GeneratedWorldGlsl() { return kGeneratedWorldGlsl; }

}  // namespace boomerang::render
