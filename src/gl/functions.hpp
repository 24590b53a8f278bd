// The private GL function table. fdphong calls no gl* symbol directly: with libOSMesa and
// libOpenGL in one process, direct symbols resolve to whichever library the linker saw first and
// silently do nothing in the other's context (see docs/embedding.md). Every entry point comes
// from the host's getProcAddress instead.
#pragma once

#include <GL/glcorearb.h>

#include <fdphong/context.hpp>

#include <string>

namespace fdphong::gl {

// X(TYPE, name): entry points GL 4.0 core guarantees; a missing one fails Context::create, so the
// list holds only what fdphong calls (an entry nobody calls would refuse a driver for nothing).
#define FDPHONG_GL_REQUIRED(X)                                     \
  X(PFNGLGETSTRINGPROC, GetString)                                 \
  X(PFNGLGETSTRINGIPROC, GetStringi)                               \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                             \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                         \
  X(PFNGLGETBOOLEANVPROC, GetBooleanv)                             \
  X(PFNGLGETERRORPROC, GetError)                                   \
  X(PFNGLENABLEPROC, Enable)                                       \
  X(PFNGLDISABLEPROC, Disable)                                     \
  X(PFNGLISENABLEDPROC, IsEnabled)                                 \
  X(PFNGLVIEWPORTPROC, Viewport)                                   \
  X(PFNGLCLEARCOLORPROC, ClearColor)                               \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                               \
  X(PFNGLCLEARPROC, Clear)                                         \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                 \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                 \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                             \
  X(PFNGLREADPIXELSPROC, ReadPixels)                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                             \
  X(PFNGLFINISHPROC, Finish)                                       \
  X(PFNGLCREATESHADERPROC, CreateShader)                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                           \
  X(PFNGLDETACHSHADERPROC, DetachShader)                           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                               \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)               \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)           \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)             \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                 \
  X(PFNGLTRANSFORMFEEDBACKVARYINGSPROC, TransformFeedbackVaryings) \
  X(PFNGLBEGINTRANSFORMFEEDBACKPROC, BeginTransformFeedback)       \
  X(PFNGLENDTRANSFORMFEEDBACKPROC, EndTransformFeedback)           \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                               \
  X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                   \
  X(PFNGLGETBUFFERPARAMETERIVPROC, GetBufferParameteriv)           \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                       \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                     \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                     \
  X(PFNGLISVERTEXARRAYPROC, IsVertexArray)                         \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)     \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)             \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                               \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                           \
  X(PFNGLMULTIDRAWELEMENTSPROC, MultiDrawElements)                 \
  X(PFNGLPATCHPARAMETERIPROC, PatchParameteri)                     \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                     \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)           \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)     \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)       \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                   \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)             \
  X(PFNGLGENTEXTURESPROC, GenTextures)                             \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                       \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                             \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                         \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                               \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                         \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                       \
  X(PFNGLGENQUERIESPROC, GenQueries)                               \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                         \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                               \
  X(PFNGLENDQUERYPROC, EndQuery)                                   \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)

// Entry points of later versions or extensions; null when absent, checked before use.
#define FDPHONG_GL_OPTIONAL(X)                           \
  X(PFNGLDEBUGMESSAGECALLBACKPROC, DebugMessageCallback) \
  X(PFNGLMEMORYBARRIERPROC, MemoryBarrier)

struct Functions {
#define FDPHONG_GL_MEMBER(type, name) type name = nullptr;
  FDPHONG_GL_REQUIRED(FDPHONG_GL_MEMBER)
  FDPHONG_GL_OPTIONAL(FDPHONG_GL_MEMBER)
#undef FDPHONG_GL_MEMBER
};

/// Fills `gl` through `getProcAddress`; the error names every missing required entry point.
Status loadFunctions(Functions& gl, const GetProcAddress& getProcAddress);

/// "GL_INVALID_ENUM" and friends.
const char* errorName(GLenum error);

}  // namespace fdphong::gl
