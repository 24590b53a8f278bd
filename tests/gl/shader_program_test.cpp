// fdphong::ShaderProgram: a host's own stages through fdphong's compile path (the viewer's
// compositor uses it). A good program draws what its stages say; a broken stage is named by
// program, stage and line with the driver's log; misuse of the description is refused by name.
#include "gl_fixture.hpp"

#include "gl/context_impl.hpp"
#include "gl/handle.hpp"

#include <fdphong/shader_program.hpp>

namespace fdphong::testing {
namespace {

const gl::Functions& G() { return context().impl().gl; }

// A triangle covering the viewport, from gl_VertexID alone (no vertex buffer).
const char* kCoverVertex = R"(void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

ShaderProgramDescription flatColour(std::string fragment) {
  ShaderProgramDescription d;
  d.name = "host flat colour";
  d.stages = {{ShaderStage::Vertex, "host/cover.vert", kCoverVertex},
              {ShaderStage::Fragment, "host/flat.frag", std::move(fragment)}};
  return d;
}

TEST(ShaderProgram, AHostsStagesDrawWhatTheySay) {
  Result<ShaderProgram> program = ShaderProgram::build(
      context(), flatColour("out vec4 colour;\nvoid main() { colour = vec4(1.0, 0.0, 1.0, 1.0); }\n"));
  ASSERT_TRUE(program) << program.error();
  ASSERT_NE(program->id(), 0u);
  auto target = OffscreenTarget::create(context(), 16, 8);
  ASSERT_TRUE(target);
  target->clear({0, 0, 0}, 0.0f);
  gl::VertexArray vao = gl::VertexArray::create(G());
  G().UseProgram(program->id());
  G().BindVertexArray(vao.id());
  G().DrawArrays(GL_TRIANGLES, 0, 3);
  G().BindVertexArray(0);
  G().UseProgram(0);
  ASSERT_EQ(context().drainErrors(), "");
  Image image = target->read();
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      ASSERT_TRUE(p[0] == 255 && p[1] == 0 && p[2] == 255 && p[3] == 255) << "pixel " << x << "," << y;
    }
}

TEST(ShaderProgram, ABrokenStageIsNamedByProgramStageAndLine) {
  // Line 3 of the stage text is the broken one, whatever fdphong puts before it.
  Result<ShaderProgram> program =
      ShaderProgram::build(context(), flatColour("out vec4 colour;\nvoid main() {\n  colour = vec4(1.0) +;\n}\n"));
  ASSERT_FALSE(program);
  const std::string& e = program.error();
  EXPECT_NE(e.find("host flat colour: fragment shader shaders/host/flat.frag failed to compile"), std::string::npos)
      << e;
  EXPECT_NE(e.find("shaders/host/flat.frag:3"), std::string::npos) << e;
}

TEST(ShaderProgram, TheDescriptionIsCheckedByName) {
  Result<ShaderProgram> versioned =
      ShaderProgram::build(context(), flatColour("#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"));
  ASSERT_FALSE(versioned);
  EXPECT_NE(versioned.error().find("shaders/host/flat.frag:1: shader files carry no #version"), std::string::npos)
      << versioned.error();

  ShaderProgramDescription twice = flatColour("out vec4 c;\nvoid main() { c = vec4(1.0); }\n");
  twice.stages[1].name = twice.stages[0].name;
  Result<ShaderProgram> duplicate = ShaderProgram::build(context(), twice);
  ASSERT_FALSE(duplicate);
  EXPECT_EQ(duplicate.error(), "host flat colour: two stages are named host/cover.vert");

  ShaderProgramDescription none;
  none.name = "empty";
  Result<ShaderProgram> empty = ShaderProgram::build(context(), none);
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error(), "empty: a program needs at least one stage");
}

}  // namespace
}  // namespace fdphong::testing

int main(int argc, char** argv) { return fdphong::testing::runGlTests(argc, argv); }
