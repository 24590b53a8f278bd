// The end of every evaluation stage (subdivision.tese, conventional.tese): the generated vertex goes
// to the rasteriser and is lit there, Gouraud at every generated vertex; under FDPHONG_CAPTURE it is
// also written out for transform feedback. Evaluation stages only (it reads the tessellation levels).
#include "lighting.glsl"

#ifdef FDPHONG_LIGHT_PER_PIXEL
// Config::lightPerPixel: the generated vertex carries what phong.frag lights per pixel. Both are
// affine over the base triangle, as they are at its corners in Phong mode, so the rasteriser's
// interpolation over any generated triangle gives Phong's values (up to rounding).
out vec3 vEyePosition;
out vec3 vEyeNormal;
#else
out vec3 vDiffuse;
out vec3 vSpecular;
#endif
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
#ifdef FDPHONG_LIGHT_PER_PIXEL
  vEyePosition = eyePosition;
  vEyeNormal = normal;
#else
  FdphongLit lit = fdphongVertexColour(fdphongLight(eyePosition, normal));
  vDiffuse = lit.diffuse;
  vSpecular = lit.specular;
#endif
#ifdef FDPHONG_CAPTURE
  fdCaptureClip = gl_Position;
  fdCaptureEye = eyePosition;
  fdCaptureOuter = vec3(gl_TessLevelOuter[0], gl_TessLevelOuter[1], gl_TessLevelOuter[2]);
  fdCaptureInner = gl_TessLevelInner[0];
  fdCaptureCornerIds = fdCaptureCorners;
#endif
}
