// fdphong/fdphong.hpp: the whole public API of the core library.
#pragma once

#include <fdphong/context.hpp>
#include <fdphong/frame_budget.hpp>
#include <fdphong/image.hpp>
#include <fdphong/math.hpp>
#include <fdphong/mesh.hpp>
#include <fdphong/offscreen.hpp>
#include <fdphong/renderer.hpp>
#include <fdphong/result.hpp>
#include <fdphong/shader_program.hpp>
