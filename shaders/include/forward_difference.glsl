// Forward-difference evaluation (paper Sec. II) and the recovery scheme, for the evaluation stage.
//
// A generated vertex on the lattice of a patch with corners Va, Vb, Vc at level L is
//     V(i, j) = Va + i * dy + j * dx,   dy = (Vb - Va) / L,  dx = (Vc - Vb) / L
// with 0 <= j <= i <= L (L: the patch's inner level).
//
// Recovery: a vertex on a patch edge is instead computed from that edge's two endpoints alone,
// in an order both patches sharing the edge agree on (fdphongBefore), from an integer step index,
// under `precise`. Both patches then produce bit-identical positions, so the rasteriser's edge
// functions of the two sides are exact negatives of each other and no pixel is lost: the GL
// counterpart of the paper's derivation of sub-triangle edge constants (Fig. 7).

// A total order on corners that every patch computes alike: lexicographic on clip position.
bool fdphongBefore(vec4 a, vec4 b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  if (a.z != b.z) return a.z < b.z;
  return a.w < b.w;
}

// The point k/n of the way from e0 to e1, with k == n giving e1 exactly.
vec4 fdphongEdgePoint(vec4 e0, vec4 e1, int k, int n) {
  precise vec4 r = e0 + (e1 - e0) * (float(k) / float(n));
  return k >= n ? e1 : r;
}
vec3 fdphongEdgePoint(vec3 e0, vec3 e1, int k, int n) {
  precise vec3 r = e0 + (e1 - e0) * (float(k) / float(n));
  return k >= n ? e1 : r;
}
vec2 fdphongEdgePoint(vec2 e0, vec2 e1, int k, int n) {
  precise vec2 r = e0 + (e1 - e0) * (float(k) / float(n));
  return k >= n ? e1 : r;
}
