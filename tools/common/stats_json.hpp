// What fdphong-render's JSON and fdphong-bench's CSV and JSON write under the same keys (bench/report
// and the tests read them by these names): the patch counts of a Stats and the error metrics of an
// image against per-pixel Phong.
#pragma once

#include <fdphong/metrics.hpp>
#include <fdphong/renderer.hpp>

#include <cstdint>
#include <utility>

namespace fdphong::tools {

/// Sets patches, patches_culled (back face + frustum), patches_culled_backface,
/// patches_culled_frustum, patches_whole and patches_subdivided, in that order (the CSV's columns).
template <class Json>
void putPatchCounts(Json& j, const Stats& s) {
  j["patches"] = s.patches;
  j["patches_culled"] = s.patchesCulledBackFace + s.patchesCulledFrustum;
  j["patches_culled_backface"] = s.patchesCulledBackFace;
  j["patches_culled_frustum"] = s.patchesCulledFrustum;
  j["patches_whole"] = s.patchesWhole;
  j["patches_subdivided"] = s.patchesSubdivided;
}

/// The cluster tier's counts (0 without it): clusters_culled, clusters_plain, clusters_patch; auto
/// mode's (how the drawn clusters were shaded, 0 in other modes): clusters_gouraud, clusters_phong,
/// clusters_subdiv; mixed mode's (triangles its geometry stage shaded per pixel / per vertex, 0 in
/// other modes): triangles_per_pixel, triangles_per_vertex. In that order.
inline constexpr std::pair<const char*, std::uint64_t Stats::*> kClusterCounts[] = {
    {"clusters_culled", &Stats::clustersCulled},        {"clusters_plain", &Stats::clustersPlain},
    {"clusters_patch", &Stats::clustersPatch},          {"clusters_gouraud", &Stats::clustersGouraud},
    {"clusters_phong", &Stats::clustersPhong},          {"clusters_subdiv", &Stats::clustersSubdiv},
    {"triangles_per_pixel", &Stats::trianglesPerPixel}, {"triangles_per_vertex", &Stats::trianglesPerVertex}};

/// Sets kClusterCounts' keys.
template <class Json>
void putClusterCounts(Json& j, const Stats& s) {
  for (const auto& [key, count] : kClusterCounts) j[key] = s.*count;
}

/// Sets psnr, rmse, max_error, pixels_over_2, pixels_over_8, covered_pixels and crack_pixels, in
/// that order (the bench's CSV keeps its columns where they are: the later metrics are
/// putComparisonDetails, which it writes after its other columns).
template <class Json>
void putComparison(Json& j, const ImageComparison& c) {
  j["psnr"] = c.psnr;
  j["rmse"] = c.rmse;
  j["max_error"] = c.maxError;
  j["pixels_over_2"] = c.pixelsOver2;
  j["pixels_over_8"] = c.pixelsOver8;
  j["covered_pixels"] = c.coveredPixels;
  j["crack_pixels"] = c.crackPixels;
}

/// Sets shading_rmse, coverage_differences and p99_error, in that order.
template <class Json>
void putComparisonDetails(Json& j, const ImageComparison& c) {
  j["shading_rmse"] = c.shadingRmse;
  j["coverage_differences"] = c.coverageDifferences;
  j["p99_error"] = c.p99Error;
}

/// Sets silhouette_flips and max_shading_error (ImageComparison), in that order.
template <class Json>
void putSilhouetteFlips(Json& j, const ImageComparison& c) {
  j["silhouette_flips"] = c.silhouetteFlips;
  j["max_shading_error"] = c.maxShadingError;
}

}  // namespace fdphong::tools
