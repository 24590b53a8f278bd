// The uniform block FdphongFrame as the GLSL snippets compiled as C++ read it (glsl_as_cpp.hpp),
// set from a draw's FrameBlock. Included inside the namespace that includes the snippets, after
// `using namespace fdphong::glsl_as_cpp`, once per source file (one copy of the block per file,
// one per thread: renderers on threads of their own do not share it).
struct FdphongLight {
  UniformVec4 position, direction, colour, attenuation;
};
thread_local mat4 fdphongProjection{1.0f};
thread_local vec4 fdphongViewport{0, 0, 1, 1};
thread_local UniformVec4 fdphongAmbient, fdphongDiffuse, fdphongSpecular;
thread_local ivec4 fdphongCounts{0, 1, 0, 64};
thread_local vec4 fdphongTessParams{1.0f, 2.0f, 1.0f / 255.0f, 0};
thread_local FdphongLight fdphongLights[FDPHONG_MAX_LIGHTS];

inline void set(const FrameBlock& block) {
  auto set4 = [](UniformVec4& v, const float* f) { v.set(f[0], f[1], f[2], f[3]); };
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) fdphongProjection[c][r] = block.projection[c * 4 + r];
  fdphongViewport = vec4(block.viewport[0], block.viewport[1], block.viewport[2], block.viewport[3]);
  set4(fdphongAmbient, block.ambient);
  set4(fdphongDiffuse, block.diffuse);
  set4(fdphongSpecular, block.specular);
  fdphongCounts = ivec4(block.counts[0], block.counts[1], block.counts[2], block.counts[3]);
  fdphongTessParams = vec4(block.tessParams[0], block.tessParams[1], block.tessParams[2], block.tessParams[3]);
  for (int i = 0; i < FDPHONG_MAX_LIGHTS; ++i) {
    set4(fdphongLights[i].position, block.lights[i].position);
    set4(fdphongLights[i].direction, block.lights[i].direction);
    set4(fdphongLights[i].colour, block.lights[i].colour);
    set4(fdphongLights[i].attenuation, block.lights[i].attenuation);
  }
}
