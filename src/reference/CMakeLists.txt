# fdphong::reference: the CPU model of the paper (recursive vs forward-difference subdivision,
# operation counters for Table 1, the edge-function rasterizer in selectable arithmetic and the
# recovery scheme). No GL. See docs/paper-model.md.
# Only the header-only fdphong::Image type of fdphong::image is used (renderFigure3); PNG writing
# stays in the tool.
fdphong_add_library(fdphong_reference EXPORT_NAME reference STATIC
  DESCRIPTION "fdphong reference: the paper's subdivision schemes, counters and rasteriser on the CPU"
  LINK_PUBLIC fdphong_image
  SOURCES
    arithmetic.cpp
    subdivision.cpp
    pipeline.cpp
    rasterizer.cpp
    recovery.cpp
    stress.cpp)
