// Gouraud and subdivision modes: the interpolated lit colour, combined with the texture per pixel.
#include "include/output.glsl"

in vec3 vDiffuse;
in vec3 vSpecular;
in vec2 vTexCoord;

out vec4 fdphongColour;

void main() { fdphongColour = fdphongCombine(vDiffuse, vSpecular, vTexCoord); }
