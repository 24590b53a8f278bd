// The end of every evaluation stage (subdivision.tese, conventional.tese): the generated vertex goes
// to the rasteriser and is lit there, Gouraud at every generated vertex; under FDPHONG_CAPTURE it is
// also written out for transform feedback. Evaluation stages only (it reads the tessellation levels).
#include "lighting.glsl"

out vec3 vDiffuse;
out vec3 vSpecular;
out vec2 vTexCoord;
#ifdef FDPHONG_CAPTURE
patch in ivec3 fdCaptureCorners;    // the control stage's corner vertex ids
out vec4 fdCaptureClip;             // transform feedback: the generated vertex as the rasteriser sees it
out vec3 fdCaptureEye;
out vec3 fdCaptureOuter;            // the levels the tessellator used, and which patch this is
out float fdCaptureInner;
flat out ivec3 fdCaptureCornerIds;  // the patch's corner vertex ids (its element-buffer indices)
#endif

void fdphongEmitVertex(vec4 clipPosition, vec3 eyePosition, vec3 normal, vec2 texCoord) {
  gl_Position = fdphongTestOffset(clipPosition);
  // Attribute sharing (paper Sec. III.C): the texture coordinate is affine over the triangle, so it
  // is only carried to the rasteriser, never lit or renormalised.
  vTexCoord = texCoord;
  FdphongLit lit = fdphongVertexColour(fdphongLight(eyePosition, normal));
  vDiffuse = lit.diffuse;
  vSpecular = lit.specular;
#ifdef FDPHONG_CAPTURE
  fdCaptureClip = gl_Position;
  fdCaptureEye = eyePosition;
  fdCaptureOuter = vec3(gl_TessLevelOuter[0], gl_TessLevelOuter[1], gl_TessLevelOuter[2]);
  fdCaptureInner = gl_TessLevelInner[0];
  fdCaptureCornerIds = fdCaptureCorners;
#endif
}
