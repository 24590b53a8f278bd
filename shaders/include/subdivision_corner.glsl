// A patch corner as the subdivision stages pass it on, declared once for the three of them:
//   subdivision.vert  out FDPHONG_VERTEX_CORNER corner;
//   subdivision.tesc  in FDPHONG_VERTEX_CORNER corner[];  out FDPHONG_PATCH_CORNER patchCorner[];
//   subdivision.tese  in FDPHONG_PATCH_CORNER patchCorner[];
// Eye-space position and normal (the normal not normalised), clip position, and the texture
// coordinate where a texture is read; the vertex stage also hands the control stage the cluster
// tier's flag, the creases that leave it and, for capture, its vertex id, which the evaluation stage
// does not read.
#ifdef FDPHONG_CARRIES_TEXCOORD
#define FDPHONG_CORNER_TEXCOORD vec2 texCoord;
#else
#define FDPHONG_CORNER_TEXCOORD
#endif
#ifdef FDPHONG_CLUSTERS
#define FDPHONG_CORNER_PLAIN float plain;
#else
#define FDPHONG_CORNER_PLAIN
#endif
#ifdef FDPHONG_CREASES
// The corner's crease entries (src/shading/creases.hpp; xyz the other side's eye-space normal) and
// its position's key.
#define FDPHONG_CORNER_CREASE vec4 creaseA; vec4 creaseB; float creaseKey;
#else
#define FDPHONG_CORNER_CREASE
#endif
#ifdef FDPHONG_CAPTURE
#define FDPHONG_CORNER_ID flat int vertexId;
#else
#define FDPHONG_CORNER_ID
#endif

#define FDPHONG_CORNER_MEMBERS vec3 position; vec3 normal; vec4 clip; FDPHONG_CORNER_TEXCOORD
#define FDPHONG_VERTEX_CORNER FdphongVertexCorner { FDPHONG_CORNER_MEMBERS FDPHONG_CORNER_PLAIN FDPHONG_CORNER_CREASE FDPHONG_CORNER_ID }
#define FDPHONG_PATCH_CORNER FdphongPatchCorner { FDPHONG_CORNER_MEMBERS }
