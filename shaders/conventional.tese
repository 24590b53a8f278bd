// Conventional tessellation, evaluation stage: the generated vertex interpolates the corners'
// object-space attributes barycentrically and then takes the full transforms (model-view, normal
// matrix, projection), once per generated vertex; it is lit like every generated vertex.
#include "include/emit_vertex.glsl"

layout(triangles, equal_spacing, ccw) in;

in vec3 tObjectPosition[];
in vec3 tObjectNormal[];
in vec2 tTexCoord[];

void main() {
  vec3 b = gl_TessCoord;
  vec3 object = b.x * tObjectPosition[0] + b.y * tObjectPosition[1] + b.z * tObjectPosition[2];
  vec3 eye = fdphongEyePosition(object);
  vec3 normal = mat3(fdphongNormalMatrix) * (b.x * tObjectNormal[0] + b.y * tObjectNormal[1] + b.z * tObjectNormal[2]);
  vec2 texCoord = b.x * tTexCoord[0] + b.y * tTexCoord[1] + b.z * tTexCoord[2];
  fdphongEmitVertex(fdphongClipPosition(eye), eye, normal, texCoord);
}
