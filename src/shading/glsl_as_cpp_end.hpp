// Closes what shading/glsl_as_cpp.hpp opened: the GLSL keywords it defined away, and the warnings
// it quietened for the snippets' implicit float conversions (the includer's own code is checked).
#undef in
#undef precise
#undef FDPHONG_CPU_MIRROR

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
