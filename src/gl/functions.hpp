// The private GL function table. fdphong calls no gl* symbol directly: with libOSMesa and
// libOpenGL in one process, direct symbols resolve to whichever library the linker saw first and
// silently do nothing in the other's context (see docs/embedding.md). Every entry point comes
// from the host's getProcAddress instead.
#pragma once

#include <GL/glcorearb.h>

#include <fdphong/context.hpp>

#include <string>

namespace fdphong::gl {

// X(TYPE, name): entry points GL 4.0 core guarantees; a missing one fails Context::create.
#define FDPHONG_GL_REQUIRED(X)                                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                               \
  X(PFNGLGETSTRINGIPROC, GetStringi)                                             \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                           \
  X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v)                                       \
  X(PFNGLGETFLOATVPROC, GetFloatv)                                               \
  X(PFNGLGETBOOLEANVPROC, GetBooleanv)                                           \
  X(PFNGLGETERRORPROC, GetError)                                                 \
  X(PFNGLENABLEPROC, Enable)                                                     \
  X(PFNGLDISABLEPROC, Disable)                                                   \
  X(PFNGLISENABLEDPROC, IsEnabled)                                               \
  X(PFNGLVIEWPORTPROC, Viewport)                                                 \
  X(PFNGLCLEARCOLORPROC, ClearColor)                                             \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                                             \
  X(PFNGLCLEARPROC, Clear)                                                       \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                               \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                               \
  X(PFNGLCOLORMASKPROC, ColorMask)                                               \
  X(PFNGLPOLYGONMODEPROC, PolygonMode)                                           \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                                       \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                               \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                             \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                           \
  X(PFNGLFINISHPROC, Finish)                                                     \
  X(PFNGLFLUSHPROC, Flush)                                                       \
  X(PFNGLCREATESHADERPROC, CreateShader)                                         \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                         \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                                       \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                           \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                                 \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                         \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                                       \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                         \
  X(PFNGLDETACHSHADERPROC, DetachShader)                                         \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                           \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                         \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                               \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                                       \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                             \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                             \
  X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                             \
  X(PFNGLGETUNIFORMBLOCKINDEXPROC, GetUniformBlockIndex)                         \
  X(PFNGLUNIFORMBLOCKBINDINGPROC, UniformBlockBinding)                           \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                               \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                               \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                               \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                               \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                                 \
  X(PFNGLTRANSFORMFEEDBACKVARYINGSPROC, TransformFeedbackVaryings)               \
  X(PFNGLBEGINTRANSFORMFEEDBACKPROC, BeginTransformFeedback)                     \
  X(PFNGLENDTRANSFORMFEEDBACKPROC, EndTransformFeedback)                         \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                             \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                                       \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                             \
  X(PFNGLBUFFERDATAPROC, BufferData)                                             \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                                       \
  X(PFNGLGETBUFFERSUBDATAPROC, GetBufferSubData)                                 \
  X(PFNGLGETBUFFERPARAMETERIVPROC, GetBufferParameteriv)                         \
  X(PFNGLBINDBUFFERBASEPROC, BindBufferBase)                                     \
  X(PFNGLBINDBUFFERRANGEPROC, BindBufferRange)                                   \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                                   \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                             \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                                   \
  X(PFNGLISVERTEXARRAYPROC, IsVertexArray)                                       \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)                   \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)                 \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)                           \
  X(PFNGLVERTEXATTRIB4FPROC, VertexAttrib4f)                                     \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                             \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                                         \
  X(PFNGLPATCHPARAMETERIPROC, PatchParameteri)                                   \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                                   \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                             \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                   \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                         \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)                   \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)                     \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                                 \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                           \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                                 \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                           \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                                   \
  X(PFNGLGENTEXTURESPROC, GenTextures)                                           \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                                     \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                                           \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                                       \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                             \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                                       \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                                     \
  X(PFNGLGENQUERIESPROC, GenQueries)                                             \
  X(PFNGLDELETEQUERIESPROC, DeleteQueries)                                       \
  X(PFNGLBEGINQUERYPROC, BeginQuery)                                             \
  X(PFNGLENDQUERYPROC, EndQuery)                                                 \
  X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)                           \
  X(PFNGLQUERYCOUNTERPROC, QueryCounter)

// Entry points of later versions or extensions; null when absent, checked before use.
#define FDPHONG_GL_OPTIONAL(X)                                                   \
  X(PFNGLDEBUGMESSAGECALLBACKPROC, DebugMessageCallback)                         \
  X(PFNGLDEBUGMESSAGECONTROLPROC, DebugMessageControl)                           \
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
