#include "gl/program.hpp"

#include "gl/embedded_shaders.hpp"

#include <cctype>
#include <fstream>
#include <sstream>

namespace fdphong::gl {
namespace {

int fileIndex(std::vector<std::string>& files, const std::string& path) {
  for (std::size_t i = 0; i < files.size(); ++i)
    if (files[i] == path) return int(i);
  files.push_back(path);
  return int(files.size() - 1);
}

std::string directoryOf(const std::string& path) {
  std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// Normalises "include/../include/x.glsl" style paths so each file has one name.
std::string normalise(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  std::string part;
  while (std::getline(in, part, '/')) {
    if (part.empty() || part == ".") continue;
    if (part == ".." && !parts.empty())
      parts.pop_back();
    else
      parts.push_back(part);
  }
  std::string out;
  for (auto& p : parts) out += (out.empty() ? "" : "/") + p;
  return out;
}

Status expand(const ShaderSources& sources, const std::string& path, AssembledStage& out,
              std::vector<std::string>& included, int depth) {
  if (depth > 16) return Error{"shaders/" + path + ": #include nested deeper than 16 (a cycle?)"};
  for (auto& seen : included)
    if (seen == path) return Status::success();  // every file is included once (like #pragma once)
  included.push_back(path);
  Result<std::string> text = sources.read(path);
  if (!text) return Error{text.error()};
  int index = fileIndex(out.files, path);
  out.text += "#line 1 " + std::to_string(index) + "\n";
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::size_t first = line.find_first_not_of(" \t");
    if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
      std::size_t open = line.find('"', first);
      std::size_t close = open == std::string::npos ? open : line.find('"', open + 1);
      if (close == std::string::npos)
        return Error{"shaders/" + path + ":" + std::to_string(number) + ": malformed #include (use #include \"file\")"};
      std::string target = normalise(directoryOf(path) + line.substr(open + 1, close - open - 1));
      if (Status s = expand(sources, target, out, included, depth + 1); !s)
        return Error{s.error() + "\n  included from shaders/" + path + ":" + std::to_string(number)};
      out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
      continue;
    }
    if (first != std::string::npos && line.compare(first, 8, "#version") == 0)
      return Error{"shaders/" + path + ":" + std::to_string(number) +
                   ": shader files carry no #version; fdphong adds it when it assembles a stage"};
    out.text += line;
    out.text += '\n';
  }
  return Status::success();
}

std::string readLog(const Functions& gl, GLuint object, bool program) {
  GLint length = 0;
  if (program)
    gl.GetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else
    gl.GetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return std::string();
  std::string log(std::size_t(length), '\0');
  GLsizei written = 0;
  if (program)
    gl.GetProgramInfoLog(object, length, &written, log.data());
  else
    gl.GetShaderInfoLog(object, length, &written, log.data());
  log.resize(std::size_t(written));
  while (!log.empty() && (log.back() == '\n' || log.back() == '\0')) log.pop_back();
  return log;
}

}  // namespace

Result<std::string> ShaderSources::read(const std::string& path) const {
  for (auto& [name, text] : extra_)
    if (name == path) return text;
  if (!overrideDirectory_.empty()) {
    std::ifstream file(overrideDirectory_ + "/" + path, std::ios::binary);
    if (file) {
      std::ostringstream s;
      s << file.rdbuf();
      return s.str();
    }
  }
  if (auto text = embeddedShader(path)) return std::string(*text);
  return Error{"shaders/" + path + ": no such shader file"};
}

const char* stageName(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_FRAGMENT_SHADER: return "fragment";
    default: return "unknown";
  }
}

Result<AssembledStage> assembleStage(const ShaderSources& sources, const ProgramDescription& program,
                                     const StageSource& stage) {
  AssembledStage out;
  out.text = "#version " + std::to_string(program.glslVersion) + " core\n";
  for (auto& e : program.extensions) out.text += "#extension " + e + " : require\n";
  for (auto& d : program.defines) out.text += "#define " + d + "\n";
  std::vector<std::string> included;
  if (Status s = expand(sources, normalise(stage.path), out, included, 0); !s) return Error{s.error()};
  return out;
}

std::string mapLog(std::string_view log, const std::vector<std::string>& files) {
  // Recognised: Mesa "S:L(C): ", NVIDIA "S(L) : ", AMD/glslang "ERROR: S:L: ".
  std::string out;
  std::size_t i = 0;
  auto digits = [&](std::size_t at, std::size_t& end) {
    end = at;
    while (end < log.size() && std::isdigit(static_cast<unsigned char>(log[end]))) ++end;
    return end > at ? std::stoi(std::string(log.substr(at, end - at))) : -1;
  };
  while (i < log.size()) {
    bool lineStart = i == 0 || log[i - 1] == '\n' || log.compare(i >= 7 ? i - 7 : 0, 7, "ERROR: ") == 0 ||
                     log.compare(i >= 9 ? i - 9 : 0, 9, "WARNING: ") == 0;
    std::size_t end = 0;
    int source = lineStart ? digits(i, end) : -1;
    if (source >= 0 && std::size_t(source) < files.size() && end < log.size() && (log[end] == ':' || log[end] == '(')) {
      std::size_t lineEnd = 0;
      int line = digits(end + 1, lineEnd);
      if (line >= 0) {
        out += "shaders/" + files[std::size_t(source)] + ":" + std::to_string(line);
        i = lineEnd;
        if (i < log.size() && log[end] == '(' && log[i] == ')')
          ++i;  // NVIDIA "0(12)"
        else if (i < log.size() && log[i] == '(') {  // Mesa column "(3)"
          std::size_t colEnd = 0;
          int column = digits(i + 1, colEnd);
          if (column >= 0 && colEnd < log.size() && log[colEnd] == ')') {
            out += ":" + std::to_string(column);
            i = colEnd + 1;
          }
        }
        continue;
      }
    }
    out += log[i++];
  }
  return out;
}

Result<Program> buildProgram(const Context::Impl& context, const ShaderSources& sources,
                             const ProgramDescription& description) {
  const Functions& gl = context.gl;
  Program program = Program::create(gl);
  std::vector<Shader> shaders;
  std::vector<std::string> warnings;
  for (const StageSource& stage : description.stages) {
    Result<AssembledStage> assembled = assembleStage(sources, description, stage);
    if (!assembled) return Error{description.name + ": " + assembled.error()};
    Shader shader(gl, gl.CreateShader(stage.stage));
    const char* text = assembled->text.c_str();
    gl.ShaderSource(shader.id(), 1, &text, nullptr);
    gl.CompileShader(shader.id());
    GLint ok = GL_FALSE;
    gl.GetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    std::string log = mapLog(readLog(gl, shader.id(), false), assembled->files);
    if (!ok)
      return Error{description.name + ": " + stageName(stage.stage) + " shader shaders/" + stage.path +
                   " failed to compile:\n" + (log.empty() ? "(the driver gave no log)" : log)};
    if (!log.empty())
      warnings.push_back(std::string(stageName(stage.stage)) + " shader shaders/" + stage.path + ": " + log);
    gl.AttachShader(program.id(), shader.id());
    shaders.push_back(std::move(shader));
  }
  for (auto& [name, location] : description.attributeLocations)
    gl.BindAttribLocation(program.id(), location, name.c_str());
  if (!description.feedbackVaryings.empty()) {
    std::vector<const char*> names;
    for (auto& v : description.feedbackVaryings) names.push_back(v.c_str());
    gl.TransformFeedbackVaryings(program.id(), GLsizei(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
  }
  gl.LinkProgram(program.id());
  for (auto& shader : shaders) gl.DetachShader(program.id(), shader.id());
  GLint linked = GL_FALSE;
  gl.GetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  std::string log = readLog(gl, program.id(), true);
  if (!linked)
    return Error{description.name + ": program failed to link:\n" + (log.empty() ? "(the driver gave no log)" : log)};
  if (!log.empty()) warnings.push_back("link: " + log);
  for (auto& w : warnings) context.log(LogLevel::Warning, description.name + ": " + w);
  return program;
}

}  // namespace fdphong::gl
