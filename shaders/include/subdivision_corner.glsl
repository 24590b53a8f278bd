// A patch corner as the subdivision stages pass it on, declared once for the three of them:
//   subdivision.vert  out FDPHONG_VERTEX_CORNER corner;
//   subdivision.tesc  in FDPHONG_VERTEX_CORNER corner[];  out FDPHONG_PATCH_CORNER patchCorner[];
//   subdivision.tese  in FDPHONG_PATCH_CORNER patchCorner[];
// Eye-space position and normal (the normal not normalised), clip position, and the texture
// coordinate where a texture is read; the vertex stage also hands the control stage the cluster
// tier's flag (in the position's w), the key of its position (in the normal's w) and the creases
// that leave it and, for capture, its vertex id, which the evaluation stage does not read. (llvmpipe
// copies every slot of the vertex stage's outputs into the control stage's inputs patch by patch:
// the two numbers ride in slots that are there anyway.)
#ifdef FDPHONG_CARRIES_TEXCOORD
#define FDPHONG_CORNER_TEXCOORD vec2 texCoord;
#else
#define FDPHONG_CORNER_TEXCOORD
#endif
#ifdef FDPHONG_CREASES
// The corner's crease entries (src/shading/creases.hpp; xyz the other side's eye-space normal).
#define FDPHONG_CORNER_CREASE vec4 creaseA; vec4 creaseB;
#else
#define FDPHONG_CORNER_CREASE
#endif
#ifdef FDPHONG_CAPTURE
#define FDPHONG_CORNER_ID flat int vertexId;
#else
#define FDPHONG_CORNER_ID
#endif

#define FDPHONG_VERTEX_CORNER FdphongVertexCorner { vec4 position; vec4 normal; vec4 clip; FDPHONG_CORNER_TEXCOORD FDPHONG_CORNER_CREASE FDPHONG_CORNER_ID }
#define FDPHONG_PATCH_CORNER FdphongPatchCorner { vec3 position; vec3 normal; vec4 clip; FDPHONG_CORNER_TEXCOORD }
